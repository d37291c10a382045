#include "lins/estimator/robocentric_ieskf.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace lins::estimator {
namespace {

/// The 6x6 pose block [p, theta] of an 18-dim quantity lives at rows 0-2 and 6-8.
constexpr std::array<int, 6> kPoseIdx{kIdxP,     kIdxP + 1,     kIdxP + 2,
                                      kIdxTheta, kIdxTheta + 1, kIdxTheta + 2};

using PoseCols = Eigen::Matrix<double, kStateDim, 6>;

Vec3 to_vec(const FeaturePoint& f) {
  return Vec3(static_cast<double>(f.x), static_cast<double>(f.y), static_cast<double>(f.z));
}

/// P E: the columns of P at the pose indices.
PoseCols pose_cols(const StateCov& p) {
  PoseCols u;
  u.leftCols<3>() = p.middleCols<3>(kIdxP);
  u.rightCols<3>() = p.middleCols<3>(kIdxTheta);
  return u;
}

/// E^T P E: the 6x6 pose block.
Mat6 pose_block(const StateCov& p) {
  Mat6 b;
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      b(r, c) = p(kPoseIdx[static_cast<std::size_t>(r)], kPoseIdx[static_cast<std::size_t>(c)]);
    }
  }
  return b;
}

Vec6 pose_of(const ErrorVec& e) {
  Vec6 v;
  v << e.segment<3>(kIdxP), e.segment<3>(kIdxTheta);
  return v;
}

}  // namespace

RobocentricIeskf::RobocentricIeskf(const FilterParams& params, const ImuNoiseDensity& noise,
                                   const LidarExtrinsic& extrinsic, std::size_t max_features)
    : params_(params),
      noise_(noise),
      extrinsic_(extrinsic),
      edge_b_(max_features),
      plane_b_(max_features),
      edge_match_(max_features),
      plane_match_(max_features) {}

void RobocentricIeskf::reset(const LocalState& x, const StateCov& p) {
  x_ = x;
  p_ = p;
  published_p_ = p;
  published_cross_.setZero();  // a restarted local state owes nothing to the world error
  last_update_.valid = false;
}

void RobocentricIeskf::propagate(const ImuReading& r0, const ImuReading& r1, double dt) {
  if (!(dt > 0.0)) return;
  const LocalState begin = x_;
  propagate_nominal(x_, r0, r1, dt);
  propagate_covariance(p_, begin, r0, r1, dt, noise_);
  propagate_covariance(published_p_, begin, r0, r1, dt, noise_);
  // The cross covariance with the world pose: Phi C, Phi = I + F dt at the interval midpoint
  // (as propagate_covariance evaluates Eq. (10)).
  const Vec3 w_hat = 0.5 * (r0.gyro + r1.gyro) - begin.bg;
  const Vec3 a_hat = 0.5 * (r0.accel + r1.accel) - begin.ba;
  const Mat3 r_mid = (begin.q * exp_quat(0.5 * dt * w_hat)).toRotationMatrix();
  const StateCov f = error_state_transition(r_mid, a_hat, w_hat);
  published_cross_ += dt * (f * published_cross_);
}

void RobocentricIeskf::apply_published_update(double deflation) {
  if (!last_update_.valid) return;
  // P+ = (I - K H) P and C+ = (I - K H) C with K H = U G S' E^T, G = (I + S' P_pp)^-1,
  // U = P E (as in update()).
  const Mat6 s = last_update_.information / std::max(deflation, 1.0);
  const PoseCols u = pose_cols(published_p_);
  const Mat6 g =
      Eigen::PartialPivLU<Mat6>(Mat6::Identity() + s * pose_block(published_p_)).inverse();
  const Mat6 gs = g * s;
  Mat6 cross_pose;
  cross_pose << published_cross_.middleRows<3>(kIdxP), published_cross_.middleRows<3>(kIdxTheta);
  published_cross_ -= u * (gs * cross_pose);
  const StateCov p_new = published_p_ - u * gs * u.transpose();
  published_p_ = 0.5 * (p_new + p_new.transpose());
}

void RobocentricIeskf::compose_published(const Mat6& jp, const Mat6& jr, const Mat6& model,
                                         Mat6& world) {
  Mat6 cp;  // Cov(local pose error, world error)
  cp << published_cross_.middleRows<3>(kIdxP), published_cross_.middleRows<3>(kIdxTheta);
  const Mat6 mixed = jr * cp * jp.transpose();
  const Mat6 w = jp * world * jp.transpose() +
                 jr * (pose_block(published_p_) + model) * jr.transpose() + mixed +
                 mixed.transpose();
  world = 0.5 * (w + w.transpose());
  published_cross_ = published_cross_ * jp.transpose() + pose_cols(published_p_) * jr.transpose();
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

bool RobocentricIeskf::needs_search(const Vec3& x, const Match& m, bool search) const {
  const double d = params_.research_distance;
  return search || !((x - m.at).squaredNorm() <= d * d);
}

void RobocentricIeskf::accumulate(const LocalState& xj, const ErrorVec& e,
                                  const FeatureVoxelMap& prev_edges,
                                  const FeatureVoxelMap& prev_planes, bool search,
                                  Accumulated& acc) {
  const Mat3 rot = xj.q.toRotationMatrix();
  const Mat3 jr = right_jacobian(e.segment<3>(kIdxTheta));
  const auto max_d = params_.max_neighbor_distance;
  FeatureVoxelMap::Neighbours nb;
  std::array<Vec3, FeatureVoxelMap::kMaxNeighbours> pts;
  for (std::size_t i = 0; i < n_edges_; ++i) {
    const Vec3 x = to_previous_lidar(edge_b_[i], rot, xj.p, extrinsic_);  // Eq. (14)
    Match& m = edge_match_[i];
    if (needs_search(x, m, search)) {
      m.at = x;
      m.ok = false;
      if (prev_edges.find_neighbours(static_cast<float>(x.x()), static_cast<float>(x.y()),
                                     static_cast<float>(x.z()), max_d, nb)) {
        for (std::uint32_t k = 0; k < nb.count; ++k) pts[k] = to_vec(prev_edges.point(nb.idx[k]));
        LineFit line;
        m.ok = fit_line(pts.data(), nb.count, params_.edge_tolerance, line);
        m.a = line.a;
        m.b = line.b;
      }
    }
    if (!m.ok) continue;
    const double r = edge_distance(x, m.a, m.b);  // Eq. (13), edge
    if (r > params_.max_residual) continue;
    add_constraint(edge_b_[i], edge_normal(x, m.a, m.b), r, rot, jr, acc);
    ++acc.edges;
  }
  for (std::size_t i = 0; i < n_planes_; ++i) {
    const Vec3 x = to_previous_lidar(plane_b_[i], rot, xj.p, extrinsic_);  // Eq. (14)
    Match& m = plane_match_[i];
    if (needs_search(x, m, search)) {
      m.at = x;
      m.ok = false;
      if (prev_planes.find_neighbours(static_cast<float>(x.x()), static_cast<float>(x.y()),
                                      static_cast<float>(x.z()), max_d, nb) &&
          nb.count >= 3) {
        for (std::uint32_t k = 0; k < nb.count; ++k) {
          pts[k] = to_vec(prev_planes.point(nb.idx[k]));
        }
        PlaneFit plane;
        m.ok = fit_plane(pts.data(), nb.count, params_.plane_tolerance, plane);
        m.a = plane.c;
        m.b = plane.n;
      }
    }
    if (!m.ok) continue;
    const double r = m.b.dot(x - m.a);  // Eq. (13), plane (signed)
    if (std::fabs(r) > params_.max_residual) continue;
    add_constraint(plane_b_[i], m.b, r, rot, jr, acc);
    ++acc.planes;
  }
}

void RobocentricIeskf::remap_degenerate(Accumulated& acc, UpdateReport& report, Mat6& v,
                                        Vec6& lambda) const {
  // Directions of the lidar information with small eigenvalues carry no usable constraint
  // (e.g. a long corridor or an open port): drop them from S and b so that the filter keeps
  // the IMU prior there (solution remapping / projection).
  const Eigen::SelfAdjointEigenSolver<Mat6> eig(acc.s);
  lambda = eig.eigenvalues();
  v = eig.eigenvectors();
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

void RobocentricIeskf::innovation(const Accumulated& acc, const Vec6& e_pose, const Mat6& p_pose,
                                  const Mat6& v, const Vec6& lambda, double min_eigen,
                                  UpdateReport& report) {
  // The lidar alone, linearised at x_j, gives the pose error z = e_j - S^-1 b with covariance
  // S^-1 (the Gauss-Newton step of Eq. (12) without prior); the IMU prior says 0 with P^-.
  // Their difference has covariance P^- + S^-1; its squared Mahalanobis length (the NIS of the
  // update) is chi-square with one degree of freedom per non-degenerate direction.
  Eigen::Matrix<double, 6, 6> vk = Eigen::Matrix<double, 6, 6>::Zero();
  Vec6 inv_l = Vec6::Zero();
  int k = 0;
  for (int i = 0; i < 6; ++i) {
    if (lambda(i) < min_eigen) continue;
    vk.col(k) = v.col(i);
    inv_l(k) = 1.0 / lambda(i);
    ++k;
  }
  report.nis_dof = static_cast<std::uint8_t>(k);
  report.nis = 0.0;
  if (k == 0) return;
  // In the basis of the kept eigenvectors (zero columns past k, padded with identity there so
  // that the fixed-size solve ignores them).
  const Vec6 zk = vk.transpose() * e_pose - inv_l.cwiseProduct(vk.transpose() * acc.b);
  Mat6 c = vk.transpose() * p_pose * vk;
  c.diagonal() += inv_l;
  for (int i = k; i < 6; ++i) c(i, i) = 1.0;
  const Eigen::LDLT<Mat6> ldlt(c);
  const double d = zk.dot(ldlt.solve(zk));
  report.nis = std::isfinite(d) ? d : 0.0;
}

UpdateReport RobocentricIeskf::update(std::span<const FeaturePoint> edges,
                                      std::span<const FeaturePoint> planes,
                                      const FeatureVoxelMap& prev_edges,
                                      const FeatureVoxelMap& prev_planes) {
  UpdateReport report;
  last_update_.valid = false;
  n_edges_ = std::min(edges.size(), edge_b_.size());
  n_planes_ = std::min(planes.size(), plane_b_.size());
  for (std::size_t i = 0; i < n_edges_; ++i) {
    edge_b_[i] = extrinsic_.r_bl * to_vec(edges[i]) + extrinsic_.t_bl;
  }
  for (std::size_t i = 0; i < n_planes_; ++i) {
    plane_b_[i] = extrinsic_.r_bl * to_vec(planes[i]) + extrinsic_.t_bl;
  }
  // H is non-zero only in the pose columns [p, theta], so S = H^T M^-1 H is the 6x6 block acc.s
  // and everything below is written with U = P E (the 18x6 pose columns of P) and
  // P_pp = E^T P E: (I + P S)^-1 P E = U (I + S P_pp)^-1 (push-through identity).
  const LocalState prior = x_;
  const PoseCols u = pose_cols(p_);
  const Mat6 p_pp = pose_block(p_);
  ErrorVec e = ErrorVec::Zero();
  Mat6 s6 = Mat6::Zero();
  Mat6 c6 = Mat6::Identity();  // (I + S P_pp)^-1 of the last iteration
  double chi2 = 0.0;            // sum w r^2 / sigma^2 of the last iteration
  std::uint32_t matches = 0;
  for (std::uint32_t j = 0; j < std::max<std::uint32_t>(1, params_.max_iterations); ++j) {
    const LocalState xj = boxplus(prior, e);  // Eq. (4)
    Accumulated acc;
    accumulate(xj, e, prev_edges, prev_planes, j == 0, acc);
    report.iterations = j + 1;
    report.edge_matches = acc.edges;
    report.plane_matches = acc.planes;
    report.rms_residual = acc.w > 0.0 ? std::sqrt(acc.wr2 / acc.w) : 0.0;
    if (acc.edges + acc.planes < params_.min_correspondences) {
      report.applied = false;
      x_ = prior;
      return report;
    }
    chi2 = acc.wr2 / (params_.lidar_noise_std * params_.lidar_noise_std);
    matches = acc.edges + acc.planes;
    Mat6 v;
    Vec6 lambda;
    remap_degenerate(acc, report, v, lambda);
    const Vec6 e_pose = pose_of(e);
    innovation(acc, e_pose, p_pp, v, lambda, params_.degeneracy_min_eigen, report);
    // Information form of Eq. (15): K = (H^T M^-1 H + P^-1)^-1 H^T M^-1, written as
    // (I + P S)^-1 P H^T M^-1 so that P (singular right after re-anchoring) is never inverted.
    // Eq. (16), (17) as the Gauss-Newton step of Eq. (12): dx_{j+1} = K (H dx_j - f(x_j)),
    // i.e. dx_{j+1} = U (I + S P_pp)^-1 (S dx_j,pose - b).
    s6 = acc.s;
    const Eigen::PartialPivLU<Mat6> lu(Mat6::Identity() + s6 * p_pp);
    c6 = lu.inverse();
    const ErrorVec e_next = u * (c6 * (s6 * e_pose - acc.b));
    const ErrorVec delta = e_next - e;
    e = e_next;
    if (delta.segment<3>(kIdxP).norm() < params_.converge_translation &&
        delta.segment<3>(kIdxTheta).norm() < params_.converge_rotation) {
      report.converged = true;
      break;
    }
  }
  // Eq. (18), Joseph form (I - KH) P (I - KH)^T + K M K^T with KH = U W E^T, W = C S and
  // K M K^T = U C S C^T U^T (C = (I + S P_pp)^-1): P+ = P - U N U^T with the 6x6
  // N = W + W^T - W P_pp W^T - C S C^T.
  const Mat6 w = c6 * s6;
  const Mat6 n = w + w.transpose() - w * p_pp * w.transpose() - c6 * s6 * c6.transpose();
  const StateCov p_new = p_ - u * n * u.transpose();
  p_ = 0.5 * (p_new + p_new.transpose());
  x_ = boxplus(prior, e);
  report.applied = true;
  last_update_.information = s6;
  last_update_.reduced_chi2 = matches > 6 ? chi2 / static_cast<double>(matches - 6) : 1.0;
  last_update_.valid = true;
  return report;
}

RelativeMotion RobocentricIeskf::reanchor() {
  RelativeMotion rel;
  rel.r = x_.q.toRotationMatrix();
  rel.p = x_.p;
  rel.covariance = pose_block(published_p_);  // issue 17: the published one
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
  const StateCov pub_new = j * published_p_ * j.transpose();
  published_p_ = 0.5 * (pub_new + pub_new.transpose());
  published_cross_ = j * published_cross_;
  x_.p.setZero();
  x_.q.setIdentity();
  x_.v = v_new;
  x_.g = g_new;
  return rel;
}

}  // namespace lins::estimator
