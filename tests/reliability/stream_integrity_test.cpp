// Stream integrity (issue 17, item 2): a flood of well-formed VLP-16 data packets from the
// sensor's own address, ~50 000/s for 10 s of the drive, each a copy of another packet of the
// same capture restamped within +-50 ms of the real stream. Before: 30 filter resets, 2 714
// scans dropped, 35 m of drift, and thousands of wrong poses marked tracking. Now: the forged
// packets are rejected per packet and counted (rate / interleaved / backwards), the drive ends
// where the clean one does, and the poses of the flood are published degraded, not tracking.
#include <gtest/gtest.h>

#include <cstring>

#include "tests/reliability/fixtures.hpp"
#include "tests/reliability/pcap_edit.hpp"
#include "tests/reliability/pose_consistency.hpp"

namespace lins::reliability {
namespace {

constexpr double kFloodStart = 3.0;  ///< s into the drive
constexpr double kFloodLength = 10.0;
constexpr TimeNs kForgedEveryNs = 20'000;  ///< 50 000 packets/s

std::uint32_t stamp_of(const UdpRecord& r) {
  std::uint32_t us = 0;
  std::memcpy(&us, r.data.data() + 1200, sizeof us);  // little-endian host, as the capture
  return us;
}

struct Flood {
  fs::path pcap;
  std::size_t forged = 0;
};

Flood make_flood() {
  const auto recs = read_pcap(city_drive().pcap());
  std::vector<std::size_t> data;  // indices of the real data packets, to copy from
  for (std::size_t i = 0; i < recs.size(); ++i) {
    if (recs[i].is_vlp16_data()) data.push_back(i);
  }
  const TimeNs from = recs.front().t + from_seconds(kFloodStart);
  const TimeNs to = from + from_seconds(kFloodLength);
  std::uint32_t lcg = 99;
  const auto next = [&lcg] {
    lcg = lcg * 1664525U + 1013904223U;
    return lcg >> 8;
  };
  Flood f;
  std::vector<UdpRecord> out;
  out.reserve(recs.size() + static_cast<std::size_t>(kFloodLength * 1e9 / kForgedEveryNs) + 16);
  std::uint32_t real_stamp = 0;
  bool have_real = false;
  for (std::size_t i = 0; i < recs.size(); ++i) {
    out.push_back(recs[i]);
    if (!recs[i].is_vlp16_data()) continue;
    real_stamp = stamp_of(recs[i]);
    have_real = true;
    const TimeNs until = i + 1 < recs.size() ? recs[i + 1].t : recs[i].t;
    for (TimeNs t = recs[i].t + kForgedEveryNs; have_real && t < until; t += kForgedEveryNs) {
      if (t < from || t >= to) continue;
      UdpRecord forged = recs[data[next() % data.size()]];
      const std::int64_t shift_us = static_cast<std::int64_t>(next() % 100'000U) - 50'000;
      shift_vlp16_stamp(forged, static_cast<std::int64_t>(real_stamp) + shift_us -
                                    static_cast<std::int64_t>(stamp_of(forged)));
      forged.t = t;
      out.push_back(std::move(forged));
      ++f.forged;
    }
  }
  f.pcap = fresh_dir("FloodInput") / "flood.pcap";
  write_pcap(f.pcap, out);
  return f;
}

TEST(ReliabilityStreamIntegrity, ForgedPacketFloodIsRejectedAndFlagged) {
  require_clean_baseline();
  const Flood flood = make_flood();
  ASSERT_GT(flood.forged, 0.9 * kFloodLength * 1e9 / kForgedEveryNs);
  const Replay r = replay(city_drive().config(), flood.pcap, city_drive().mtb(),
                          fresh_dir("Flood") / "out");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  expect_sane_outputs(r);
  const auto s = read_stats(r.stats());
  const auto clean = read_stats(city_clean().stats());
  const double rejected = stat(s, "counters.lidar.rejected_rate") +
                          stat(s, "counters.lidar.rejected_interleaved") +
                          stat(s, "counters.lidar.rejected_backwards");
  const auto forged = static_cast<double>(flood.forged);
  // A forgery passes only on the firing grid, within the latency floor and on the predicted
  // azimuth at once: well under 1 % of them.
  EXPECT_GE(rejected, 0.99 * forged);
  EXPECT_LE(rejected, forged);  // never more rejections than forgeries
  EXPECT_EQ(stat(s, "counters.estimator.resets"), stat(clean, "counters.estimator.resets"));
  EXPECT_EQ(stat(s, "counters.assembler.dropped_scans"), 0.0);
  EXPECT_EQ(stat(s, "counters.lidar.stream_switches"), 0.0);
  // The flood's poses are degraded: tracking falls by at least the flood's IMU samples
  // (400 Hz) less one scan of latency (the estimate is one scan late), and degraded grows.
  const double flood_poses = 400.0 * (kFloodLength - 0.2);
  EXPECT_LE(stat(s, "counters.poses.tracking"),
            stat(clean, "counters.poses.tracking") - flood_poses);
  EXPECT_GE(stat(s, "counters.poses.degraded"), stat(clean, "counters.poses.degraded") + flood_poses);
  const auto m = evaluate(city_drive().groundtruth(), r.odometry());
  ASSERT_TRUE(m.has_value());
  const double clean_drift = city_clean_metrics().end_drift_m;
  // The forgeries that pass (a few hundred among ~8 000 real packets of the flood) carry
  // points from elsewhere in the drive; the scans still register on the real majority.
  EXPECT_LE(m->end_drift_m, 2.0 * clean_drift + 0.3);
  // Issue 17, honest covariance: no pose is published tracking with its error beyond 3 sigma.
  const PoseConsistency c =
      pose_consistency(city_drive().groundtruth(), r.poses(), r.dir / "poses.cov");
  ASSERT_TRUE(c.ok);
  EXPECT_GT(c.tracking, 0U);
  EXPECT_EQ(c.tracking_outside, 0U) << "of " << c.tracking << " tracking poses";
  record("ForgedFlood",
         "forged " + std::to_string(flood.forged) + ", rejected rate " +
             fmt(stat(s, "counters.lidar.rejected_rate")) + " interleaved " +
             fmt(stat(s, "counters.lidar.rejected_interleaved")) + " backwards " +
             fmt(stat(s, "counters.lidar.rejected_backwards")) + "; end drift " +
             fmt(m->end_drift_m) + " m (clean " + fmt(clean_drift) + "); poses tracking " +
             fmt(stat(s, "counters.poses.tracking")) + " (clean " +
             fmt(stat(clean, "counters.poses.tracking")) + "), degraded " +
             fmt(stat(s, "counters.poses.degraded")) + ", resets " +
             fmt(stat(s, "counters.estimator.resets")) + "; in 3 sigma " +
             std::to_string(c.inside) + " of " + std::to_string(c.poses) + ", tracking beyond " +
             std::to_string(c.tracking_outside));
}

}  // namespace
}  // namespace lins::reliability
