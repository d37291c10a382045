// The navigation kernel's SO(3): skew matrix, exponential / logarithm maps (the exp of the paper's
// boxplus, Eq. (4)) and the right Jacobian used to differentiate through the boxplus. The one
// implementation for the estimator, the mapping refinement and the output predictor.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace lins::nav {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

/// [v]_x: the skew-symmetric matrix with [v]_x w = v x w.
[[nodiscard]] inline Mat3 skew(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

/// exp: R^3 -> SO(3) as a unit quaternion (rotation vector theta).
[[nodiscard]] inline Quat exp_quat(const Vec3& theta) {
  const double angle = theta.norm();
  if (angle < 1e-10) {
    Quat q(1.0, 0.5 * theta.x(), 0.5 * theta.y(), 0.5 * theta.z());
    return q.normalized();
  }
  const double half = 0.5 * angle;
  const Vec3 axis = theta / angle;
  const double s = std::sin(half);
  return Quat(std::cos(half), s * axis.x(), s * axis.y(), s * axis.z());
}

/// log: SO(3) -> R^3 (rotation vector, angle in [0, pi]).
[[nodiscard]] inline Vec3 log_quat(const Quat& q_in) {
  Quat q = q_in.normalized();
  if (q.w() < 0.0) {
    q.coeffs() = -q.coeffs();
  }
  const Vec3 v = q.vec();
  const double sn = v.norm();
  if (sn < 1e-10) {
    return 2.0 * v;
  }
  const double angle = 2.0 * std::atan2(sn, q.w());
  return v * (angle / sn);
}

[[nodiscard]] inline Mat3 exp_so3(const Vec3& theta) {
  return exp_quat(theta).toRotationMatrix();
}

[[nodiscard]] inline Vec3 log_so3(const Mat3& r) {
  return log_quat(Quat(r));
}

/// Right Jacobian Jr(theta): Exp(theta + d) ~= Exp(theta) Exp(Jr(theta) d).
[[nodiscard]] inline Mat3 right_jacobian(const Vec3& theta) {
  const double a = theta.norm();
  const Mat3 k = skew(theta);
  if (a < 1e-6) {
    return Mat3::Identity() - 0.5 * k;
  }
  const double a2 = a * a;
  return Mat3::Identity() - (1.0 - std::cos(a)) / a2 * k + (a - std::sin(a)) / (a2 * a) * k * k;
}

}  // namespace lins::nav
