// Input sanity (issue 17, item 1): one MTData2 frame with a value no MTi can send (NaN
// acceleration, inf rate of turn, 3e38 m/s^2) but a valid checksum, and garbage datagrams on
// the lidar's auxiliary (position) port. Before: every later pose NaN (or ~1e35 m) while
// marked tracking, and garbage counted as position packets. Now: the sample is dropped and
// counted before any filter, the outputs stay finite and the drive ends where the clean one
// does; garbage on the aux port is counted as aux errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/reliability/fixtures.hpp"
#include "tests/reliability/mtb_edit.hpp"
#include "tests/reliability/pcap_edit.hpp"

namespace lins::reliability {
namespace {

constexpr std::uint16_t kAcceleration = 0x4020;
constexpr std::uint16_t kRateOfTurn = 0x8020;

/// The city drive's IMU log with MTData2 frame number `which` (8 s into the drive at 400 Hz,
/// while driving) carrying `value` in component `index` of `xdi_type`.
fs::path poisoned_log(std::uint16_t xdi_type, std::size_t index, double value,
                      const std::string& name) {
  auto bytes = read_bytes(city_drive().mtb());
  std::size_t seen = 0;
  bool done = false;
  for (const XbusSpan& f : split_xbus(bytes)) {
    if (f.mid != 0x36 || seen++ < 3200) continue;
    done = set_mtdata2_value(bytes, f, xdi_type, index, value);
    break;
  }
  EXPECT_TRUE(done) << "no MTData2 frame with the item to poison";
  const fs::path mtb = fresh_dir(name + "Input") / "poisoned.mtb";
  write_bytes(mtb, bytes);
  return mtb;
}

void expect_sample_dropped(std::uint16_t xdi_type, std::size_t index, double value,
                           const char* counter, const std::string& name) {
  require_clean_baseline();
  const fs::path mtb = poisoned_log(xdi_type, index, value, name);
  const Replay r = replay(city_drive().config(), city_drive().pcap(), mtb, fresh_dir(name) / "out");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  expect_sane_outputs(r);
  const auto s = read_stats(r.stats());
  const auto clean = read_stats(city_clean().stats());
  EXPECT_EQ(stat(s, std::string("counters.imu.") + counter), 1.0);
  EXPECT_EQ(stat(s, "counters.imu.samples"), stat(clean, "counters.imu.samples") - 1.0);
  EXPECT_EQ(stat(s, "counters.estimator.nonfinite_resets"), 0.0);
  EXPECT_EQ(stat(s, "counters.output.nonfinite_poses"), 0.0);
  EXPECT_EQ(stat(s, "resets"), stat(clean, "resets"));
  // Every IMU sample still gives a pose (the dropped one excepted).
  EXPECT_EQ(read_tum(r.poses()).poses.size() + 1, read_tum(city_clean().poses()).poses.size());
  const auto m = evaluate(city_drive().groundtruth(), r.odometry());
  ASSERT_TRUE(m.has_value());
  const double clean_drift = city_clean_metrics().end_drift_m;
  // One 2.5 ms sample of 6400 missing: the propagation bridges 5 ms with its neighbours'
  // readings. Its effect on the end point is the integration error of that one interval
  // (far below 1 cm at city accelerations), then amplified at most by the run's own
  // sensitivity; 2 cm plus 5 % of the clean drift bounds it with room.
  EXPECT_LE(std::abs(m->end_drift_m - clean_drift), 0.02 + 0.05 * clean_drift);
  record(name, std::string(counter) + " " + fmt(stat(s, std::string("counters.imu.") + counter)) +
                   ", end drift " + fmt(m->end_drift_m) + " m (clean " + fmt(clean_drift) + ")");
}

TEST(ReliabilityInputSanity, NanAccelerationIsDropped) {
  expect_sample_dropped(kAcceleration, 0, std::numeric_limits<double>::quiet_NaN(),
                        "rejected_nonfinite", "NanAcceleration");
}

TEST(ReliabilityInputSanity, InfRateOfTurnIsDropped) {
  expect_sample_dropped(kRateOfTurn, 2, std::numeric_limits<double>::infinity(),
                        "rejected_nonfinite", "InfRateOfTurn");
}

TEST(ReliabilityInputSanity, AccelerationBeyondTheSensorRangeIsDropped) {
  expect_sample_dropped(kAcceleration, 1, 3e38, "rejected_out_of_range", "HugeAcceleration");
}

TEST(ReliabilityInputSanity, GarbageOnTheAuxPortIsCountedAsErrors) {
  require_clean_baseline();
  constexpr std::size_t kGarbage = 1000;
  const auto recs = read_pcap(city_drive().pcap());
  ASSERT_GT(recs.size(), kGarbage);
  std::uint32_t sensor_ip = 0;
  std::uint32_t dst_ip = 0;
  for (const auto& r : recs) {
    if (r.is_vlp16_data()) {
      sensor_ip = r.src_ip;
      dst_ip = r.dst_ip;
      break;
    }
  }
  std::vector<UdpRecord> out;
  std::uint32_t lcg = 4242;
  const auto next = [&lcg] {
    lcg = lcg * 1664525U + 1013904223U;
    return lcg >> 8;
  };
  const std::size_t every = recs.size() / kGarbage;
  std::size_t added = 0;
  for (std::size_t i = 0; i < recs.size(); ++i) {
    out.push_back(recs[i]);
    if (i % every != 0 || added == kGarbage) continue;
    UdpRecord g;
    g.t = recs[i].t + 1000;  // 1 us after its neighbour, from the sensor's own address
    g.src_ip = sensor_ip;
    g.src_port = 8308;
    g.dst_ip = dst_ip;
    g.dst_port = 8308;
    // Half of them the size of a position packet, so the layout (not the size) must reject it.
    const std::size_t size = added % 2 == 0 ? 512 : 1 + next() % 1400;
    g.data.resize(size);
    for (auto& b : g.data) b = static_cast<std::uint8_t>(next());
    out.push_back(std::move(g));
    ++added;
  }
  ASSERT_EQ(added, kGarbage);
  const fs::path pcap = fresh_dir("AuxGarbageInput") / "aux_garbage.pcap";
  write_pcap(pcap, out);
  const Replay r = replay(city_drive().config(), pcap, city_drive().mtb(),
                          fresh_dir("AuxGarbage") / "out");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  expect_sane_outputs(r);
  const auto s = read_stats(r.stats());
  const auto clean = read_stats(city_clean().stats());
  EXPECT_EQ(stat(s, "counters.lidar.aux_errors"),
            stat(clean, "counters.lidar.aux_errors") + static_cast<double>(kGarbage));
  EXPECT_EQ(stat(s, "counters.lidar.aux_packets"), stat(clean, "counters.lidar.aux_packets"));
  EXPECT_EQ(stat(s, "counters.lidar.decoded"), stat(clean, "counters.lidar.decoded"));
  record("AuxGarbage", "aux_errors " + fmt(stat(s, "counters.lidar.aux_errors")) +
                           ", aux_packets " + fmt(stat(s, "counters.lidar.aux_packets")) +
                           " (clean " + fmt(stat(clean, "counters.lidar.aux_packets")) + ")");
}

}  // namespace
}  // namespace lins::reliability
