// Issue 17, "honest covariance": the terms that make the published pose covariance bound the
// real error (published_covariance.hpp), and that they change nothing but the covariance.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "lins/estimator/lidar_inertial_odometry.hpp"
#include "lins/estimator/published_covariance.hpp"
#include "tests/estimator/lio_harness.hpp"

namespace lins::estimator {
namespace {

using test::RunSummary;

const test::Sequence& courtyard() { return test::courtyard_sequence(); }

/// Covariance terms off: what the filter alone says.
EstimatorParams filter_only() {
  EstimatorParams p;
  p.covariance.point_correlation = 1.0;
  p.covariance.residual_scaling = false;
  p.covariance.nis_scaling = false;
  p.covariance.position_per_metre = 0.0;
  p.covariance.attitude_per_metre = 0.0;
  p.covariance.attitude_per_radian = 0.0;
  return p;
}

RunSummary run(const EstimatorParams& params,
               const Eigen::Isometry3d& extrinsic = courtyard().lidar_in_body) {
  LidarInertialOdometry lio(test::to_config(extrinsic), ImuNoise{}, test::vlp16_geometry(),
                            params);
  return test::run_lio(courtyard(), lio);
}

double position_trace(const Mat6& c) { return c.block<3, 3>(0, 0).trace(); }

TEST(PublishedCovariance, DeflationMultipliesTheFactorsAboveOne) {
  CovarianceParams c;
  c.point_correlation = 4.0;
  EXPECT_DOUBLE_EQ(information_deflation(c, 2.5, 3.0), 30.0);
  EXPECT_DOUBLE_EQ(information_deflation(c, 0.5, 0.2), 4.0);  // never below N / N_eff
  c.residual_scaling = false;
  EXPECT_DOUBLE_EQ(information_deflation(c, 2.5, 3.0), 12.0);
  c.nis_scaling = false;
  EXPECT_DOUBLE_EQ(information_deflation(c, 2.5, 3.0), 4.0);
  c.residual_scaling = true;
  c.nis_scaling = true;
  c.point_correlation = 0.5;  // below one is taken as one
  EXPECT_DOUBLE_EQ(information_deflation(c, std::numeric_limits<double>::quiet_NaN(), 2.0), 2.0);
}

TEST(PublishedCovariance, ModelErrorPerMetreAndPerRadian) {
  CovarianceParams c;
  c.position_per_metre = 0.01;
  c.attitude_per_metre = 1e-5;
  c.attitude_per_radian = 1e-3;
  const Mat3 turn = Eigen::AngleAxisd(0.5, Vec3(0.0, 0.6, 0.8)).toRotationMatrix();
  const Mat6 q = model_error(c, turn, Vec3(3.0, 4.0, 0.0));  // 5 m, 0.5 rad
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(q(i, i), 0.05, 1e-12);
    EXPECT_NEAR(q(i + 3, i + 3), 5e-5 + 5e-4, 1e-12);
  }
  EXPECT_DOUBLE_EQ((q.topRightCorner<3, 3>().norm()), 0.0);
  EXPECT_DOUBLE_EQ(model_error(c, Mat3::Identity(), Vec3::Zero()).norm(), 0.0);
}

TEST(PublishedCovariance, ChangesNothingButTheCovariance) {
  // The estimate is the filter's: trajectories stay bit-identical whatever the terms, and the
  // published covariance only grows with them.
  const RunSummary plain = run(filter_only());
  EstimatorParams inflated = filter_only();
  inflated.covariance.point_correlation = 20.0;
  inflated.covariance.residual_scaling = true;
  inflated.covariance.nis_scaling = true;
  const RunSummary honest = run(inflated);
  ASSERT_EQ(plain.results.size(), honest.results.size());
  ASSERT_GT(plain.tracking, 40U);
  for (std::size_t i = 0; i < plain.results.size(); ++i) {
    const OdometryResult& a = plain.results[i];
    const OdometryResult& b = honest.results[i];
    EXPECT_EQ(a.status, b.status);
    EXPECT_TRUE(a.pose.matrix() == b.pose.matrix()) << "scan " << i;
    if (a.status != OdometryStatus::kTracking) continue;
    const Eigen::SelfAdjointEigenSolver<Mat6> eig(b.relative_covariance - a.relative_covariance);
    EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-12) << "scan " << i;
  }
  const Mat6& pa = plain.results.back().pose_covariance;
  const Mat6& pb = honest.results.back().pose_covariance;
  EXPECT_GT(position_trace(pb), 3.0 * position_trace(pa));
}

TEST(PublishedCovariance, HeadingErrorGrowsPositionWithDistance) {
  // An attitude random walk q per metre alone (the composition is linear in the increment
  // covariances): along a path of length d the two attitude axes across the motion give a
  // position variance of q d^3 / 3 each, which only the composition's -R [p]x term carries.
  const RunSummary base = run(filter_only());
  EstimatorParams p = filter_only();
  const double q = 1e-4;
  p.covariance.attitude_per_metre = q;
  const RunSummary walk = run(p);
  const double d = base.distance;
  ASSERT_GT(d, 4.0);
  const double grown = position_trace(walk.results.back().pose_covariance) -
                       position_trace(base.results.back().pose_covariance);
  const double expected = 2.0 * q * d * d * d / 3.0;
  EXPECT_GT(grown, 0.5 * expected);
  EXPECT_LT(grown, 1.5 * expected);
}

TEST(PublishedCovariance, DeadReckoningErrorGrowsWithTimeNotAsARandomWalk) {
  // IMU only: a velocity error common to every scan moves the position by sigma_v T, which the
  // composition of per-scan increments carries only through the cross covariance with the
  // local state (independent increments would give sigma_v sqrt(T dt)).
  EstimatorParams p = filter_only();
  p.filter.lidar_update = false;
  const RunSummary s = run(p);
  const OdometryResult* first = nullptr;
  for (const OdometryResult& r : s.results) {
    if (first == nullptr && r.status != OdometryStatus::kInitializing) first = &r;
  }
  ASSERT_NE(first, nullptr);
  const OdometryResult& last = s.results.back();
  const double t = static_cast<double>(last.time - first->time) * 1e-9;
  ASSERT_GT(t, 3.0);
  const double sv = p.filter.init_velocity_std;  // the stationary start
  for (int i = 0; i < 3; ++i) EXPECT_GT(last.pose_covariance(i, i), 0.9 * sv * sv * t * t);
}

TEST(PublishedCovariance, InconsistentScansGetNoLidarInformation) {
  // A 35 deg extrinsic error: the scans the consistency test flags do not constrain the
  // published covariance (the IMU alone propagates it), so over the flagged stretch the world
  // position covariance grows far more than the same stretch's with the right extrinsic.
  EstimatorParams p = filter_only();
  p.filter.inconsistent_reset_scans = 0;
  const RunSummary good = run(p);
  Eigen::Isometry3d wrong = courtyard().lidar_in_body;
  wrong.linear() = Eigen::AngleAxisd(0.61, Eigen::Vector3d::UnitX()) * wrong.linear();
  const RunSummary bad = run(p, wrong);
  ASSERT_EQ(good.results.size(), bad.results.size());
  std::size_t from = 0;
  std::size_t to = 0;
  for (std::size_t i = 0; i < bad.results.size(); ++i) {
    if (!bad.results[i].inconsistent) continue;
    EXPECT_NE(bad.results[i].status, OdometryStatus::kTracking);
    if (from == 0) from = i;
    to = i;
  }
  ASSERT_GT(to, from + 5);
  const auto growth = [from, to](const RunSummary& s) {
    return position_trace(s.results[to].pose_covariance) -
           position_trace(s.results[from].pose_covariance);
  };
  std::printf("flagged scans %zu..%zu: position variance growth %.3g (right extrinsic %.3g)\n",
              from, to, growth(bad), growth(good));
  EXPECT_GT(growth(bad), 2.0 * growth(good));
}

}  // namespace
}  // namespace lins::estimator
