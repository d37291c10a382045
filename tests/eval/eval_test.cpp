// lins-eval metrics: zero on identical trajectories, and exactly the drift, rotation and offset
// that were injected into a copy of the ground truth.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lins/common/angles.hpp"
#include "tools/lins-eval/alignment.hpp"
#include "tools/lins-eval/metrics.hpp"

namespace lins::eval {
namespace {

// A 2 minute drive at 5 m/s: straight, a curve, climbing slightly, 10 Hz.
std::vector<TumPose> make_gt() {
  std::vector<TumPose> out;
  const TimeNs t0 = 1'717'229'700 * kNsPerSec;
  for (int i = 0; i <= 1200; ++i) {
    const double t = i * 0.1;
    const double yaw = 0.3 * std::sin(t / 20.0);
    TumPose p;
    p.time = t0 + i * 100 * kNsPerMs;
    p.p = Eigen::Vector3d(5.0 * t, 40.0 * std::sin(t / 25.0), 0.02 * t);
    p.q = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.02 * std::sin(t), Eigen::Vector3d::UnitX()));
    out.push_back(p);
  }
  return out;
}

std::vector<double> path_lengths(const std::vector<TumPose>& gt) {
  std::vector<double> d(gt.size(), 0.0);
  for (std::size_t i = 1; i < gt.size(); ++i) d[i] = d[i - 1] + (gt[i].p - gt[i - 1].p).norm();
  return d;
}

EvalResult score(const std::vector<TumPose>& gt, const std::vector<TumPose>& est) {
  return evaluate(associate(gt, est));
}

TEST(EvalMetrics, GroundTruthAgainstItselfIsZero) {
  const auto gt = make_gt();
  const EvalResult r = score(gt, gt);
  EXPECT_EQ(r.pairs, gt.size());
  EXPECT_NEAR(r.end_drift_m, 0.0, 1e-9);
  EXPECT_NEAR(r.ate_rmse_4dof_m, 0.0, 1e-9);
  EXPECT_NEAR(r.ate_rmse_se3_m, 0.0, 1e-9);
  EXPECT_NEAR(r.max_error_anchored_m, 0.0, 1e-9);
  EXPECT_NEAR(r.rpe_translation_pct, 0.0, 1e-9);
  EXPECT_NEAR(r.rpe_rotation_deg_per_100m, 0.0, 1e-6);
  ASSERT_FALSE(r.relative.empty());
  EXPECT_EQ(r.relative.front().length_m, 100.0);
}

TEST(EvalMetrics, ReportsInjectedLinearDrift) {
  const auto gt = make_gt();
  const auto d = path_lengths(gt);
  auto est = gt;
  const Eigen::Vector3d dir = Eigen::Vector3d(1.0, 2.0, 0.5).normalized();
  for (std::size_t i = 0; i < est.size(); ++i) est[i].p += 0.02 * d[i] * dir;  // 2 % of distance
  const EvalResult r = score(gt, est);
  EXPECT_NEAR(r.distance_m, d.back(), 1e-9);
  EXPECT_NEAR(r.end_drift_pct, 2.0, 1e-9);
  EXPECT_NEAR(r.end_drift_m, 0.02 * d.back(), 1e-9);
  EXPECT_NEAR(r.max_error_anchored_m, 0.02 * d.back(), 1e-9);
  EXPECT_GT(r.ate_rmse_se3_m, 0.1);
  EXPECT_LT(r.ate_rmse_se3_m, r.end_drift_m);
}

TEST(EvalMetrics, ReportsInjectedHeightDriftSignedAndInPercent) {
  const auto gt = make_gt();
  const auto d = path_lengths(gt);
  auto est = gt;
  // Sinks by 0.3 % of distance; a horizontal error of 1 % on top must not count as height.
  for (std::size_t i = 0; i < est.size(); ++i) {
    est[i].p.z() -= 0.003 * d[i];
    est[i].p.x() += 0.01 * d[i];
  }
  const EvalResult r = score(gt, est);
  EXPECT_NEAR(r.end_height_drift_m, -0.003 * d.back(), 1e-9);
  EXPECT_NEAR(r.end_height_drift_pct, 0.3, 1e-9);
  EXPECT_NEAR(r.max_height_error_m, 0.003 * d.back(), 1e-9);
  EXPECT_GT(r.end_drift_pct, 1.0);
  const EvalResult same = score(gt, gt);
  EXPECT_NEAR(same.end_height_drift_pct, 0.0, 1e-9);
  EXPECT_NEAR(same.max_height_error_m, 0.0, 1e-9);
}

TEST(EvalMetrics, RigidRotationAndOffsetVanishAfterAnchoringAndAlignment) {
  const auto gt = make_gt();
  auto est = gt;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(35.0 * kDegToRad, Eigen::Vector3d::UnitZ())).toRotationMatrix();
  t.translation() = Eigen::Vector3d(12.0, -7.0, 3.0);
  for (auto& p : est) {
    const Eigen::Isometry3d m = t * p.pose();
    p.p = m.translation();
    p.q = Eigen::Quaterniond(m.linear());
  }
  const EvalResult r = score(gt, est);
  EXPECT_NEAR(r.end_drift_m, 0.0, 1e-7);
  EXPECT_NEAR(r.ate_rmse_4dof_m, 0.0, 1e-7);
  EXPECT_NEAR(r.ate_rmse_se3_m, 0.0, 1e-7);
  EXPECT_NEAR(r.rpe_translation_pct, 0.0, 1e-7);
  EXPECT_NEAR(r.rpe_rotation_deg_per_100m, 0.0, 1e-5);
}

TEST(EvalMetrics, ConstantOffsetIsRemovedByAnchoringNotIgnoredByRawAte) {
  const auto gt = make_gt();
  auto est = gt;
  for (auto& p : est) p.p += Eigen::Vector3d(3.0, 4.0, 0.0);
  const EvalResult r = score(gt, est);
  EXPECT_NEAR(r.end_drift_m, 0.0, 1e-9);
  EXPECT_NEAR(r.ate_rmse_se3_m, 0.0, 1e-9);
  EXPECT_NEAR(r.ate_rmse_4dof_m, 0.0, 1e-9);
}

// A heading that drifts by k rad per metre: every segment of length L has a relative rotation
// error of k L, i.e. k * 180/pi * 100 deg/100 m, and the end heading is off by k * distance.
TEST(EvalMetrics, ReportsHeadingDriftPerHundredMetres) {
  std::vector<TumPose> gt;
  std::vector<TumPose> est;
  const double k = 0.5 * kDegToRad / 100.0;  // 0.5 deg per 100 m
  Eigen::Vector3d pe = Eigen::Vector3d::Zero();
  for (int i = 0; i <= 600; ++i) {  // 300 m at 5 m/s, 10 Hz, straight along x
    TumPose g;
    g.time = (1000 + i) * 100 * kNsPerMs;
    g.p = Eigen::Vector3d(0.5 * i, 0.0, 0.0);
    gt.push_back(g);
    TumPose e = g;
    const double yaw = k * 0.5 * i;
    if (i > 0)
      pe += 0.5 * Eigen::Vector3d(std::cos(k * 0.5 * (i - 1)), std::sin(k * 0.5 * (i - 1)), 0);
    e.p = pe;
    e.q = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    est.push_back(e);
  }
  const EvalResult r = score(gt, est);
  EXPECT_NEAR(r.rpe_rotation_deg_per_100m, 0.5, 1e-6);
  EXPECT_NEAR(r.end_yaw_drift_deg, 0.5 * 3.0, 1e-6);
  ASSERT_EQ(r.relative.size(), 2U);  // 100 and 200 m segments fit in 300 m
  EXPECT_GT(r.end_drift_m, 0.5 * 300.0 * 3.0 * kDegToRad / 2.0 * 0.9);  // lateral error ~ k L^2 / 2
}

TEST(EvalMetrics, InterpolatesGroundTruthBetweenSamples) {
  const auto gt = make_gt();
  std::vector<TumPose> est;
  for (std::size_t i = 0; i + 1 < gt.size(); i += 7) {  // halfway between GT samples
    TumPose e;
    e.time = (gt[i].time + gt[i + 1].time) / 2;
    e.p = 0.5 * (gt[i].p + gt[i + 1].p);
    e.q = gt[i].q.slerp(0.5, gt[i + 1].q);
    est.push_back(e);
  }
  const EvalResult r = score(gt, est);
  EXPECT_NEAR(r.ate_rmse_se3_m, 0.0, 1e-9);
  EXPECT_NEAR(r.end_drift_m, 0.0, 1e-9);
}

TEST(EvalMetrics, NonOverlappingAndEmptyInputsGiveNoPairs) {
  const auto gt = make_gt();
  auto late = gt;
  for (auto& p : late) p.time += 1000 * kNsPerSec;
  EXPECT_TRUE(associate(gt, late).empty());
  EXPECT_TRUE(associate({}, gt).empty());
  EXPECT_THROW((void)evaluate({}), std::invalid_argument);
}

TEST(EvalAlignment, RecoversKnownTransforms) {
  std::vector<Eigen::Vector3d> src;
  for (int i = 0; i < 50; ++i) src.emplace_back(std::sin(i), std::cos(1.3 * i) * 3, 0.1 * i);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() =
      (Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, -0.5, 1.0).normalized())).toRotationMatrix();
  t.translation() = Eigen::Vector3d(1, 2, 3);
  std::vector<Eigen::Vector3d> dst;
  for (const auto& p : src) dst.push_back(t * p);
  EXPECT_TRUE(align_se3(src, dst).isApprox(t, 1e-9));
  Eigen::Isometry3d yaw_only = Eigen::Isometry3d::Identity();
  yaw_only.linear() = Eigen::AngleAxisd(-2.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  yaw_only.translation() = Eigen::Vector3d(-4, 5, 0.5);
  dst.clear();
  for (const auto& p : src) dst.push_back(yaw_only * p);
  EXPECT_TRUE(align_yaw_translation(src, dst).isApprox(yaw_only, 1e-9));
}

}  // namespace
}  // namespace lins::eval
