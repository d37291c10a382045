// Lidar silent for 5 s, then back: poses must keep flowing at IMU rate through the blackout
// (IMU-only prediction), scan estimates must resume without a restart, and tracking after
// the blackout must be as good as in the clean run over the same stretch.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/reliability/fixtures.hpp"

namespace lins::reliability {
namespace {

/// The poses of `in` with stamps in [from, to], as a TUM file.
fs::path slice(const fs::path& in, double from, double to, const fs::path& out) {
  std::ofstream os(out);
  os.precision(9);
  for (const auto& p : read_tum(in).poses) {
    if (p.t < from || p.t > to) continue;
    os << std::fixed << p.t;
    for (const double v : p.v) os << ' ' << v;
    os << '\n';
  }
  return out;
}

TEST(ReliabilityBlackout, LidarSilentFiveSecondsRecovers) {
  require_clean_baseline();
  constexpr double kStart = 5.0;
  constexpr double kLength = 5.0;
  const Drive d = simulate("city", {"--lidar-blackout", "5:5"});
  const fs::path dir = fresh_dir("Blackout");
  const Replay r = replay(d.config(), d.pcap(), d.mtb(), dir / "out");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  expect_sane_outputs(r);
  const double t0 = start_time(d);
  const double b0 = t0 + kStart;
  const double b1 = b0 + kLength;

  // IMU-rate poses never stop (400 Hz: a 50 ms hole would mean the output stalled).
  const Tum poses = read_tum(r.poses());
  EXPECT_LT(max_gap(poses, b0 - 1.0, b1 + 1.0), 0.05);
  // No scan estimate inside the blackout (no lidar), estimates again within 1 s after it.
  const Tum odo = read_tum(r.odometry());
  std::size_t inside = 0;
  double first_after = 0;
  for (const auto& p : odo.poses) {
    if (p.t > b0 + 0.3 && p.t < b1) ++inside;
    if (p.t >= b1 && first_after == 0) first_after = p.t;
  }
  EXPECT_EQ(inside, 0U);
  ASSERT_GT(first_after, 0.0) << "no scan estimate after the blackout";
  EXPECT_LT(first_after - b1, 1.0);
  const auto clean_after = poses_after(read_tum(city_clean().odometry()), b1 + 1.0);
  EXPECT_GE(static_cast<double>(poses_after(odo, b1 + 1.0)),
            0.9 * static_cast<double>(clean_after));

  // Tracking after recovery: the SE(3)-aligned error from b1 + 1 s to the end, compared with
  // the clean run over the same stretch (the offset accumulated in the blackout is aligned away).
  const double end = t0 + kDriveSeconds;
  const auto faulted = evaluate(slice(d.groundtruth(), b1 + 1.0, end, dir / "gt_after.tum"),
                                slice(r.odometry(), b1 + 1.0, end, dir / "odo_after.tum"));
  const auto clean =
      evaluate(slice(city_drive().groundtruth(), b1 + 1.0, end, dir / "gt_clean.tum"),
               slice(city_clean().odometry(), b1 + 1.0, end, dir / "odo_clean.tum"));
  ASSERT_TRUE(faulted && clean);
  EXPECT_LE(faulted->ate_se3_m, 2.0 * clean->ate_se3_m);
  const auto whole = evaluate(d.groundtruth(), r.odometry());
  ASSERT_TRUE(whole);
  // The published status: IMU-only through the blackout (after the predictor's 0.5 s timeout),
  // then tracking again without a restart; the clean run is never IMU-only.
  const auto s = read_stats(r.stats());
  const double imu_only = stat(s, "counters.poses.imu_only");
  EXPECT_GT(imu_only, (kLength - 1.0) * 400.0);
  EXPECT_LT(imu_only, (kLength + 0.5) * 400.0);
  EXPECT_GE(stat(s, "counters.poses.imu_only_recoveries"), 1.0);
  EXPECT_GT(stat(s, "counters.poses.tracking"), 0.5 * 400.0 * kDriveSeconds);
  const auto clean_stats = read_stats(city_clean().stats());
  EXPECT_EQ(stat(clean_stats, "counters.poses.imu_only"), 0.0);
  EXPECT_EQ(stat(clean_stats, "counters.poses.imu_only_recoveries"), 0.0);
  record("LidarBlackout5s",
         "max pose gap in blackout " + fmt(max_gap(poses, b0 - 1.0, b1 + 1.0)) +
             " s, first scan estimate " + fmt(first_after - b1) +
             " s after, ATE SE3 after recovery " + fmt(faulted->ate_se3_m) +
             " m (clean same stretch " + fmt(clean->ate_se3_m) + "), whole-run end drift " +
             fmt(whole->end_drift_m) + " m (clean " + fmt(city_clean_metrics().end_drift_m) +
             "), resets " + fmt(stat(s, "resets")) + ", estimator.imu_gaps " +
             fmt(stat(s, "counters.estimator.imu_gaps")) + ", output.estimates_too_old " +
             fmt(stat(s, "counters.output.estimates_too_old")) + ", poses imu_only " +
             fmt(imu_only) + " tracking " + fmt(stat(s, "counters.poses.tracking")) +
             " degraded " + fmt(stat(s, "counters.poses.degraded")) + " recoveries " +
             fmt(stat(s, "counters.poses.imu_only_recoveries")));
}

}  // namespace
}  // namespace lins::reliability
