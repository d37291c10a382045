#include "lins/mapping/scan_to_map.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "lins/nav/so3.hpp"

namespace lins::mapping {

namespace {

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

constexpr int kNeighbours = 5;

}  // namespace

ScanToMapMatcher::ScanToMapMatcher(const ScanToMapParams& params)
    : params_(params), queries_(std::max<std::uint32_t>(params.max_features, 1U)) {
  corr_.reserve(params.max_features);
}

template <typename F>
void ScanToMapMatcher::for_each_neighbourhood(const Eigen::Isometry3d& pose,
                                              std::span<const Eigen::Vector3f> pts,
                                              const VoxelMap& map, F&& f) {
  Neighbours nb;
  // In chunks of the preallocated query buffer (one chunk unless called with more features
  // than max_features).
  for (std::size_t first = 0; first < pts.size(); first += queries_.size()) {
    const std::size_t n = std::min(queries_.size(), pts.size() - first);
    for (std::size_t i = 0; i < n; ++i) {
      queries_[i] = (pose * pts[first + i].cast<double>()).cast<float>();
    }
    map.nearest_each(std::span<const Eigen::Vector3f>(queries_.data(), n), kNeighbours,
                     params_.max_neighbour_dist, nb,
                     [&](std::size_t i, const Neighbours& found) {
                       if (corr_.size() == corr_.capacity() || found.count < kNeighbours) return;
                       const Eigen::Vector3d p_body = pts[first + i].cast<double>();
                       f(p_body, pose * p_body, found);
                     });
  }
}

void ScanToMapMatcher::search_edges(const Eigen::Isometry3d& pose,
                                    std::span<const Eigen::Vector3f> pts, const VoxelMap& map) {
  for_each_neighbourhood(pose, pts, map, [this](const Eigen::Vector3d& p_body,
                                                const Eigen::Vector3d& pw, const Neighbours& nb) {
    Eigen::Vector3d c;
    Eigen::Matrix3d cov;
    spread(nb, c, cov);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(cov);
    const Eigen::Vector3d ev = es.eigenvalues();                                // ascending
    if (ev(2) < static_cast<double>(params_.edge_line_ratio) * ev(1)) return;  // not a line
    const Eigen::Vector3d u = es.eigenvectors().col(2).normalized();
    const Eigen::Vector3d e = (pw - c) - u * u.dot(pw - c);  // perpendicular offset
    const double r = e.norm();
    if (r > 1.0) return;
    corr_.push_back({p_body, c, u, 0.0, true});
    ++edges_;
  });
}

void ScanToMapMatcher::search_planes(const Eigen::Isometry3d& pose,
                                     std::span<const Eigen::Vector3f> pts, const VoxelMap& map) {
  for_each_neighbourhood(pose, pts, map, [this](const Eigen::Vector3d& p_body,
                                                const Eigen::Vector3d& pw, const Neighbours& nb) {
    // Plane through the neighbours' centroid, normal = direction of least spread. (LOAM's
    // n.x + 1 = 0 least-squares form breaks down for planes through the map origin.)
    Eigen::Vector3d c;
    Eigen::Matrix3d cov;
    spread(nb, c, cov);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(cov);
    const Eigen::Vector3d lam = es.eigenvalues();  // ascending
    // Neighbours along one scan ring are a line: its "normal" is arbitrary about the line.
    if (lam(0) > static_cast<double>(params_.plane_flatness) * lam(1)) return;
    const Eigen::Vector3d n = es.eigenvectors().col(0).normalized();
    const double d = -n.dot(c);
    for (int j = 0; j < nb.count; ++j) {
      if (std::abs(n.dot(nb.points[static_cast<std::size_t>(j)].cast<double>()) + d) >
          static_cast<double>(params_.max_plane_fit_error)) {
        return;  // not planar
      }
    }
    if (std::abs(n.dot(pw) + d) > 1.0) return;
    corr_.push_back({p_body, c, n, d, false});
    ++planes_;
  });
}

// Residual r along unit direction `dir` at world point R p_b + t. With the right perturbation
// T <- T * exp([dtheta, 0]) and t <- t + dt: dr/d(dtheta) = -dir^T R [p_b]x = (p_b x R^T dir)^T,
// dr/d(dt) = dir^T.
void ScanToMapMatcher::accumulate(const Eigen::Isometry3d& pose, Normal6& acc) const {
  const Eigen::Matrix3d rot = pose.linear();
  for (const Correspondence& c : corr_) {
    const Eigen::Vector3d pw = pose * c.p_body;
    Eigen::Vector3d dir;
    double r = 0.0;
    if (c.edge) {
      const Eigen::Vector3d e = (pw - c.a) - c.u * c.u.dot(pw - c.a);
      r = e.norm();
      if (r < 1e-9) continue;
      dir = e / r;
    } else {
      dir = c.u;
      r = c.u.dot(pw) + c.d;
    }
    Eigen::Matrix<double, 6, 1> j;
    j.head<3>() = c.p_body.cross(rot.transpose() * dir);
    j.tail<3>() = dir;
    const double a = std::abs(r);
    const double w = a <= params_.huber_delta ? 1.0 : params_.huber_delta / a;  // Huber
    acc.jtj.noalias() += (w * j) * j.transpose();
    acc.jtr.noalias() += (w * r) * j;
    acc.abs_residual_sum += a;
  }
}

// Gauss-Newton step with solution remapping: directions of weak information are not updated.
// With keep_tilt the step is restricted to dx = B y, y = [world yaw, dt] (B: 6 x 4).
Eigen::Matrix<double, 6, 1> ScanToMapMatcher::solve(const Normal6& acc, const Eigen::Matrix3d& rot,
                                                    std::uint8_t& degenerate_mask) const {
  degenerate_mask = 0;
  Eigen::Matrix<double, 6, 1> dx = Eigen::Matrix<double, 6, 1>::Zero();
  if (!params_.keep_tilt) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(acc.jtj);
    for (int i = 0; i < 6; ++i) {
      if (es.eigenvalues()(i) < params_.degenerate_eigenvalue) {
        degenerate_mask = static_cast<std::uint8_t>(degenerate_mask | (1U << i));
        continue;
      }
      const auto v = es.eigenvectors().col(i);
      dx -= v * (v.dot(acc.jtr) / es.eigenvalues()(i));
    }
    return dx;
  }
  Eigen::Matrix<double, 6, 4> b = Eigen::Matrix<double, 6, 4>::Zero();
  b.block<3, 1>(0, 0) = rot.transpose().col(2);  // body-frame axis of a world-z rotation
  b.block<3, 3>(3, 1).setIdentity();
  const Eigen::Matrix4d h = b.transpose() * acc.jtj * b;
  const Eigen::Vector4d g = b.transpose() * acc.jtr;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(h);
  Eigen::Vector4d y = Eigen::Vector4d::Zero();
  for (int i = 0; i < 4; ++i) {
    if (es.eigenvalues()(i) < params_.degenerate_eigenvalue) {
      degenerate_mask = static_cast<std::uint8_t>(degenerate_mask | (1U << i));
      continue;
    }
    const auto v = es.eigenvectors().col(i);
    y -= v * (v.dot(g) / es.eigenvalues()(i));
  }
  return b * y;
}

ScanToMapResult ScanToMapMatcher::match(const Eigen::Isometry3d& guess,
                                        std::span<const Eigen::Vector3f> edges_body,
                                        std::span<const Eigen::Vector3f> planes_body,
                                        const VoxelMap& edge_map, const VoxelMap& plane_map) {
  ScanToMapResult res;
  res.pose = guess;
  Eigen::Isometry3d searched_at = guess;
  bool search = true;
  for (int it = 0; it < params_.max_iterations; ++it) {
    if (search) {
      corr_.clear();
      edges_ = 0;
      planes_ = 0;
      search_edges(res.pose, edges_body, edge_map);
      search_planes(res.pose, planes_body, plane_map);
      searched_at = res.pose;
      ++res.searches;
      search = false;
    }
    Normal6 acc;
    accumulate(res.pose, acc);
    res.edge_matches = edges_;
    res.plane_matches = planes_;
    res.iterations = it + 1;
    const int n = edges_ + planes_;
    if (n < params_.min_correspondences) {
      res.ok = false;
      return res;
    }
    res.mean_abs_residual = acc.abs_residual_sum / n;
    res.information = acc.jtj;
    const Eigen::Matrix<double, 6, 1> dx = solve(acc, res.pose.linear(), res.degenerate_mask);
    if (!dx.allFinite()) {
      res.ok = false;
      return res;
    }
    res.pose.linear() = res.pose.linear() * nav::exp_so3(dx.head<3>());
    res.pose.translation() += dx.tail<3>();
    const Eigen::Isometry3d moved = searched_at.inverse() * res.pose;
    search = moved.translation().norm() > params_.reassociate_translation ||
             Eigen::AngleAxisd(moved.linear()).angle() > params_.reassociate_rotation;
    if (dx.head<3>().norm() < params_.converged_rotation &&
        dx.tail<3>().norm() < params_.converged_translation && !search) {
      break;
    }
  }
  // Re-orthonormalise the rotation after the updates.
  res.pose.linear() = Eigen::Quaterniond(res.pose.linear()).normalized().toRotationMatrix();
  res.ok = true;
  return res;
}

}  // namespace lins::mapping
