// Every analytic Jacobian of the filter against numerical perturbation: F_t (Eq. (6)),
// G_t (Eq. (7)), the rows of H for edge and plane residuals (Eq. (13), (14)) and the
// re-anchoring map (Eq. (19)).
#include <gtest/gtest.h>

#include "lins/estimator/imu_propagation.hpp"
#include "lins/estimator/lidar_residuals.hpp"
#include "lins/estimator/robocentric_state.hpp"
#include "tests/estimator/numeric_jacobian.hpp"

namespace lins::estimator {
namespace {

using test::numerical_jacobian;

LocalState sample_state() {
  LocalState x;
  x.p = Vec3(0.4, -0.2, 0.05);
  x.v = Vec3(1.3, 0.2, -0.1);
  x.q = exp_quat(Vec3(0.05, -0.08, 0.3));
  x.ba = Vec3(0.02, -0.01, 0.03);
  x.bg = Vec3(0.001, -0.002, 0.0015);
  x.g = Vec3(0.3, -0.2, -9.8);
  return x;
}

/// Exact-to-first-order continuous step of the nominal dynamics with measurements a_m, w_m.
LocalState euler_step(const LocalState& x, const Vec3& am, const Vec3& wm, double dt) {
  LocalState y = x;
  y.p = x.p + x.v * dt;
  y.v = x.v + (x.q.toRotationMatrix() * (am - x.ba) + x.g) * dt;
  y.q = (x.q * exp_quat((wm - x.bg) * dt)).normalized();
  return y;
}

TEST(EstimatorJacobian, TransitionMatrixFtMatchesPerturbation) {
  const LocalState x = sample_state();
  const Vec3 am(0.5, -0.3, 9.9), wm(0.2, -0.1, 0.4);
  const double dt = 1e-5;
  const LocalState y0 = euler_step(x, am, wm, dt);
  const auto f = [&](const ErrorVec& dx) -> ErrorVec {
    return boxminus(euler_step(boxplus(x, dx), am, wm, dt), y0);
  };
  const StateCov phi = numerical_jacobian<kStateDim, kStateDim>(f, ErrorVec::Zero(), 1e-6);
  const StateCov f_num = (phi - StateCov::Identity()) / dt;
  const StateCov f_ana = error_state_transition(x.q.toRotationMatrix(), am - x.ba, wm - x.bg);
  EXPECT_LT((f_num - f_ana).cwiseAbs().maxCoeff(), 2e-3) << "numeric:\n"
                                                         << f_num << "\nanalytic:\n"
                                                         << f_ana;
  // The velocity error is driven by the gravity error (+I), the attitude error is not.
  EXPECT_NEAR(f_ana(kIdxV, kIdxG), 1.0, 1e-12);
  EXPECT_NEAR(f_num(kIdxTheta, kIdxG), 0.0, 1e-3);
}

TEST(EstimatorJacobian, NoiseJacobianGtMatchesPerturbation) {
  const LocalState x = sample_state();
  const Vec3 am(0.5, -0.3, 9.9), wm(0.2, -0.1, 0.4);
  const double dt = 1e-5;
  const LocalState y0 = euler_step(x, am, wm, dt);
  // w = [n_a, n_g, ...]: the measurements are a_m = a + b_a + n_a, w_m = w + b_g + n_g, so the
  // true dynamics see a_m - n_a and w_m - n_g.
  const auto f = [&](const Eigen::Matrix<double, 6, 1>& n) -> ErrorVec {
    return boxminus(euler_step(x, am - n.head<3>(), wm - n.tail<3>(), dt), y0) / dt;
  };
  const Eigen::Matrix<double, kStateDim, 6> g_num =
      numerical_jacobian<kStateDim, 6>(f, Eigen::Matrix<double, 6, 1>::Zero(), 1e-6);
  const NoiseJacobian g_ana = noise_jacobian(x.q.toRotationMatrix());
  EXPECT_LT((g_num - g_ana.leftCols<6>()).cwiseAbs().maxCoeff(), 1e-3) << g_num;
  EXPECT_TRUE((g_ana.block<3, 3>(kIdxBa, 6).isIdentity()));
  EXPECT_TRUE((g_ana.block<3, 3>(kIdxBg, 9).isIdentity()));
}

LidarExtrinsic sample_extrinsic() {
  LidarExtrinsic e;
  e.r_bl = exp_so3(Vec3(0.02, -0.05, 1.4));
  e.t_bl = Vec3(0.3, -0.1, 0.5);
  return e;
}

Eigen::Matrix<double, 1, kStateDim> embed(const HRow& h) {
  Eigen::Matrix<double, 1, kStateDim> row = Eigen::Matrix<double, 1, kStateDim>::Zero();
  row.segment<3>(kIdxP) = h.head<3>();
  row.segment<3>(kIdxTheta) = h.tail<3>();
  return row;
}

TEST(EstimatorJacobian, EdgeResidualRowOfH) {
  const LocalState prior = sample_state();
  const LidarExtrinsic e = sample_extrinsic();
  ErrorVec dx_j = ErrorVec::Zero();
  dx_j.segment<3>(kIdxP) = Vec3(0.03, -0.02, 0.01);
  dx_j.segment<3>(kIdxTheta) = Vec3(0.02, 0.03, -0.04);
  const Vec3 q_b(4.0, 1.5, -0.7);
  const LocalState xj = boxplus(prior, dx_j);
  const Vec3 x_hat = to_previous_lidar(q_b, xj.q.toRotationMatrix(), xj.p, e);
  const Vec3 a = x_hat + Vec3(0.3, -0.2, 0.1), b = x_hat + Vec3(-0.1, 0.4, 1.2);
  const auto f = [&](const ErrorVec& dx) -> Eigen::Matrix<double, 1, 1> {
    const LocalState x = boxplus(prior, dx);
    const Vec3 p = to_previous_lidar(q_b, x.q.toRotationMatrix(), x.p, e);
    return Eigen::Matrix<double, 1, 1>(edge_distance(p, a, b));
  };
  const auto h_num = numerical_jacobian<1, kStateDim>(f, dx_j, 1e-7);
  const HRow h = residual_jacobian(q_b, edge_normal(x_hat, a, b), xj.q.toRotationMatrix(),
                                   right_jacobian(dx_j.segment<3>(kIdxTheta)), e);
  EXPECT_LT((h_num - embed(h)).cwiseAbs().maxCoeff(), 1e-6) << h_num << "\n" << embed(h);
}

TEST(EstimatorJacobian, PlaneResidualRowOfH) {
  const LocalState prior = sample_state();
  const LidarExtrinsic e = sample_extrinsic();
  ErrorVec dx_j = ErrorVec::Zero();
  dx_j.segment<3>(kIdxP) = Vec3(-0.04, 0.02, 0.03);
  dx_j.segment<3>(kIdxTheta) = Vec3(-0.03, 0.01, 0.05);
  const Vec3 q_b(-2.0, 6.5, 0.3);
  const LocalState xj = boxplus(prior, dx_j);
  const Vec3 x_hat = to_previous_lidar(q_b, xj.q.toRotationMatrix(), xj.p, e);
  const Vec3 a = x_hat + Vec3(0.2, 0.1, -0.15), b = a + Vec3(0.5, 0.1, 0.05),
             c = a + Vec3(0.05, 0.6, -0.1);
  const auto f = [&](const ErrorVec& dx) -> Eigen::Matrix<double, 1, 1> {
    const LocalState x = boxplus(prior, dx);
    const Vec3 p = to_previous_lidar(q_b, x.q.toRotationMatrix(), x.p, e);
    return Eigen::Matrix<double, 1, 1>(plane_distance(p, a, b, c));
  };
  const auto h_num = numerical_jacobian<1, kStateDim>(f, dx_j, 1e-7);
  const Vec3 n = (a - b).cross(a - c).normalized();
  const HRow h = residual_jacobian(q_b, n, xj.q.toRotationMatrix(),
                                   right_jacobian(dx_j.segment<3>(kIdxTheta)), e);
  EXPECT_LT((h_num - embed(h)).cwiseAbs().maxCoeff(), 1e-6) << h_num << "\n" << embed(h);
}

TEST(EstimatorJacobian, ReanchorJacobianMatchesPerturbation) {
  // Eq. (19): v' = R^T v, g' = R^T g; the error of v' and g' w.r.t. the error state.
  const LocalState x = sample_state();
  const auto f = [&](const ErrorVec& dx) -> Eigen::Matrix<double, 6, 1> {
    const LocalState y = boxplus(x, dx);
    const Mat3 rt = y.q.toRotationMatrix().transpose();
    Eigen::Matrix<double, 6, 1> out;
    out << rt * y.v, rt * y.g;
    return out;
  };
  const auto j_num = numerical_jacobian<6, kStateDim>(f, ErrorVec::Zero());
  const Mat3 rt = x.q.toRotationMatrix().transpose();
  EXPECT_LT((j_num.block<3, 3>(0, kIdxV) - rt).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_LT((j_num.block<3, 3>(0, kIdxTheta) - skew(rt * x.v)).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_LT((j_num.block<3, 3>(3, kIdxG) - rt).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_LT((j_num.block<3, 3>(3, kIdxTheta) - skew(rt * x.g)).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(EstimatorJacobian, BoxplusBoxminusRoundTrip) {
  const LocalState x = sample_state();
  ErrorVec dx;
  for (int i = 0; i < kStateDim; ++i) dx(i) = 0.01 * (i - 9);
  const ErrorVec back = boxminus(boxplus(x, dx), x);
  EXPECT_LT((back - dx).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace lins::estimator
