#include "lins/mapping/loop_closer.hpp"

#include <algorithm>
#include <cmath>

namespace lins::mapping {

namespace {
ScanToMapParams fine_params() {
  ScanToMapParams p;
  p.max_iterations = 12;
  // Keyframe copies are downsampled: a direction is weak only when its information is very low.
  p.degenerate_eigenvalue = 10.0;
  p.keep_tilt = true;  // a loop corrects x, y, z and yaw (roll, pitch are gravity-observable)
  return p;
}
}  // namespace

LoopCloser::LoopCloser(const LoopClosureParams& params)
    : params_(params),
      matcher_(fine_params()),
      submap_edges_({1.0F, 0.2F, params.enabled ? 30'000U : 1U}),
      submap_planes_({1.0F, 0.2F, params.enabled ? 80'000U : 1U}) {
  // A keyframe holds at most keyframe_max_edges + keyframe_max_planes points (950 by default).
  constexpr std::size_t kMaxQuery = 4096;
  coarse_query_.reserve(kMaxQuery);
  edge_query_.resize(kMaxQuery);
  plane_query_.resize(kMaxQuery);
  query_world_.resize(kMaxQuery);
}

std::optional<std::uint32_t> LoopCloser::find_candidate(const KeyframeStore& store) const {
  const std::uint32_t current = store.size() - 1;
  const Keyframe& cur = store.at(current);
  const auto min_age = static_cast<TimeNs>(params_.min_age * 1e9);
  std::optional<std::uint32_t> best;
  double best_d = params_.search_radius;
  for (std::uint32_t i = 0; i < current; ++i) {
    const Keyframe& k = store.at(i);
    if (cur.time - k.time < min_age) break;  // keyframes are in time order
    if (cur.distance - k.distance < params_.min_travel) continue;
    const double d = (k.pose.translation() - cur.pose.translation()).norm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

void LoopCloser::build_submap(const KeyframeStore& store, std::uint32_t candidate) {
  submap_edges_.clear();
  submap_planes_.clear();
  const Keyframe& cur = store.at(store.size() - 1);
  const auto min_age = static_cast<TimeNs>(params_.min_age * 1e9);
  const auto w = static_cast<std::int64_t>(params_.submap_half_width);
  for (std::int64_t j = static_cast<std::int64_t>(candidate) - w;
       j <= static_cast<std::int64_t>(candidate) + w; ++j) {
    if (j < 0 || j >= static_cast<std::int64_t>(store.size())) continue;
    const auto i = static_cast<std::uint32_t>(j);
    if (cur.time - store.at(i).time < min_age) continue;  // only the old visit
    const Eigen::Isometry3f t = store.at(i).pose.cast<float>();
    for (const auto& p : store.edges(i)) submap_edges_.insert(t * p);
    for (const auto& p : store.planes(i)) submap_planes_.insert(t * p);
  }
}

int LoopCloser::score(const Eigen::Isometry3d& cand, float inlier_dist) {
  const Eigen::Isometry3f cf = cand.cast<float>();
  for (std::size_t i = 0; i < n_edge_query_; ++i) query_world_[i] = cf * edge_query_[i];
  for (std::size_t i = 0; i < n_plane_query_; ++i) {
    query_world_[n_edge_query_ + i] = cf * plane_query_[i];
  }
  int inliers = 0;
  const auto count = [&inliers](std::size_t, const Neighbours& nb) { inliers += nb.count; };
  Neighbours nb;
  submap_edges_.nearest_each(std::span<const Eigen::Vector3f>(query_world_.data(), n_edge_query_),
                             1, inlier_dist, nb, count);
  submap_planes_.nearest_each(
      std::span<const Eigen::Vector3f>(query_world_.data() + n_edge_query_, n_plane_query_), 1,
      inlier_dist, nb, count);
  return inliers;
}

Eigen::Isometry3d LoopCloser::coarse_search(const KeyframeStore& store, std::uint32_t current) {
  const Eigen::Isometry3d guess = store.at(current).pose;
  // Ground points match anywhere in x, y: score only points above the lowest ones (walls, poles,
  // trunks, edges), which are what pins the horizontal position and the yaw.
  float z_min = 1e9F;
  for (const auto& p : store.planes(current)) z_min = std::min(z_min, p.z());
  coarse_query_.clear();
  for (const auto& p : store.edges(current)) coarse_query_.push_back({p, false});
  for (const auto& p : store.planes(current)) {
    if (p.z() > z_min + 0.5F) coarse_query_.push_back({p, true});
  }
  const std::size_t total = coarse_query_.size();
  const std::size_t n =
      std::min<std::size_t>(total, static_cast<std::size_t>(params_.coarse_points));
  if (n == 0) return guess;
  const std::size_t stride = total / n;
  n_edge_query_ = 0;
  n_plane_query_ = 0;
  for (std::size_t k = 0; k < total && n_edge_query_ + n_plane_query_ < query_world_.size();
       k += stride) {
    const QueryPoint& qp = coarse_query_[k];
    if (qp.plane) {
      plane_query_[n_plane_query_++] = qp.p;
    } else {
      edge_query_[n_edge_query_++] = qp.p;
    }
  }
  // Coarse to fine: the whole window at twice the steps, scored with twice the inlier distance
  // (so that the peak, about one inlier distance wide, is not missed between grid points), then
  // the fine steps within one coarse step of the best. About 5x fewer candidates than the fine
  // grid over the whole window. Ties keep the first candidate in the scan order.
  Eigen::Isometry3d best = guess;
  const auto search = [&](const Eigen::Isometry3d& centre, int ny, double yaw_step, int nt,
                          double step, float inlier_dist) {
    int best_score = -1;
    Eigen::Isometry3d found = centre;
    for (int iy = -ny; iy <= ny; ++iy) {
      const Eigen::Matrix3d rz =
          Eigen::AngleAxisd(iy * yaw_step, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      for (int ix = -nt; ix <= nt; ++ix) {
        for (int jy = -nt; jy <= nt; ++jy) {
          Eigen::Isometry3d cand = Eigen::Isometry3d::Identity();
          cand.linear() = rz * centre.linear();
          cand.translation() =
              centre.translation() + Eigen::Vector3d(ix * step, jy * step, 0.0);
          const int s = score(cand, inlier_dist);
          if (s > best_score) {
            best_score = s;
            found = cand;
          }
        }
      }
    }
    return found;
  };
  const double coarse_yaw = 2.0 * params_.coarse_yaw_step;
  const double coarse_step = 2.0 * params_.coarse_step;
  best = search(guess, static_cast<int>(std::lround(params_.coarse_yaw_range / coarse_yaw)),
                coarse_yaw, static_cast<int>(std::lround(params_.coarse_range / coarse_step)),
                coarse_step, 2.0F * params_.coarse_inlier_dist);
  best = search(best, 2, params_.coarse_yaw_step, 2, params_.coarse_step,
                params_.coarse_inlier_dist);
  return best;
}

std::optional<LoopResult> LoopCloser::try_close(const KeyframeStore& store) {
  if (!params_.enabled || store.size() < 2) return std::nullopt;
  const std::uint32_t current = store.size() - 1;
  const TimeNs now = store.at(current).time;
  if (attempts_ > 0 && now - last_attempt_ < static_cast<TimeNs>(params_.attempt_interval * 1e9)) {
    return std::nullopt;
  }
  const auto candidate = find_candidate(store);
  if (!candidate) return std::nullopt;
  last_attempt_ = now;
  ++attempts_;
  build_submap(store, *candidate);
  const Eigen::Isometry3d coarse = coarse_search(store, current);
  const ScanToMapResult fine = matcher_.match(coarse, store.edges(current), store.planes(current),
                                              submap_edges_, submap_planes_);
  const double queries =
      static_cast<double>(store.edges(current).size() + store.planes(current).size());
  const double ratio = queries > 0 ? (fine.edge_matches + fine.plane_matches) / queries : 0.0;
  last_ = LoopAttempt{*candidate,
                      ratio,
                      fine.mean_abs_residual,
                      fine.degenerate_mask,
                      fine.ok,
                      (coarse.translation() - store.at(current).pose.translation()).norm()};
  const int weak = __builtin_popcount(fine.degenerate_mask);
  if (!fine.ok || ratio < params_.min_inlier_ratio ||
      fine.mean_abs_residual > params_.max_fine_residual ||
      weak > params_.max_degenerate_directions) {
    return std::nullopt;
  }
  ++closures_;
  return LoopResult{*candidate, current, fine.pose, ratio};
}

Eigen::Isometry3d LoopCloser::distribute(KeyframeStore& store, const LoopResult& loop) {
  const Eigen::Isometry3d old_pose = store.at(loop.current).pose;
  const Eigen::Isometry3d delta = loop.corrected_pose * old_pose.inverse();
  // Written as a rotation about the current keyframe plus a shift, so that a fraction f of it
  // moves keyframes near the loop's start (f ~ 0) hardly at all.
  const Eigen::Vector3d pivot = old_pose.translation();
  const Eigen::Vector3d shift = loop.corrected_pose.translation() - pivot;
  const Eigen::Quaterniond dq(delta.linear());
  const double d0 = store.at(loop.candidate).distance;
  const double span = store.at(loop.current).distance - d0;
  for (std::uint32_t i = loop.candidate + 1; i <= loop.current; ++i) {
    const double f = span > 0 ? (store.at(i).distance - d0) / span : 1.0;
    const Eigen::Matrix3d rf = Eigen::Quaterniond::Identity().slerp(f, dq).toRotationMatrix();
    Eigen::Isometry3d& pose = store.at(i).pose;
    pose.translation() = rf * (pose.translation() - pivot) + pivot + f * shift;
    pose.linear() = rf * pose.linear();
  }
  return delta;
}

}  // namespace lins::mapping
