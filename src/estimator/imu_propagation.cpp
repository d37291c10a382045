#include "lins/estimator/imu_propagation.hpp"

namespace lins::estimator {
namespace {

using Rows3 = Eigen::Matrix<double, 3, kStateDim>;

/// m <- Phi m with Phi = I + F dt (Eq. (10)) and F of Eq. (6) applied by block rows: only the
/// p, v and theta rows of F are non-zero, so the product costs 3 small 3x3-by-3x18 products
/// instead of a dense 18x18 one. `r_ax` = -R [a_hat]_x, `w_x` = [w_hat]_x.
void left_multiply_transition(const Mat3& r, const Mat3& r_ax, const Mat3& w_x, double dt,
                              StateCov& m) {
  const Rows3 v = m.middleRows<3>(kIdxV);
  const Rows3 th = m.middleRows<3>(kIdxTheta);
  m.middleRows<3>(kIdxP) += dt * v;
  m.middleRows<3>(kIdxV).noalias() +=
      dt * (r_ax * th - r * m.middleRows<3>(kIdxBa) + m.middleRows<3>(kIdxG));
  m.middleRows<3>(kIdxTheta).noalias() -= dt * (w_x * th + m.middleRows<3>(kIdxBg));
}

}  // namespace

StateCov error_state_transition(const Mat3& r, const Vec3& a_hat, const Vec3& w_hat) {
  StateCov f = StateCov::Zero();
  f.block<3, 3>(kIdxP, kIdxV) = Mat3::Identity();
  f.block<3, 3>(kIdxV, kIdxTheta) = -r * skew(a_hat);
  f.block<3, 3>(kIdxV, kIdxBa) = -r;
  f.block<3, 3>(kIdxV, kIdxG) = Mat3::Identity();
  f.block<3, 3>(kIdxTheta, kIdxTheta) = -skew(w_hat);
  f.block<3, 3>(kIdxTheta, kIdxBg) = -Mat3::Identity();
  return f;
}

NoiseJacobian noise_jacobian(const Mat3& r) {
  NoiseJacobian g = NoiseJacobian::Zero();
  g.block<3, 3>(kIdxV, 0) = -r;
  g.block<3, 3>(kIdxTheta, 3) = -Mat3::Identity();
  g.block<3, 3>(kIdxBa, 6) = Mat3::Identity();
  g.block<3, 3>(kIdxBg, 9) = Mat3::Identity();
  return g;
}

void propagate_nominal(LocalState& x, const ImuReading& r0, const ImuReading& r1, double dt) {
  nav::midpoint_step(x, r0, r1, dt);
}

void propagate_covariance(StateCov& p, const LocalState& x_begin, const ImuReading& r0,
                          const ImuReading& r1, double dt, const ImuNoiseDensity& noise) {
  const Vec3 w_hat = 0.5 * (r0.gyro + r1.gyro) - x_begin.bg;
  const Vec3 a_hat = 0.5 * (r0.accel + r1.accel) - x_begin.ba;
  const Mat3 r_mid = (x_begin.q * exp_quat(0.5 * dt * w_hat)).toRotationMatrix();
  // (G dt) Q (G dt)^T with Q = diag(density^2 / dt): each block is G_i density^2 G_i^T dt.
  // G's blocks are R, I or 0, so the product is formed blockwise without the 18x12 multiply.
  const double qa = noise.accel * noise.accel * dt;
  const double qg = noise.gyro * noise.gyro * dt;
  const double qba = noise.accel_bias_walk * noise.accel_bias_walk * dt;
  const double qbg = noise.gyro_bias_walk * noise.gyro_bias_walk * dt;
  // Phi P Phi^T as Phi (Phi P)^T (P symmetric), both products by block rows.
  const Mat3 r_ax = -r_mid * skew(a_hat);
  const Mat3 w_x = skew(w_hat);
  StateCov next = p;
  left_multiply_transition(r_mid, r_ax, w_x, dt, next);
  next.transposeInPlace();
  left_multiply_transition(r_mid, r_ax, w_x, dt, next);
  next.block<3, 3>(kIdxV, kIdxV) += qa * Mat3::Identity();  // (-R) qa (-R)^T = qa I
  next.block<3, 3>(kIdxTheta, kIdxTheta) += qg * Mat3::Identity();
  next.block<3, 3>(kIdxBa, kIdxBa) += qba * Mat3::Identity();
  next.block<3, 3>(kIdxBg, kIdxBg) += qbg * Mat3::Identity();
  p = 0.5 * (next + next.transpose());
}

}  // namespace lins::estimator
