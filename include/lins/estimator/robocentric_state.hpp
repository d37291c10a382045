// The robocentric local state x_{b_{k+1}}^{b_k} (Eq. (2)), its 18-dim error state (Eq. (3)) and the
// boxplus operator (Eq. (4)). The global pose x_w^{b_k} (Eq. (1)) is kept separately (GlobalPose).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "lins/nav/so3.hpp"

namespace lins::estimator {

using nav::exp_quat;
using nav::exp_so3;
using nav::log_quat;
using nav::log_so3;
using nav::Mat3;
using nav::Quat;
using nav::right_jacobian;
using nav::skew;
using nav::Vec3;

inline constexpr int kStateDim = 18;
/// Error-state block offsets, in the order of Eq. (3): [dp, dv, dtheta, dba, dbg, dg].
inline constexpr int kIdxP = 0;
inline constexpr int kIdxV = 3;
inline constexpr int kIdxTheta = 6;
inline constexpr int kIdxBa = 9;
inline constexpr int kIdxBg = 12;
inline constexpr int kIdxG = 15;

using ErrorVec = Eigen::Matrix<double, kStateDim, 1>;
using StateCov = Eigen::Matrix<double, kStateDim, kStateDim>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

/// x_{b_{k+1}}^{b_k}, Eq. (2): pose/velocity of the current IMU frame in the previous one (b_k),
/// IMU biases and the local gravity g^{b_k} (m/s^2, pointing down).
struct LocalState {
  Vec3 p = Vec3::Zero();           ///< p_{b_{k+1}}^{b_k}
  Vec3 v = Vec3::Zero();           ///< v_{b_{k+1}}^{b_k}, expressed in b_k
  Quat q = Quat::Identity();       ///< q_{b_{k+1}}^{b_k}: rotation from b_{k+1} to b_k
  Vec3 ba = Vec3::Zero();          ///< accelerometer bias
  Vec3 bg = Vec3::Zero();          ///< gyroscope bias
  Vec3 g = Vec3(0.0, 0.0, -9.81);  ///< g^{b_k}
};

/// Eq. (4): x = x^- boxplus dx (rotation error is right-multiplied: q^- (x) exp(dtheta)).
[[nodiscard]] inline LocalState boxplus(const LocalState& x, const ErrorVec& dx) {
  LocalState out;
  out.p = x.p + dx.segment<3>(kIdxP);
  out.v = x.v + dx.segment<3>(kIdxV);
  out.q = (x.q * exp_quat(dx.segment<3>(kIdxTheta))).normalized();
  out.ba = x.ba + dx.segment<3>(kIdxBa);
  out.bg = x.bg + dx.segment<3>(kIdxBg);
  out.g = x.g + dx.segment<3>(kIdxG);
  return out;
}

/// The inverse of boxplus: a boxminus b such that b boxplus (a boxminus b) == a.
[[nodiscard]] inline ErrorVec boxminus(const LocalState& a, const LocalState& b) {
  ErrorVec d;
  d.segment<3>(kIdxP) = a.p - b.p;
  d.segment<3>(kIdxV) = a.v - b.v;
  d.segment<3>(kIdxTheta) = log_quat(b.q.conjugate() * a.q);
  d.segment<3>(kIdxBa) = a.ba - b.ba;
  d.segment<3>(kIdxBg) = a.bg - b.bg;
  d.segment<3>(kIdxG) = a.g - b.g;
  return d;
}

[[nodiscard]] inline bool all_finite(const LocalState& x) {
  return x.p.allFinite() && x.v.allFinite() && x.q.coeffs().allFinite() && x.ba.allFinite() &&
         x.bg.allFinite() && x.g.allFinite();
}

}  // namespace lins::estimator
