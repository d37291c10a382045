#include "lins/mapping/scan_to_map.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace lins::mapping {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

Eigen::Matrix3d so3_exp(const Eigen::Vector3d& w) {
  const double th = w.norm();
  if (th < 1e-12) return Eigen::Matrix3d::Identity() + skew(w);
  return Eigen::AngleAxisd(th, w / th).toRotationMatrix();
}

/// Centroid and scatter matrix of the neighbours.
void spread(const Neighbours& nb, Eigen::Vector3d& c, Eigen::Matrix3d& cov) {
  c.setZero();
  for (int i = 0; i < nb.count; ++i) c += nb.points[static_cast<std::size_t>(i)].cast<double>();
  c /= nb.count;
  cov.setZero();
  for (int i = 0; i < nb.count; ++i) {
    const Eigen::Vector3d d = nb.points[static_cast<std::size_t>(i)].cast<double>() - c;
    cov.noalias() += d * d.transpose();
  }
}

}  // namespace

// Residual r along unit direction `dir` at world point R p_b + t. With the right perturbation
// T <- T * exp([dtheta, 0]) and t <- t + dt: dr/d(dtheta) = -dir^T R [p_b]x, dr/d(dt) = dir^T.
void ScanToMapMatcher::add_residual(const Eigen::Vector3d& dir, double r,
                                    const Eigen::Vector3d& p_body, const Eigen::Matrix3d& rot,
                                    Normal6& acc) const {
  Eigen::Matrix<double, 1, 6> j;
  j.head<3>() = -dir.transpose() * rot * skew(p_body);
  j.tail<3>() = dir.transpose();
  const double a = std::abs(r);
  const double w = a <= params_.huber_delta ? 1.0 : params_.huber_delta / a;  // Huber
  acc.jtj.noalias() += w * j.transpose() * j;
  acc.jtr.noalias() += w * j.transpose() * r;
  acc.abs_residual_sum += a;
}

void ScanToMapMatcher::accumulate_edges(const Eigen::Isometry3d& pose,
                                        std::span<const Eigen::Vector3f> pts, const VoxelMap& map,
                                        Normal6& acc) const {
  const Eigen::Matrix3d rot = pose.linear();
  Neighbours nb;
  for (const Eigen::Vector3f& pb : pts) {
    const Eigen::Vector3d p_body = pb.cast<double>();
    const Eigen::Vector3d pw = pose * p_body;
    map.nearest(pw.cast<float>(), 5, params_.max_neighbour_dist, nb);
    if (nb.count < 5) continue;
    Eigen::Vector3d c;
    Eigen::Matrix3d cov;
    spread(nb, c, cov);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    const Eigen::Vector3d ev = es.eigenvalues();                                 // ascending
    if (ev(2) < static_cast<double>(params_.edge_line_ratio) * ev(1)) continue;  // not a line
    const Eigen::Vector3d u = es.eigenvectors().col(2);
    const Eigen::Vector3d e = (pw - c) - u * u.dot(pw - c);  // perpendicular offset
    const double r = e.norm();
    if (r < 1e-9 || r > 1.0) continue;
    add_residual(e / r, r, p_body, rot, acc);
    ++acc.edges;
  }
}

void ScanToMapMatcher::accumulate_planes(const Eigen::Isometry3d& pose,
                                         std::span<const Eigen::Vector3f> pts, const VoxelMap& map,
                                         Normal6& acc) const {
  const Eigen::Matrix3d rot = pose.linear();
  Neighbours nb;
  for (const Eigen::Vector3f& pb : pts) {
    const Eigen::Vector3d p_body = pb.cast<double>();
    const Eigen::Vector3d pw = pose * p_body;
    map.nearest(pw.cast<float>(), 5, params_.max_neighbour_dist, nb);
    if (nb.count < 5) continue;
    // Plane through the neighbours' centroid, normal = direction of least spread. (LOAM's
    // n.x + 1 = 0 least-squares form breaks down for planes through the map origin.)
    Eigen::Vector3d c;
    Eigen::Matrix3d cov;
    spread(nb, c, cov);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(cov);
    const Eigen::Vector3d n = es.eigenvectors().col(0).normalized();
    const double d = -n.dot(c);
    bool planar = true;
    for (int i = 0; i < nb.count && planar; ++i) {
      planar = std::abs(n.dot(nb.points[static_cast<std::size_t>(i)].cast<double>()) + d) <=
               static_cast<double>(params_.max_plane_fit_error);
    }
    if (!planar) continue;
    const double r = n.dot(pw) + d;
    if (std::abs(r) > 1.0) continue;
    add_residual(n, r, p_body, rot, acc);
    ++acc.planes;
  }
}

ScanToMapResult ScanToMapMatcher::match(const Eigen::Isometry3d& guess,
                                        std::span<const Eigen::Vector3f> edges_body,
                                        std::span<const Eigen::Vector3f> planes_body,
                                        const VoxelMap& edge_map, const VoxelMap& plane_map) const {
  ScanToMapResult res;
  res.pose = guess;
  for (int it = 0; it < params_.max_iterations; ++it) {
    Normal6 acc;
    accumulate_edges(res.pose, edges_body, edge_map, acc);
    accumulate_planes(res.pose, planes_body, plane_map, acc);
    res.edge_matches = acc.edges;
    res.plane_matches = acc.planes;
    res.iterations = it + 1;
    const int n = acc.edges + acc.planes;
    if (n < params_.min_correspondences) {
      res.ok = false;
      return res;
    }
    res.mean_abs_residual = acc.abs_residual_sum / n;
    res.information = acc.jtj;
    // Degeneracy: directions of weak information are not updated (solution remapping).
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(acc.jtj);
    const Eigen::Matrix<double, 6, 1> ev = es.eigenvalues();
    const Eigen::Matrix<double, 6, 6> v = es.eigenvectors();
    Eigen::Matrix<double, 6, 1> dx = Eigen::Matrix<double, 6, 1>::Zero();
    res.degenerate_mask = 0;
    for (int i = 0; i < 6; ++i) {
      if (ev(i) < params_.degenerate_eigenvalue) {
        res.degenerate_mask = static_cast<std::uint8_t>(res.degenerate_mask | (1U << i));
        continue;
      }
      dx -= v.col(i) * (v.col(i).dot(acc.jtr) / ev(i));
    }
    if (!dx.allFinite()) {
      res.ok = false;
      return res;
    }
    res.pose.linear() = res.pose.linear() * so3_exp(dx.head<3>());
    res.pose.translation() += dx.tail<3>();
    if (dx.head<3>().norm() < params_.converged_rotation &&
        dx.tail<3>().norm() < params_.converged_translation) {
      break;
    }
  }
  // Re-orthonormalise the rotation after the updates.
  res.pose.linear() = Eigen::Quaterniond(res.pose.linear()).normalized().toRotationMatrix();
  res.ok = true;
  return res;
}

}  // namespace lins::mapping
