#include "tests/reliability/pose_consistency.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace lins::reliability {
namespace {

constexpr int kStatusTracking = 1;
constexpr double kFloorM2 = 1e-6;

Eigen::Vector3d position(const TumPose& p) { return {p.v[0], p.v[1], p.v[2]}; }

Eigen::Matrix3d rotation(const TumPose& p) {
  return Eigen::Quaterniond(p.v[6], p.v[3], p.v[4], p.v[5]).normalized().toRotationMatrix();
}

/// Ground truth at t: position interpolated, the nearer sample's pose.
Eigen::Vector3d gt_position(const Tum& gt, double t, const TumPose** nearest) {
  const auto& g = gt.poses;
  const auto it = std::lower_bound(g.begin(), g.end(), t,
                                   [](const TumPose& p, double x) { return p.t < x; });
  if (it == g.begin() || it == g.end()) {
    *nearest = it == g.begin() ? &g.front() : &g.back();
    return position(**nearest);
  }
  const TumPose& a = *(it - 1);
  const TumPose& b = *it;
  const double f = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0.0;
  *nearest = f < 0.5 ? &a : &b;
  return position(a) + f * (position(b) - position(a));
}

Eigen::Matrix3d covariance_of(const TumPose& c) {
  Eigen::Matrix3d m;
  m << c.v[1], c.v[2], c.v[3], c.v[2], c.v[4], c.v[5], c.v[3], c.v[5], c.v[6];
  return m;
}

}  // namespace

PoseConsistency pose_consistency(const fs::path& groundtruth, const fs::path& poses,
                                 const fs::path& covariance) {
  PoseConsistency out;
  const Tum gt = read_tum(groundtruth);
  const Tum est = read_tum(poses);
  const Tum cov = read_tum(covariance);  // time status cxx cxy cxz cyy cyz czz: 8 columns too
  if (gt.poses.empty() || est.poses.empty() || cov.poses.size() != est.poses.size()) return out;
  const double t0 = gt.poses.front().t;
  const double t1 = gt.poses.back().t;
  std::size_t first = 0;
  while (first < est.poses.size() &&
         (cov.poses[first].v[0] == 0.0 || est.poses[first].t < t0 || est.poses[first].t > t1)) {
    ++first;
  }
  if (first == est.poses.size()) return out;
  const TumPose* g0 = nullptr;
  const Eigen::Vector3d p_gt0 = gt_position(gt, est.poses[first].t, &g0);
  const Eigen::Matrix3d r_anchor = rotation(*g0) * rotation(est.poses[first]).transpose();
  const Eigen::Vector3d p_est0 = position(est.poses[first]);
  for (std::size_t k = first; k < est.poses.size(); ++k) {
    const TumPose& e = est.poses[k];
    const int status = static_cast<int>(cov.poses[k].v[0]);
    if (e.t > t1 || status == 0) continue;
    const TumPose* unused = nullptr;
    const Eigen::Vector3d err =
        r_anchor * (position(e) - p_est0) + p_gt0 - gt_position(gt, e.t, &unused);
    Eigen::Matrix3d m = r_anchor * covariance_of(cov.poses[k]) * r_anchor.transpose();
    m.diagonal().array() += kFloorM2;
    bool inside = true;
    for (int i = 0; i < 3; ++i) inside = inside && std::fabs(err(i)) <= 3.0 * std::sqrt(m(i, i));
    ++out.poses;
    out.inside += inside ? 1U : 0U;
    if (status == kStatusTracking) {
      ++out.tracking;
      out.tracking_outside += inside ? 0U : 1U;
    }
  }
  out.ok = out.poses > 0;
  return out;
}

}  // namespace lins::reliability
