// IMU serial faults: gaps (0.2 s, 2 s), flipped bytes, garbage between frames and a failed
// checksum every N frames. The framer must resync and count, no good frame may be lost,
// and poses must keep flowing after the fault.
#include <gtest/gtest.h>

#include "tests/reliability/fixtures.hpp"
#include "tests/reliability/mtb_edit.hpp"

namespace lins::reliability {
namespace {

struct ImuOutcome {
  Replay replay;
  std::map<std::string, double> stats;
};

ImuOutcome run_imu(const Drive& d, const fs::path& imu, const std::string& name) {
  ImuOutcome o;
  o.replay = replay(d.config(), d.pcap(), imu, fresh_dir(name) / "out");
  o.stats = read_stats(o.replay.stats());
  EXPECT_EQ(o.replay.result.exit_code, 0) << o.replay.result.output;
  expect_sane_outputs(o.replay);
  return o;
}

/// poses.tum keeps its rate after `after_s` (seconds into the drive): at least 95 % of the
/// clean run's poses in the same stretch.
void expect_poses_flow(const Replay& r, double after_s, const std::string& name) {
  const double t = start_time(city_drive()) + after_s;
  const auto faulted = poses_after(read_tum(r.poses()), t);
  const auto clean = poses_after(read_tum(city_clean().poses()), t);
  EXPECT_GT(clean, 1000U);
  EXPECT_GE(static_cast<double>(faulted), 0.95 * static_cast<double>(clean));
  const auto odo = poses_after(read_tum(r.odometry()), t);
  const auto odo_clean = poses_after(read_tum(city_clean().odometry()), t);
  EXPECT_GE(static_cast<double>(odo), 0.9 * static_cast<double>(odo_clean));
  record(name, "poses after " + fmt(after_s) + " s: " + std::to_string(faulted) + " (clean " +
                   std::to_string(clean) + "), scan estimates " + std::to_string(odo) + " (clean " +
                   std::to_string(odo_clean) + ")");
}

std::string counters_text(const std::map<std::string, double>& s) {
  std::string out;
  for (const char* k : {"imu.samples", "xbus.bad_checksums", "xbus.resyncs", "xbus.garbage_bytes",
                        "estimator.imu_gaps", "estimator.resets", "imu.decode_errors"}) {
    out +=
        std::string(out.empty() ? "" : ", ") + k + " " + fmt(stat(s, std::string("counters.") + k));
  }
  return out;
}

void imu_gap(double start_s, double duration_s, const std::string& name) {
  require_clean_baseline();
  const Drive d = simulate("city", {"--imu-gap", fmt(start_s) + ":" + fmt(duration_s)});
  const ImuOutcome o = run_imu(d, d.mtb(), name);
  const auto clean = read_stats(city_clean().stats());
  const double missing =
      stat(clean, "counters.imu.samples") - stat(o.stats, "counters.imu.samples");
  EXPECT_NEAR(missing, 400.0 * duration_s, 2.0);  // 400 Hz
  EXPECT_GE(stat(o.stats, "counters.estimator.imu_gaps"), 1.0);
  expect_poses_flow(o.replay, start_s + duration_s + 1.0, name);
  if (auto m = evaluate(d.groundtruth(), o.replay.odometry())) {
    record(name, "end drift " + fmt(m->end_drift_m) + " m (clean " +
                     fmt(city_clean_metrics().end_drift_m) + ")");
  }
  record(name, counters_text(o.stats));
}

TEST(ReliabilityImu, Gap200ms) {
  imu_gap(6.0, 0.2, "ImuGap200ms");
}
TEST(ReliabilityImu, Gap2s) {
  imu_gap(6.0, 2.0, "ImuGap2s");
}

TEST(ReliabilityImu, FlippedBytes) {
  require_clean_baseline();
  constexpr int kCorrupt = 40;
  const Drive d = simulate("city", {"--corrupt-imu", std::to_string(kCorrupt)});
  const ImuOutcome o = run_imu(d, d.mtb(), "ImuFlippedBytes");
  const auto clean = read_stats(city_clean().stats());
  const double lost = stat(clean, "counters.imu.samples") - stat(o.stats, "counters.imu.samples");
  // A flipped byte costs at most its own frame; never its neighbours.
  EXPECT_LE(lost, kCorrupt);
  EXPECT_GE(stat(o.stats, "counters.xbus.bad_checksums") + stat(o.stats, "counters.xbus.resyncs") +
                stat(o.stats, "counters.imu.decode_errors"),
            0.9 * kCorrupt);
  expect_poses_flow(o.replay, 2.0, "ImuFlippedBytes");
  record("ImuFlippedBytes", "lost samples " + fmt(lost) + "; " + counters_text(o.stats));
}

TEST(ReliabilityImu, GarbageBetweenFrames) {
  require_clean_baseline();
  const auto bytes = read_bytes(city_drive().mtb());
  const auto frames = split_xbus(bytes);
  ASSERT_GT(frames.size(), 1000U);
  std::vector<std::uint8_t> out;
  std::uint32_t lcg = 12345;
  std::size_t inserted = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (i % 100 == 50) {  // 37 bytes of line noise (0xFA included) every 100 frames
      for (int k = 0; k < 37; ++k) {
        lcg = lcg * 1664525U + 1013904223U;
        out.push_back(k % 9 == 0 ? 0xFA : static_cast<std::uint8_t>(lcg >> 24));
        ++inserted;
      }
    }
    out.insert(out.end(), bytes.begin() + static_cast<std::ptrdiff_t>(frames[i].offset),
               bytes.begin() + static_cast<std::ptrdiff_t>(frames[i].offset + frames[i].size));
  }
  const fs::path mtb = fresh_dir("GarbageInput") / "garbage.mtb";
  write_bytes(mtb, out);
  const ImuOutcome o = run_imu(city_drive(), mtb, "ImuGarbage");
  const auto clean = read_stats(city_clean().stats());
  EXPECT_EQ(stat(o.stats, "counters.imu.samples"), stat(clean, "counters.imu.samples"));
  EXPECT_GE(stat(o.stats, "counters.xbus.garbage_bytes"),
            stat(clean, "counters.xbus.garbage_bytes") + static_cast<double>(inserted));
  EXPECT_GT(stat(o.stats, "counters.xbus.resyncs"), stat(clean, "counters.xbus.resyncs"));
  expect_poses_flow(o.replay, 2.0, "ImuGarbage");
  record("ImuGarbage",
         "inserted " + std::to_string(inserted) + " bytes; " + counters_text(o.stats));
}

TEST(ReliabilityImu, ChecksumFailureEveryNFrames) {
  require_clean_baseline();
  constexpr std::size_t kEvery = 50;
  auto bytes = read_bytes(city_drive().mtb());
  const auto frames = split_xbus(bytes);
  ASSERT_GT(frames.size(), 1000U);
  std::size_t broken = 0;
  for (std::size_t i = kEvery - 1; i < frames.size(); i += kEvery) {
    if (frames[i].mid != 0x36) continue;                   // MTData2 only
    bytes[frames[i].offset + frames[i].size - 1] ^= 0x5A;  // checksum byte
    ++broken;
  }
  const fs::path mtb = fresh_dir("ChecksumInput") / "checksum.mtb";
  write_bytes(mtb, bytes);
  const ImuOutcome o = run_imu(city_drive(), mtb, "ImuChecksumEvery50");
  const auto clean = read_stats(city_clean().stats());
  // Each broken frame is a failed candidate; the rescan inside it may find a few more.
  EXPECT_GE(stat(o.stats, "counters.xbus.bad_checksums"),
            stat(clean, "counters.xbus.bad_checksums") + static_cast<double>(broken));
  EXPECT_EQ(stat(o.stats, "counters.imu.samples"),
            stat(clean, "counters.imu.samples") - static_cast<double>(broken));
  expect_poses_flow(o.replay, 2.0, "ImuChecksumEvery50");
  record("ImuChecksumEvery50",
         "broke " + std::to_string(broken) + " checksums; " + counters_text(o.stats));
}

}  // namespace
}  // namespace lins::reliability
