// IMU propagation of the robocentric state (Sect. III-C.2): the error-state model of Eq. (5) with
// F_t (Eq. (6)) and G_t (Eq. (7)), its discrete form (Eq. (10), (11)), and the nominal state
// integrated on SO(3) with the midpoint rule.
#pragma once

#include <Eigen/Core>

#include "lins/estimator/robocentric_state.hpp"
#include "lins/nav/strapdown.hpp"

namespace lins::estimator {

using nav::ImuReading;

/// Continuous-time noise densities of w = [n_a, n_g, n_ba, n_bg] (Eq. (5)).
struct ImuNoiseDensity {
  double accel = 1.4e-3;          ///< m/s^2/sqrt(Hz)
  double gyro = 1.7e-4;           ///< rad/s/sqrt(Hz)
  double accel_bias_walk = 1e-4;  ///< m/s^3/sqrt(Hz)
  double gyro_bias_walk = 1e-5;   ///< rad/s^2/sqrt(Hz)
};

using NoiseJacobian = Eigen::Matrix<double, kStateDim, 12>;

/// Eq. (6): F_t for R = R_t^{b_k}, a_hat = a_m - b_a (Eq. (8)), w_hat = w_m - b_g (Eq. (9)).
/// The velocity row carries +I on dg (v_dot = R a_hat + g); the paper's printed matrix places
/// that identity in the attitude row, which the perturbation test shows to be a typo.
[[nodiscard]] StateCov error_state_transition(const Mat3& r, const Vec3& a_hat, const Vec3& w_hat);

/// Eq. (7): G_t for R = R_t^{b_k}.
[[nodiscard]] NoiseJacobian noise_jacobian(const Mat3& r);

/// Nominal-state midpoint step from reading r0 (at t) to r1 (at t + dt) on SO(3)
/// (nav::midpoint_step).
void propagate_nominal(LocalState& x, const ImuReading& r0, const ImuReading& r1, double dt);

/// Eq. (10), (11): P <- (I + F dt) P (I + F dt)^T + (G dt) Q (G dt)^T, with Q = density^2 / dt
/// (the discrete covariance of w over one sample), F and G evaluated at the interval midpoint.
/// `x_begin` is the state at the start of the interval (before propagate_nominal).
void propagate_covariance(StateCov& p, const LocalState& x_begin, const ImuReading& r0,
                          const ImuReading& r1, double dt, const ImuNoiseDensity& noise);

}  // namespace lins::estimator
