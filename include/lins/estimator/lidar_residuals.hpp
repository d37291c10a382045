// The lidar measurement model: Eq. (14) (a feature of scan k+1 mapped into the previous lidar
// frame l_k by the relative pose and the 6-DoF extrinsic), the point-to-edge and point-to-plane
// distances of Eq. (13), and the row of H (Jacobian w.r.t. the error state, Sect. III-C.3).
#pragma once

#include <Eigen/Core>

#include "lins/estimator/robocentric_state.hpp"

namespace lins::estimator {

/// Lidar frame in the IMU frame: p^b = R_l^b p^l + p_l^b.
struct LidarExtrinsic {
  Mat3 r_bl = Mat3::Identity();
  Vec3 t_bl = Vec3::Zero();
};

using HRow = Eigen::Matrix<double, 1, 6>;  ///< non-zero part of a row of H: [d/d dp, d/d dtheta]

/// Eq. (14) with the lidar point already in the IMU frame: q_b = R_l^b p^{l_{k+1}} + p_l^b.
[[nodiscard]] inline Vec3 to_previous_lidar(const Vec3& q_b, const Mat3& r, const Vec3& p,
                                            const LidarExtrinsic& e) {
  return e.r_bl.transpose() * (r * q_b + p - e.t_bl);
}

/// Eq. (13), edge case: |(x - a) x (x - b)| / |a - b|.
[[nodiscard]] inline double edge_distance(const Vec3& x, const Vec3& a, const Vec3& b) {
  return (x - a).cross(x - b).norm() / (a - b).norm();
}

/// Eq. (13), planar case (signed; the paper's absolute value has the same magnitude):
/// (x - a)^T ((a - b) x (a - c)) / |(a - b) x (a - c)|.
[[nodiscard]] inline double plane_distance(const Vec3& x, const Vec3& a, const Vec3& b,
                                           const Vec3& c) {
  const Vec3 n = (a - b).cross(a - c);
  return (x - a).dot(n) / n.norm();
}

/// Unit gradient of the edge distance w.r.t. x (the direction from the line to x).
[[nodiscard]] inline Vec3 edge_normal(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 u = (b - a).normalized();
  const Vec3 d = (x - a) - (x - a).dot(u) * u;
  const double n = d.norm();
  return n > 1e-12 ? Vec3(d / n) : Vec3::Zero();
}

/// Row of H for a residual r = n_l^T (x_hat - anchor) with x_hat from Eq. (14), w.r.t.
/// [dp, dtheta] of x = x^- boxplus dx at dx_theta (the boxplus right Jacobian included):
///   d r / d dp     = n_l^T R_l^{bT}
///   d r / d dtheta = -n_l^T R_l^{bT} R [q_b]_x Jr(dtheta) = (q_b x R^T n_b)^T Jr(dtheta).
[[nodiscard]] inline HRow residual_jacobian(const Vec3& q_b, const Vec3& n_l, const Mat3& r,
                                            const Mat3& jr, const LidarExtrinsic& e) {
  const Vec3 n_b = e.r_bl * n_l;
  HRow h;
  h.head<3>() = n_b.transpose();
  h.tail<3>() = q_b.cross(r.transpose() * n_b).transpose() * jr;
  return h;
}

}  // namespace lins::estimator

namespace lins::estimator {

/// A line through the neighbourhood (the edge (a, b) of Eq. (13)): with two points the line
/// through them; with more, the principal axis, accepted when it dominates (LOAM: 3x) and
/// every neighbour lies within `tolerance` of it.
struct LineFit {
  Vec3 a = Vec3::Zero();
  Vec3 b = Vec3::Zero();
};
/// A plane through the neighbourhood (the plane of Eq. (13)): unit normal and a point on it,
/// accepted when every neighbour lies within `tolerance` and the points are not collinear.
struct PlaneFit {
  Vec3 n = Vec3::UnitZ();
  Vec3 c = Vec3::Zero();
};

bool fit_line(const Vec3* pts, std::size_t count, double tolerance, LineFit& out);
bool fit_plane(const Vec3* pts, std::size_t count, double tolerance, PlaneFit& out);

}  // namespace lins::estimator
