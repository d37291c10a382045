// Tests of the IMU-rate output predictor on analytic IMU data from a circular drive.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "lins/fusion/imu_rate_predictor.hpp"
#include "tests/support/alloc_counter.hpp"

namespace lins::fusion {
namespace {

constexpr double kRadius = 20.0;  // m
constexpr double kOmega = 0.25;   // rad/s -> 5 m/s
constexpr double kG = 9.80665;
constexpr TimeNs kT0 = 1'700'000'000LL * kNsPerSec;
constexpr TimeNs kImuPeriod = 2'500'000;  // 400 Hz

NavState truth_at(TimeNs t) {
  const double s = to_seconds(t - kT0);
  NavState n;
  n.time = t;
  n.p = {kRadius * std::sin(kOmega * s), kRadius * (1 - std::cos(kOmega * s)), 0.0};
  n.v = {kRadius * kOmega * std::cos(kOmega * s), kRadius * kOmega * std::sin(kOmega * s), 0.0};
  n.q = Eigen::Quaterniond(Eigen::AngleAxisd(kOmega * s, Eigen::Vector3d::UnitZ()));
  return n;
}

ImuSample imu_at(TimeNs t) {
  const NavState n = truth_at(t);
  const double s = to_seconds(t - kT0);
  const Eigen::Vector3d a_world(-kRadius * kOmega * kOmega * std::sin(kOmega * s),
                                kRadius * kOmega * kOmega * std::cos(kOmega * s), 0.0);
  const Eigen::Vector3d f = n.q.inverse() * (a_world - Eigen::Vector3d(0, 0, -kG));
  ImuSample m;
  m.time = t;
  m.accel = {f.x(), f.y(), f.z()};
  m.gyro = {0.0, 0.0, kOmega};
  return m;
}

Eigen::Matrix<double, 6, 6> small_cov() {
  return Eigen::Matrix<double, 6, 6>::Identity() * 1e-4;
}

TEST(FusionPredictor, InitializingUntilTheFirstEstimate) {
  ImuRatePredictor pred(PredictorParams{});
  const PublishedPose out = pred.process_imu(imu_at(kT0));
  EXPECT_EQ(out.status, PoseStatus::kInitializing);
  EXPECT_EQ(out.time, kT0);
}

TEST(FusionPredictor, DelayedEstimatesGiveAccuratePosesAtEveryImuSample) {
  ImuRatePredictor pred(PredictorParams{});
  double max_err = 0;
  TimeNs last_time = 0;
  int published = 0;
  const int n = 400 * 20;  // 20 s
  for (int k = 0; k < n; ++k) {
    const TimeNs t = kT0 + k * kImuPeriod;
    const PublishedPose out = pred.process_imu(imu_at(t));
    ++published;
    EXPECT_GT(out.time, last_time);
    last_time = out.time;
    // Every 100 ms, the estimate of 100 ms ago arrives (one scan late), mid-way between samples.
    if (k % 40 == 0 && k >= 40) {
      NavState est = truth_at(t - 100'000'000 - 1'000'000);
      pred.process_estimate(est, small_cov(), PoseStatus::kTracking, false);
    }
    if (k > 80) {
      EXPECT_EQ(out.status, PoseStatus::kTracking);
      max_err = std::max(max_err, (out.p - truth_at(t).p).norm());
    }
  }
  EXPECT_EQ(published, n);
  EXPECT_LT(max_err, 0.01) << "re-propagated pose vs truth";
}

TEST(FusionPredictor, CorrectionsAreBlendedWithoutJumps) {
  PredictorParams params;
  ImuRatePredictor pred(params);
  Eigen::Vector3d prev_p = Eigen::Vector3d::Zero();
  bool have_prev = false;
  double max_excess = 0;
  const Eigen::Vector3d error(0.6, -0.3, 0.0);  // the first estimate is 0.67 m off
  for (int k = 0; k < 400 * 6; ++k) {
    const TimeNs t = kT0 + k * kImuPeriod;
    const PublishedPose out = pred.process_imu(imu_at(t));
    if (k == 40) {
      NavState est = truth_at(t);
      est.p += error;
      pred.process_estimate(est, small_cov(), PoseStatus::kTracking, false);
    } else if (k > 40 && k % 40 == 0) {
      pred.process_estimate(truth_at(t - 100'000'000), small_cov(), PoseStatus::kTracking, false);
    }
    if (k == 81) {  // just after the first correct estimate: not snapped, still ~0.67 m off
      EXPECT_GT((out.p - truth_at(t).p).norm(), 0.6);
    }
    if (have_prev && k > 41) {
      // The published step minus the true motion is the correction applied in this step.
      const Eigen::Vector3d motion = truth_at(t).p - truth_at(t - kImuPeriod).p;
      max_excess = std::max(max_excess, (out.p - prev_p - motion).norm());
      // Velocity is consistent with successive positions.
      EXPECT_NEAR((out.p - prev_p).norm() / to_seconds(kImuPeriod), out.v.norm(), 0.6);
    }
    prev_p = out.p;
    have_prev = k > 40;
  }
  // Each step differs from the true motion by at most the correction speed bound.
  EXPECT_LE(max_excess, params.max_correction_speed * to_seconds(kImuPeriod) + 1e-6);
  EXPECT_GT(max_excess, 0.5 * params.max_correction_speed * to_seconds(kImuPeriod));
  // After 6 s the published pose has converged onto the corrected estimate.
  const PublishedPose last = pred.process_imu(imu_at(kT0 + 400 * 6 * kImuPeriod));
  EXPECT_LT((last.p - truth_at(last.time).p).norm(), 0.01);
}

TEST(FusionPredictor, ResetSnapsOnceAndCountsAndStaleEstimateMeansImuOnly) {
  ImuRatePredictor pred(PredictorParams{});
  for (int k = 0; k <= 40; ++k) pred.process_imu(imu_at(kT0 + k * kImuPeriod));
  pred.process_estimate(truth_at(kT0 + 40 * kImuPeriod), small_cov(), PoseStatus::kTracking, false);
  NavState jumped = truth_at(kT0 + 40 * kImuPeriod);
  jumped.p += Eigen::Vector3d(1.0, 0, 0);
  pred.process_estimate(jumped, small_cov(), PoseStatus::kTracking, true);
  PublishedPose out = pred.process_imu(imu_at(kT0 + 41 * kImuPeriod));
  EXPECT_EQ(out.status, PoseStatus::kReset);
  EXPECT_EQ(out.reset_counter, 1U);
  EXPECT_NEAR((out.p - truth_at(out.time).p).x(), 1.0, 0.01);  // applied at once
  out = pred.process_imu(imu_at(kT0 + 42 * kImuPeriod));
  EXPECT_EQ(out.status, PoseStatus::kTracking);
  for (int k = 43; k < 43 + 400; ++k) out = pred.process_imu(imu_at(kT0 + k * kImuPeriod));
  EXPECT_EQ(out.status, PoseStatus::kImuOnly);
  EXPECT_GT(out.covariance(0, 0), 1e-4 + 0.04);  // variance grows while predicting
}

TEST(FusionPredictor, NoAllocationInSteadyState) {
  ImuRatePredictor pred(PredictorParams{});
  for (int k = 0; k < 100; ++k) pred.process_imu(imu_at(kT0 + k * kImuPeriod));
  lins::test::AllocationScope scope;
  for (int k = 100; k < 3000; ++k) {
    const TimeNs t = kT0 + k * kImuPeriod;
    pred.process_imu(imu_at(t));
    if (k % 40 == 0)
      pred.process_estimate(truth_at(t - 100'000'000), small_cov(), PoseStatus::kTracking, false);
  }
  EXPECT_EQ(scope.count(), 0U);
}

bool finite(const PublishedPose& p) {
  return p.p.allFinite() && p.q.coeffs().allFinite() && p.v.allFinite() && p.omega.allFinite() &&
         p.covariance.allFinite();
}

/// Runs 2 s of the circular drive with an estimate every 100 ms; `poison(k, sample)` may spoil
/// sample k. Returns every published pose.
template <typename Poison>
std::vector<PublishedPose> drive_with(ImuRatePredictor& pred, Poison&& poison) {
  std::vector<PublishedPose> out;
  for (int k = 0; k < 800; ++k) {
    const TimeNs t = kT0 + k * kImuPeriod;
    ImuSample s = imu_at(t);
    poison(k, s);
    out.push_back(pred.process_imu(s));
    if (k % 40 == 0 && k >= 40) {
      pred.process_estimate(truth_at(t - 100'000'000), small_cov(), PoseStatus::kTracking, false);
    }
  }
  return out;
}

TEST(FusionPredictor, NonFiniteSampleIsNotIntegrated) {
  ImuRatePredictor pred(PredictorParams{});
  const auto poses = drive_with(pred, [](int k, ImuSample& s) {
    if (k == 300) s.accel[0] = std::numeric_limits<double>::quiet_NaN();
    if (k == 500) s.gyro[2] = std::numeric_limits<double>::infinity();
  });
  EXPECT_EQ(pred.rejected_samples(), 2U);
  EXPECT_EQ(pred.nonfinite_outputs(), 0U);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    ASSERT_TRUE(finite(poses[k])) << k;
    if (k > 80) {
      EXPECT_LT((poses[k].p - truth_at(poses[k].time).p).norm(), 0.02) << k;
    }
  }
}

TEST(FusionPredictor, NonFinitePoseIsNeverPublishedAsTracking) {
  // A finite sample that overflows the propagation (the largest double, in m/s^2; the front
  // end drops anything beyond the sensor's range first): the predictor holds the last finite
  // pose, degraded, until the estimates are newer than the bad sample.
  ImuRatePredictor pred(PredictorParams{});
  const auto poses = drive_with(pred, [](int k, ImuSample& s) {
    const double big = std::numeric_limits<double>::max();
    if (k == 300) s.accel = {big, big, big};
  });
  EXPECT_GT(pred.nonfinite_outputs(), 0U);
  std::size_t degraded = 0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    ASSERT_TRUE(finite(poses[k])) << k;
    if (poses[k].status == PoseStatus::kDegraded) ++degraded;
  }
  EXPECT_EQ(degraded, pred.nonfinite_outputs());
  EXPECT_EQ(poses.back().status, PoseStatus::kTracking);  // once the bad sample left the ring
}

TEST(FusionPredictor, NonFiniteEstimateIsIgnored) {
  ImuRatePredictor pred(PredictorParams{});
  (void)drive_with(pred, [](int, ImuSample&) {});
  NavState bad = truth_at(kT0 + 790 * kImuPeriod);
  bad.p.x() = std::numeric_limits<double>::quiet_NaN();
  pred.process_estimate(bad, small_cov(), PoseStatus::kTracking, false);
  Eigen::Matrix<double, 6, 6> cov = small_cov();
  cov(2, 2) = std::numeric_limits<double>::infinity();
  pred.process_estimate(truth_at(kT0 + 790 * kImuPeriod), cov, PoseStatus::kTracking, false);
  EXPECT_EQ(pred.rejected_estimates(), 2U);
  const PublishedPose out = pred.process_imu(imu_at(kT0 + 800 * kImuPeriod));
  EXPECT_TRUE(finite(out));
  EXPECT_LT((out.p - truth_at(out.time).p).norm(), 0.02);
}

}  // namespace
}  // namespace lins::fusion
