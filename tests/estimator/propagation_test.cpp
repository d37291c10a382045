// Propagation alone on analytic IMU data from a known smooth trajectory: the midpoint
// integration stays within its expected error, and the discrete covariance (Eq. (11))
// grows as the continuous noise model predicts.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lins/estimator/imu_propagation.hpp"
#include "tests/estimator/synthetic_world.hpp"

namespace lins::estimator {
namespace {

struct Truth {
  Mat3 r0;
  Vec3 p0;
};

LocalState initial_state(const test::Trajectory& tr, double t0, Truth& truth) {
  const Eigen::Isometry3d T0 = tr.pose(t0);
  truth.r0 = T0.linear();
  truth.p0 = T0.translation();
  LocalState x;
  x.v = truth.r0.transpose() * tr.velocity(t0);
  x.g = truth.r0.transpose() * Vec3(0.0, 0.0, -9.81);
  return x;
}

ImuReading reading(const ImuSample& s) {
  return ImuReading{Vec3(s.accel[0], s.accel[1], s.accel[2]),
                    Vec3(s.gyro[0], s.gyro[1], s.gyro[2])};
}

TEST(EstimatorPropagation, ExactImuFollowsTrajectory) {
  const test::Trajectory tr = test::vehicle_trajectory(0.5, 3.0);
  Truth truth;
  LocalState x = initial_state(tr, 0.0, truth);
  const double dt = 1.0 / 400.0;
  const int steps = 4000;  // 10 s
  ImuReading r0 = reading(tr.imu(0.0, 0));
  double max_pos_err = 0.0, max_rot_err = 0.0;
  for (int k = 1; k <= steps; ++k) {
    const ImuReading r1 = reading(tr.imu(k * dt, 0));
    propagate_nominal(x, r0, r1, dt);
    r0 = r1;
    const Eigen::Isometry3d T = tr.pose(k * dt);
    const Vec3 p_true = truth.r0.transpose() * (T.translation() - truth.p0);
    const Mat3 r_true = truth.r0.transpose() * T.linear();
    max_pos_err = std::max(max_pos_err, (x.p - p_true).norm());
    max_rot_err =
        std::max(max_rot_err, log_so3(r_true.transpose() * x.q.toRotationMatrix()).norm());
  }
  const Eigen::Isometry3d T_end = tr.pose(steps * dt);
  const double distance = (T_end.translation() - truth.p0).norm();
  ASSERT_GT(distance, 20.0);
  // Midpoint rule: O(dt^2) per unit time; over 10 s well below a millimetre / 1e-5 rad.
  EXPECT_LT(max_pos_err, 2e-3) << "distance " << distance;
  EXPECT_LT(max_rot_err, 2e-5);
}

TEST(EstimatorPropagation, CovarianceGrowthMatchesAccelNoiseModel) {
  // Stationary, level, only accelerometer white noise: P_pp must grow as sigma^2 t^3 / 3 and
  // P_vv as sigma^2 t (the attitude is noise-free so there is no coupling).
  ImuNoiseDensity noise;
  noise.accel = 0.01;
  noise.gyro = 0.0;
  noise.accel_bias_walk = 0.0;
  noise.gyro_bias_walk = 0.0;
  LocalState x;
  StateCov p = StateCov::Zero();
  const ImuReading r{Vec3(0.0, 0.0, 9.81), Vec3::Zero()};
  const double dt = 1.0 / 400.0;
  const int steps = 2000;
  for (int k = 0; k < steps; ++k) {
    const LocalState begin = x;
    propagate_nominal(x, r, r, dt);
    propagate_covariance(p, begin, r, r, dt, noise);
  }
  const double t = steps * dt;
  const double s2 = noise.accel * noise.accel;
  EXPECT_NEAR(p(kIdxV, kIdxV), s2 * t, 0.01 * s2 * t);
  EXPECT_NEAR(p(kIdxP, kIdxP), s2 * t * t * t / 3.0, 0.02 * s2 * t * t * t / 3.0);
  EXPECT_NEAR(p(kIdxP, kIdxV), s2 * t * t / 2.0, 0.02 * s2 * t * t / 2.0);
  EXPECT_LT(x.p.norm(), 1e-9);
}

TEST(EstimatorPropagation, BlockwiseCovarianceEqualsDenseEq10) {
  // The block-row product must equal the dense Phi P Phi^T + G Q G^T of Eq. (10), (11).
  std::mt19937 rng(3);
  std::normal_distribution<double> n01(0.0, 1.0);
  Eigen::Matrix<double, kStateDim, kStateDim> a;
  for (int i = 0; i < a.size(); ++i) a(i) = n01(rng);
  const StateCov p0 = a * a.transpose() * 1e-3;
  LocalState x;
  x.q = Quat(Eigen::AngleAxisd(0.4, Vec3(0.3, -0.5, 0.8).normalized()));
  x.ba = Vec3(0.02, -0.01, 0.03);
  x.bg = Vec3(0.001, 0.002, -0.003);
  const ImuReading r0{Vec3(0.5, -0.3, 9.7), Vec3(0.1, -0.2, 0.3)};
  const ImuReading r1{Vec3(0.7, -0.1, 9.9), Vec3(0.12, -0.25, 0.28)};
  const double dt = 1.0 / 400.0;
  ImuNoiseDensity noise;
  StateCov p = p0;
  propagate_covariance(p, x, r0, r1, dt, noise);

  const Vec3 w_hat = 0.5 * (r0.gyro + r1.gyro) - x.bg;
  const Vec3 a_hat = 0.5 * (r0.accel + r1.accel) - x.ba;
  const Mat3 r_mid = (x.q * exp_quat(0.5 * dt * w_hat)).toRotationMatrix();
  const StateCov phi = StateCov::Identity() + error_state_transition(r_mid, a_hat, w_hat) * dt;
  Eigen::Matrix<double, 12, 12> q = Eigen::Matrix<double, 12, 12>::Zero();
  q.diagonal() << Vec3::Constant(noise.accel * noise.accel / dt),
      Vec3::Constant(noise.gyro * noise.gyro / dt),
      Vec3::Constant(noise.accel_bias_walk * noise.accel_bias_walk / dt),
      Vec3::Constant(noise.gyro_bias_walk * noise.gyro_bias_walk / dt);
  const NoiseJacobian g = noise_jacobian(r_mid) * dt;
  const StateCov dense = phi * p0 * phi.transpose() + g * q * g.transpose();
  EXPECT_LT((p - dense).cwiseAbs().maxCoeff(), 1e-12 * p0.cwiseAbs().maxCoeff());
}

TEST(EstimatorPropagation, NoisyImuErrorWithinPropagatedCovariance) {
  const test::Trajectory tr = test::vehicle_trajectory(0.5, 2.0);
  ImuNoiseDensity noise;
  noise.accel = 0.02;
  noise.gyro = 0.002;
  noise.accel_bias_walk = 0.0;
  noise.gyro_bias_walk = 0.0;
  const double rate = 400.0, dt = 1.0 / rate;
  std::mt19937 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double sa = noise.accel * std::sqrt(rate), sg = noise.gyro * std::sqrt(rate);
  auto noisy = [&](double t) {
    ImuReading r = reading(tr.imu(t, 0));
    for (int i = 0; i < 3; ++i) {
      r.accel(i) += sa * n01(rng);
      r.gyro(i) += sg * n01(rng);
    }
    return r;
  };
  Truth truth;
  LocalState x = initial_state(tr, 0.0, truth);
  StateCov p = StateCov::Zero();
  ImuReading r0 = noisy(0.0);
  const int steps = 2000;  // 5 s
  for (int k = 1; k <= steps; ++k) {
    const ImuReading r1 = noisy(k * dt);
    const LocalState begin = x;
    propagate_nominal(x, r0, r1, dt);
    propagate_covariance(p, begin, r0, r1, dt, noise);
    r0 = r1;
  }
  const Eigen::Isometry3d T = tr.pose(steps * dt);
  const Vec3 p_err = x.p - truth.r0.transpose() * (T.translation() - truth.p0);
  const Vec3 th_err =
      log_so3(x.q.toRotationMatrix().transpose() * truth.r0.transpose() * T.linear());
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::fabs(p_err(i)), 4.0 * std::sqrt(p(kIdxP + i, kIdxP + i))) << "axis " << i;
    EXPECT_LT(std::fabs(th_err(i)), 4.0 * std::sqrt(p(kIdxTheta + i, kIdxTheta + i)))
        << "axis " << i;
  }
  // And the error really is noise-driven (not zero): covariance is not vacuous.
  EXPECT_GT(p(kIdxP, kIdxP), 1e-6);
  EXPECT_LT(p(kIdxP, kIdxP), 1.0);
}

}  // namespace
}  // namespace lins::estimator
