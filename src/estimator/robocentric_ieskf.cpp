#include "lins/estimator/robocentric_ieskf.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace lins::estimator {
namespace {

/// The 6x6 pose block [p, theta] of an 18-dim quantity lives at rows 0-2 and 6-8.
constexpr std::array<int, 6> kPoseIdx{kIdxP,     kIdxP + 1,     kIdxP + 2,
                                      kIdxTheta, kIdxTheta + 1, kIdxTheta + 2};

Vec3 to_vec(const FeaturePoint& f) {
  return Vec3(static_cast<double>(f.x), static_cast<double>(f.y), static_cast<double>(f.z));
}

}  // namespace

RobocentricIeskf::RobocentricIeskf(const FilterParams& params, const ImuNoiseDensity& noise,
                                   const LidarExtrinsic& extrinsic, std::size_t max_features)
    : params_(params),
      noise_(noise),
      extrinsic_(extrinsic),
      edge_b_(max_features),
      plane_b_(max_features) {}

void RobocentricIeskf::reset(const LocalState& x, const StateCov& p) {
  x_ = x;
  p_ = p;
}

void RobocentricIeskf::propagate(const ImuReading& r0, const ImuReading& r1, double dt) {
  if (!(dt > 0.0)) return;
  const LocalState begin = x_;
  propagate_nominal(x_, r0, r1, dt);
  propagate_covariance(p_, begin, r0, r1, dt, noise_);
}

void RobocentricIeskf::add_constraint(const Vec3& q_b, const Vec3& n_l, double r, const Mat3& rot,
                                      const Mat3& jr, Accumulated& acc) const {
  const double ar = std::fabs(r);
  // Huber weight on the residual, then the measurement noise M_k = sigma^2 (J M J^T, Eq. (12)).
  const double w = ar <= params_.huber_delta ? 1.0 : params_.huber_delta / ar;
  const double info = w / (params_.lidar_noise_std * params_.lidar_noise_std);
  const HRow h = residual_jacobian(q_b, n_l, rot, jr, extrinsic_);
  acc.s.noalias() += info * h.transpose() * h;
  acc.b.noalias() += (info * r) * h.transpose();
  acc.wr2 += w * r * r;
  acc.w += w;
}

void RobocentricIeskf::accumulate(const LocalState& xj, const ErrorVec& e,
                                  const FeatureVoxelMap& prev_edges,
                                  const FeatureVoxelMap& prev_planes, Accumulated& acc) const {
  const Mat3 rot = xj.q.toRotationMatrix();
  const Mat3 jr = right_jacobian(e.segment<3>(kIdxTheta));
  const auto max_d = params_.max_neighbor_distance;
  FeatureVoxelMap::Neighbours nb;
  std::array<Vec3, FeatureVoxelMap::kMaxNeighbours> pts;
  for (std::size_t i = 0; i < n_edges_; ++i) {
    const Vec3 x = to_previous_lidar(edge_b_[i], rot, xj.p, extrinsic_);  // Eq. (14)
    if (!prev_edges.find_neighbours(static_cast<float>(x.x()), static_cast<float>(x.y()),
                                    static_cast<float>(x.z()), max_d, nb)) {
      continue;
    }
    for (std::uint32_t k = 0; k < nb.count; ++k) pts[k] = to_vec(prev_edges.point(nb.idx[k]));
    LineFit line;
    if (!fit_line(pts.data(), nb.count, params_.edge_tolerance, line)) continue;
    const double r = edge_distance(x, line.a, line.b);  // Eq. (13), edge
    if (r > params_.max_residual) continue;
    add_constraint(edge_b_[i], edge_normal(x, line.a, line.b), r, rot, jr, acc);
    ++acc.edges;
  }
  for (std::size_t i = 0; i < n_planes_; ++i) {
    const Vec3 x = to_previous_lidar(plane_b_[i], rot, xj.p, extrinsic_);  // Eq. (14)
    if (!prev_planes.find_neighbours(static_cast<float>(x.x()), static_cast<float>(x.y()),
                                     static_cast<float>(x.z()), max_d, nb) ||
        nb.count < 3) {
      continue;
    }
    for (std::uint32_t k = 0; k < nb.count; ++k) pts[k] = to_vec(prev_planes.point(nb.idx[k]));
    PlaneFit plane;
    if (!fit_plane(pts.data(), nb.count, params_.plane_tolerance, plane)) continue;
    const double r = plane.n.dot(x - plane.c);  // Eq. (13), plane (signed)
    if (std::fabs(r) > params_.max_residual) continue;
    add_constraint(plane_b_[i], plane.n, r, rot, jr, acc);
    ++acc.planes;
  }
}

void RobocentricIeskf::remap_degenerate(Accumulated& acc, UpdateReport& report) const {
  // Directions of the lidar information with small eigenvalues carry no usable constraint
  // (e.g. a long corridor or an open port): drop them from S and b so that the filter keeps
  // the IMU prior there (solution remapping / projection).
  const Eigen::SelfAdjointEigenSolver<Mat6> eig(acc.s);
  const Vec6 lambda = eig.eigenvalues();
  const Mat6 v = eig.eigenvectors();
  for (int i = 0; i < 6; ++i) report.eigenvalues[static_cast<std::size_t>(i)] = lambda(i);
  report.weakest_direction = v.col(0);
  std::uint8_t weak = 0;
  Mat6 s = Mat6::Zero();
  Mat6 proj = Mat6::Zero();
  for (int i = 0; i < 6; ++i) {
    if (lambda(i) < params_.degeneracy_min_eigen) {
      ++weak;
      continue;
    }
    s.noalias() += lambda(i) * v.col(i) * v.col(i).transpose();
    proj.noalias() += v.col(i) * v.col(i).transpose();
  }
  report.degenerate_directions = weak;
  if (weak > 0) {
    acc.s = s;
    acc.b = proj * acc.b;
  }
}

UpdateReport RobocentricIeskf::update(std::span<const FeaturePoint> edges,
                                      std::span<const FeaturePoint> planes,
                                      const FeatureVoxelMap& prev_edges,
                                      const FeatureVoxelMap& prev_planes) {
  UpdateReport report;
  n_edges_ = std::min(edges.size(), edge_b_.size());
  n_planes_ = std::min(planes.size(), plane_b_.size());
  for (std::size_t i = 0; i < n_edges_; ++i) {
    edge_b_[i] = extrinsic_.r_bl * to_vec(edges[i]) + extrinsic_.t_bl;
  }
  for (std::size_t i = 0; i < n_planes_; ++i) {
    plane_b_[i] = extrinsic_.r_bl * to_vec(planes[i]) + extrinsic_.t_bl;
  }
  const LocalState prior = x_;
  ErrorVec e = ErrorVec::Zero();
  StateCov s18 = StateCov::Zero();
  StateCov a_mat = StateCov::Identity();
  for (std::uint32_t j = 0; j < std::max<std::uint32_t>(1, params_.max_iterations); ++j) {
    const LocalState xj = boxplus(prior, e);  // Eq. (4)
    Accumulated acc;
    accumulate(xj, e, prev_edges, prev_planes, acc);
    report.iterations = j + 1;
    report.edge_matches = acc.edges;
    report.plane_matches = acc.planes;
    report.rms_residual = acc.w > 0.0 ? std::sqrt(acc.wr2 / acc.w) : 0.0;
    if (acc.edges + acc.planes < params_.min_correspondences) {
      report.applied = false;
      x_ = prior;
      return report;
    }
    remap_degenerate(acc, report);
    // Information form of Eq. (15): K = (H^T M^-1 H + P^-1)^-1 H^T M^-1, written as
    // (I + P S)^-1 P H^T M^-1 so that P (singular right after re-anchoring) is never inverted.
    s18.setZero();
    ErrorVec b18 = ErrorVec::Zero();
    for (int r = 0; r < 6; ++r) {
      b18(kPoseIdx[static_cast<std::size_t>(r)]) = acc.b(r);
      for (int c = 0; c < 6; ++c) {
        s18(kPoseIdx[static_cast<std::size_t>(r)], kPoseIdx[static_cast<std::size_t>(c)]) =
            acc.s(r, c);
      }
    }
    a_mat = (StateCov::Identity() + p_ * s18).partialPivLu().inverse();
    // Eq. (16), (17) as the Gauss-Newton step of Eq. (12): dx_{j+1} = K (H dx_j - f(x_j)).
    const ErrorVec e_next = a_mat * (p_ * (s18 * e - b18));
    const ErrorVec delta = e_next - e;
    e = e_next;
    if (delta.segment<3>(kIdxP).norm() < params_.converge_translation &&
        delta.segment<3>(kIdxTheta).norm() < params_.converge_rotation) {
      report.converged = true;
      break;
    }
  }
  // Eq. (18), Joseph form with K H = A P S and K M K^T = A P S P A^T.
  const StateCov kh = a_mat * p_ * s18;
  const StateCov ikh = StateCov::Identity() - kh;
  StateCov p_new = ikh * p_ * ikh.transpose() + a_mat * p_ * s18 * p_ * a_mat.transpose();
  p_ = 0.5 * (p_new + p_new.transpose());
  x_ = boxplus(prior, e);
  report.applied = true;
  return report;
}

RelativeMotion RobocentricIeskf::reanchor() {
  RelativeMotion rel;
  rel.r = x_.q.toRotationMatrix();
  rel.p = x_.p;
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      rel.covariance(r, c) =
          p_(kPoseIdx[static_cast<std::size_t>(r)], kPoseIdx[static_cast<std::size_t>(c)]);
    }
  }
  // Eq. (19): [0, R^T v, q0, b_a, b_g, R^T g]. The error of v' = R^T v with R = R^- Exp(dtheta)
  // is R^T dv + [v']_x dtheta (same for g); the relative pose gets zero covariance.
  const Mat3 rt = rel.r.transpose();
  const Vec3 v_new = rt * x_.v;
  const Vec3 g_new = rt * x_.g;
  StateCov j = StateCov::Zero();
  j.block<3, 3>(kIdxV, kIdxV) = rt;
  j.block<3, 3>(kIdxV, kIdxTheta) = skew(v_new);
  j.block<3, 3>(kIdxBa, kIdxBa) = Mat3::Identity();
  j.block<3, 3>(kIdxBg, kIdxBg) = Mat3::Identity();
  j.block<3, 3>(kIdxG, kIdxG) = rt;
  j.block<3, 3>(kIdxG, kIdxTheta) = skew(g_new);
  const StateCov p_new = j * p_ * j.transpose();
  p_ = 0.5 * (p_new + p_new.transpose());
  x_.p.setZero();
  x_.q.setIdentity();
  x_.v = v_new;
  x_.g = g_new;
  return rel;
}

}  // namespace lins::estimator
