// End-to-end LIO on synthetic scenes: recovery of the known motion with the known 6-DoF
// extrinsic, degradation with a wrong one, degeneracy in an open scene, divergence handling,
// initialization while moving, and zero allocation per scan.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lins/estimator/lidar_inertial_odometry.hpp"
#include "tests/estimator/lio_harness.hpp"
#include "tests/support/alloc_counter.hpp"

namespace lins::estimator {
namespace {

using test::RunSummary;
using test::Sequence;
using test::SequenceSpec;

using test::courtyard_sequence;

RunSummary run(const Sequence& seq, const Eigen::Isometry3d& extrinsic,
               EstimatorParams params = {}) {
  LidarInertialOdometry lio(test::to_config(extrinsic), ImuNoise{}, test::vlp16_geometry(), params);
  return test::run_lio(seq, lio);
}

void print(const char* name, const RunSummary& s) {
  std::printf(
      "[%s] distance %.2f m, final error %.4f m / %.4f deg, max %.4f m, tracking %u degen %u reset "
      "%u init %u\n",
      name, s.distance, s.final_translation_error, s.final_rotation_error * 57.29578,
      s.max_translation_error, s.tracking, s.degenerate, s.resets, s.initializing);
}

TEST(EstimatorLio, RecoversKnownMotionWithKnownExtrinsic) {
  const Sequence& seq = courtyard_sequence();
  const RunSummary s = run(seq, seq.lidar_in_body);
  print("lio", s);
  ASSERT_GT(s.distance, 4.0);
  EXPECT_EQ(s.resets, 0u);
  EXPECT_GE(s.tracking, 40u);
  EXPECT_LT(s.final_translation_error, 0.01 * s.distance);
  EXPECT_LT(s.final_rotation_error, 0.3 * 3.14159 / 180.0);
  // Per-scan relative motion against the ground truth.
  double worst = 0.0;
  for (std::size_t i = 1; i < s.results.size(); ++i) {
    const auto& r = s.results[i];
    if (r.status != OdometryStatus::kTracking) continue;
    const double t1 = static_cast<double>(r.time - seq.base_ns) * 1e-9;
    const double t0 = static_cast<double>(s.results[i - 1].time - seq.base_ns) * 1e-9;
    const Eigen::Isometry3d gt = seq.trajectory.pose(t0).inverse() * seq.trajectory.pose(t1);
    worst = std::max(worst, (gt.translation() - r.relative_pose.translation()).norm());
  }
  std::printf("worst relative translation error %.4f m\n", worst);
  EXPECT_LT(worst, 0.02);
}

TEST(EstimatorLio, LidarUpdateCorrectsBiasedImu) {
  // An accelerometer bias appearing after initialization: IMU-only dead reckoning drifts by
  // metres, the lidar update keeps the error at centimetres.
  SequenceSpec spec;
  spec.duration_s = 5.0;
  spec.accel_noise = 0.02;
  spec.gyro_noise = 0.002;
  Sequence seq = test::make_sequence(test::courtyard_scene(), spec, test::rig_extrinsic());
  for (ImuSample& s : seq.imu) {
    if (s.time - seq.base_ns > 1'100'000'000) s.accel[1] += 0.3;
  }
  EstimatorParams imu_only;
  imu_only.filter.lidar_update = false;
  const RunSummary dead = run(seq, seq.lidar_in_body, imu_only);
  const RunSummary lio = run(seq, seq.lidar_in_body);
  print("imu-only", dead);
  print("lio", lio);
  EXPECT_GT(dead.final_translation_error, 1.0);
  EXPECT_LT(lio.final_translation_error, 0.1);
}

TEST(EstimatorLio, WrongExtrinsicDegradesResult) {
  const Sequence& seq = courtyard_sequence();
  const RunSummary good = run(seq, seq.lidar_in_body);
  Eigen::Isometry3d rot_only = seq.lidar_in_body;
  rot_only.translation().setZero();  // right rotation, wrong lever arm
  const RunSummary no_lever = run(seq, rot_only);
  Eigen::Isometry3d wrong_rot = seq.lidar_in_body;
  wrong_rot.linear() =
      Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()) * seq.lidar_in_body.linear();
  const RunSummary bad_rot = run(seq, wrong_rot);
  print("good", good);
  print("no lever arm", no_lever);
  print("rotation off 5.7 deg", bad_rot);
  EXPECT_GT(no_lever.max_translation_error, 1.5 * good.max_translation_error);
  EXPECT_GT(no_lever.final_rotation_error, 1.5 * good.final_rotation_error);
  EXPECT_GT(bad_rot.final_translation_error, 3.0 * good.final_translation_error);
}

std::uint32_t inconsistent_scans(const RunSummary& s) {
  std::uint32_t n = 0;
  for (const OdometryResult& r : s.results) {
    if (r.inconsistent) {
      // Degraded, or the scan that ended a long enough run of them with a reset.
      if (r.status == OdometryStatus::kReset) {
        EXPECT_EQ(r.reset_reason, ResetReason::kInconsistent);
      } else {
        EXPECT_EQ(r.status, OdometryStatus::kDegraded);
      }
      ++n;
    }
  }
  return n;
}

TEST(EstimatorLio, WrongExtrinsicIsReportedInconsistent) {
  // Issue 7: a 35 deg roll error of the extrinsic makes the lidar motion disagree with the
  // IMU's every scan; the windowed NIS test reports it, the right extrinsic never trips it.
  const Sequence& seq = courtyard_sequence();
  const RunSummary good = run(seq, seq.lidar_in_body);
  Eigen::Isometry3d wrong = seq.lidar_in_body;
  wrong.linear() = Eigen::AngleAxisd(0.61, Eigen::Vector3d::UnitX()) * seq.lidar_in_body.linear();
  const RunSummary bad = run(seq, wrong);
  print("rotation off 35 deg", bad);
  EXPECT_EQ(inconsistent_scans(good), 0U);
  EXPECT_GT(inconsistent_scans(bad), 0U);
  for (const OdometryResult& r : bad.results) EXPECT_TRUE(std::isfinite(r.mean_nis));
}

TEST(EstimatorLio, PersistentInconsistencyResetsTheFilter) {
  // Issue 7: when lidar and IMU keep disagreeing, the filter is treated as diverged: after
  // inconsistent_reset_scans flagged scans in a row it restarts from the last consistent biases
  // (reported as a reset). The right extrinsic never gets there.
  const Sequence& seq = courtyard_sequence();
  EstimatorParams params;
  params.filter.consistency_window = 5;
  params.filter.inconsistent_reset_scans = 3;
  const RunSummary good = run(seq, seq.lidar_in_body, params);
  Eigen::Isometry3d wrong = seq.lidar_in_body;
  wrong.linear() = Eigen::AngleAxisd(0.61, Eigen::Vector3d::UnitX()) * seq.lidar_in_body.linear();
  const RunSummary bad = run(seq, wrong, params);
  print("rotation off 35 deg, reset after 3", bad);
  const auto inconsistency_resets = [](const RunSummary& s) {
    std::uint32_t n = 0;
    for (const OdometryResult& r : s.results) {
      n += r.reset_reason == ResetReason::kInconsistent ? 1U : 0U;
      EXPECT_TRUE(r.pose.matrix().allFinite());
    }
    return n;
  };
  EXPECT_EQ(inconsistency_resets(good), 0U);
  EXPECT_GE(inconsistency_resets(bad), 1U);
  EXPECT_GE(bad.resets, inconsistency_resets(bad));
  params.filter.inconsistent_reset_scans = 0;  // off: flagged, never reset
  EXPECT_EQ(inconsistency_resets(run(seq, wrong, params)), 0U);
}

TEST(EstimatorLio, OpenGroundIsReportedDegenerate) {
  SequenceSpec spec;
  spec.duration_s = 3.0;
  const Sequence seq = test::make_sequence(test::open_ground_scene(), spec, test::rig_extrinsic());
  LidarInertialOdometry lio(test::to_config(seq.lidar_in_body), ImuNoise{}, test::vlp16_geometry());
  const RunSummary s = test::run_lio(seq, lio);
  print("open ground", s);
  EXPECT_EQ(s.resets, 0u);
  EXPECT_GT(s.degenerate, 10u);
  std::uint32_t with_three = 0;
  for (const auto& r : s.results) {
    if (r.status == OdometryStatus::kDegraded && r.degeneracy.directions >= 3) ++with_three;
    EXPECT_TRUE(r.pose.matrix().allFinite());
  }
  EXPECT_GT(with_three, 10u);
  // The IMU carries the unobservable directions: still close to the truth over 1.8 s of motion.
  EXPECT_LT(s.final_translation_error, 0.1);
  EXPECT_GT(lio.counters().degenerate_scans, 10u);
}

TEST(EstimatorLio, DivergenceIsDetectedAndRecovered) {
  const Sequence& seq = courtyard_sequence();
  LidarInertialOdometry lio(test::to_config(seq.lidar_in_body), ImuNoise{}, test::vlp16_geometry());
  const std::int64_t t_bad0 = seq.base_ns + 3'000'000'000, t_bad1 = seq.base_ns + 3'050'000'000;
  const RunSummary s = test::run_lio(seq, lio, [&](ImuSample& imu) {
    if (imu.time >= t_bad0 && imu.time < t_bad1) imu.accel[0] = 5000.0;  // saturated garbage
    if (imu.time == seq.imu[1500].time) imu.gyro[2] = std::numeric_limits<double>::quiet_NaN();
  });
  print("fault", s);
  EXPECT_GE(s.resets, 1u);
  EXPECT_EQ(lio.counters().imu_nonfinite, 1u);
  for (const auto& r : s.results) {
    EXPECT_TRUE(r.pose.matrix().allFinite());
    EXPECT_TRUE(r.pose_covariance.allFinite());
  }
  // Tracking resumes after the reset.
  EXPECT_EQ(s.results.back().status, OdometryStatus::kTracking);
}

TEST(EstimatorLio, NonFiniteStateIsResetAndNotReportedTracking) {
  // A finite reading that overflows the propagation (the largest double, in m/s^2) makes the
  // state non-finite: reset from the last good state with its own reason and counter, no
  // non-finite pose, and the scans the consistency test cannot vouch for are not tracking.
  const Sequence& seq = courtyard_sequence();
  LidarInertialOdometry lio(test::to_config(seq.lidar_in_body), ImuNoise{}, test::vlp16_geometry());
  const TimeNs t_bad = seq.imu[1200].time;
  const RunSummary s = test::run_lio(seq, lio, [&](ImuSample& imu) {
    if (imu.time == t_bad) imu.accel = {std::numeric_limits<double>::max(), 0.0, 0.0};
  });
  print("overflow", s);
  // The sample is used twice (interpolated at one scan end, integrated in the next scan):
  // each time a reset of its own kind, and no other.
  EXPECT_GE(lio.counters().nonfinite_resets, 1u);
  EXPECT_EQ(lio.counters().resets, lio.counters().nonfinite_resets);
  std::size_t reset_at = s.results.size();
  for (std::size_t k = 0; k < s.results.size(); ++k) {
    const auto& r = s.results[k];
    EXPECT_TRUE(r.pose.matrix().allFinite()) << k;
    EXPECT_TRUE(r.pose_covariance.allFinite()) << k;
    if (r.reset_reason == ResetReason::kNonFinite && reset_at == s.results.size()) reset_at = k;
  }
  ASSERT_LT(reset_at, s.results.size());
  ASSERT_GT(reset_at, 0u);
  // The published covariance follows: the reset scan's guessed motion (constant velocity,
  // init_velocity_std_moving = 2 m/s over ~0.1 s) adds about (0.2 m)^2 per axis.
  for (int a = 0; a < 3; ++a) {
    EXPECT_GT(s.results[reset_at].pose_covariance(a, a),
              s.results[reset_at - 1].pose_covariance(a, a) + 0.5 * 0.2 * 0.2)
        << a;
  }
  const std::uint32_t window = lio.params().filter.consistency_window;
  for (std::size_t k = reset_at + 1; k <= reset_at + window && k < s.results.size(); ++k) {
    EXPECT_NE(s.results[k].status, OdometryStatus::kTracking) << k;
  }
  EXPECT_GE(lio.counters().unverified_scans, 1u);
}

TEST(EstimatorLio, InitializesWhileMovingSlowly) {
  SequenceSpec spec;
  spec.duration_s = 4.0;
  spec.t_move = -2.0;  // already moving at constant speed (ramp ends at -0.5 s)
  spec.speed = 0.8;
  spec.wiggle = 0.2;
  spec.accel_noise = 0.02;
  spec.gyro_noise = 0.002;
  const Sequence seq = test::make_sequence(test::courtyard_scene(), spec, test::rig_extrinsic());
  const RunSummary s = run(seq, seq.lidar_in_body);
  print("moving start", s);
  EXPECT_LE(s.initializing, 12u);
  EXPECT_GT(s.tracking, 20u);
  EXPECT_EQ(s.resets, 0u);
  EXPECT_LT(s.final_translation_error, 0.1);
}

TEST(EstimatorLio, NoAllocationPerScanAfterWarmUp) {
  const Sequence& seq = courtyard_sequence();
  LidarInertialOdometry lio(test::to_config(seq.lidar_in_body), ImuNoise{}, test::vlp16_geometry());
  std::size_t next_imu = 0;
  std::uint64_t allocations = 0;
  std::uint32_t measured = 0;
  for (std::size_t k = 0; k < seq.scans.size(); ++k) {
    const auto& rs = seq.scans[k];
    lins::test::AllocationScope scope;
    while (next_imu < seq.imu.size() && seq.imu[next_imu].time <= rs.scan.end_time + 3'000'000) {
      lio.process_imu(seq.imu[next_imu++]);
    }
    const OdometryResult r = lio.process_scan(rs.scan);
    if (k >= 15) {
      allocations += scope.count();
      ++measured;
      EXPECT_EQ(r.status, OdometryStatus::kTracking);
    }
  }
  EXPECT_GT(measured, 30u);
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace lins::estimator
