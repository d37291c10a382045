// The navigation kernel's strapdown step: one midpoint integration of position, velocity and
// attitude over an IMU interval (the nominal-state propagation of Sect. III-C.2), shared by the
// estimator's robocentric state and the output predictor's world-frame state.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "lins/nav/so3.hpp"

namespace lins::nav {

/// One bias-uncorrected IMU reading: a_m (specific force, m/s^2) and omega_m (rad/s).
struct ImuReading {
  Vec3 accel = Vec3::Zero();
  Vec3 gyro = Vec3::Zero();
};

/// Midpoint step of `x` from reading r0 (at t) to r1 (at t + dt): the attitude moves by the mean
/// bias-corrected rate on SO(3); the acceleration R a_hat + g is averaged over the end points.
/// `State` has p, v (m, m/s, in the frame of g), q (body to that frame), ba, bg and g; the biases
/// and gravity are held.
template <class State>
void midpoint_step(State& x, const ImuReading& r0, const ImuReading& r1, double dt) {
  const Vec3 w_mid = 0.5 * (r0.gyro + r1.gyro) - x.bg;
  const Mat3 r_begin = x.q.toRotationMatrix();
  const Quat q_end = (x.q * exp_quat(w_mid * dt)).normalized();
  const Mat3 r_end = q_end.toRotationMatrix();
  const Vec3 a0 = r_begin * (r0.accel - x.ba) + x.g;
  const Vec3 a1 = r_end * (r1.accel - x.ba) + x.g;
  const Vec3 a_mid = 0.5 * (a0 + a1);
  x.p += x.v * dt + 0.5 * a_mid * dt * dt;
  x.v += a_mid * dt;
  x.q = q_end;
}

}  // namespace lins::nav
