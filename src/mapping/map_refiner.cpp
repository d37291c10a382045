#include "lins/mapping/map_refiner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "lins/common/angles.hpp"
#include "lins/mapping/pcd_writer.hpp"

namespace lins::mapping {

namespace {
ScanToMapParams sized(ScanToMapParams p, std::uint32_t features) {
  p.max_features = features;
  return p;
}
}  // namespace

MapRefiner::MapRefiner(const MapRefinerParams& params)
    : params_(params),
      matcher_(sized(params.matcher, params.max_match_edges + params.max_match_planes)),
      edges_(params.edge_map),
      planes_(params.plane_map),
      match_edges_(params.max_match_edges),
      match_planes_(params.max_match_planes),
      store_(params.keyframe_capacity, params.keyframe_max_edges, params.keyframe_max_planes),
      loops_(params.loop) {}

bool MapRefiner::is_keyframe(const Eigen::Isometry3d& pose) const {
  if (keyframes_ == 0) return true;
  const Eigen::Isometry3d d = last_keyframe_.inverse() * pose;
  const double angle = Eigen::AngleAxisd(d.linear()).angle();
  return d.translation().norm() >= params_.keyframe_distance || angle >= params_.keyframe_angle;
}

void MapRefiner::insert_features(const Eigen::Isometry3d& pose,
                                 std::span<const Eigen::Vector3f> edges,
                                 std::span<const Eigen::Vector3f> planes) {
  const Eigen::Isometry3f pf = pose.cast<float>();
  edges_.insert_transformed(pf, edges);
  planes_.insert_transformed(pf, planes);
}

void MapRefiner::rebuild_local_map() {
  edges_.clear();
  planes_.clear();
  const std::uint32_t n = store_.size();
  const std::uint32_t first = n > params_.rebuild_keyframes ? n - params_.rebuild_keyframes : 0;
  for (std::uint32_t i = n; i-- > first;) {  // newest first: they win the voxel slots
    insert_features(store_.at(i).pose, store_.edges(i), store_.planes(i));
  }
}

std::uint64_t MapRefiner::save_map(const std::filesystem::path& path, float voxel) const {
  std::uint64_t total = 0;
  for (std::uint32_t i = 0; i < store_.size(); ++i)
    total += store_.edges(i).size() + store_.planes(i).size();
  // Sized for the worst case and used once: resident only as far as it is filled.
  VoxelMap map({voxel * 4.0F, voxel,
                static_cast<std::uint32_t>(std::max<std::uint64_t>(total / 4, 16)), false});
  for (std::uint32_t i = 0; i < store_.size(); ++i) {
    const Eigen::Isometry3f t = store_.at(i).pose.cast<float>();
    for (const auto& p : store_.edges(i)) map.insert(t * p);
    for (const auto& p : store_.planes(i)) map.insert(t * p);
  }
  return write_pcd(path, map);
}

namespace {
/// Copies at most out.size() points of `in`, evenly strided, and returns the filled prefix.
std::span<const Eigen::Vector3f> strided(std::span<const Eigen::Vector3f> in,
                                         std::vector<Eigen::Vector3f>& out) {
  if (in.size() <= out.size()) return in;
  const std::size_t n = out.size();
  for (std::size_t i = 0; i < n; ++i) out[i] = in[i * in.size() / n];
  return {out.data(), n};
}
}  // namespace

MappingOutput MapRefiner::process(const MappingInput& in) {
  const auto t0 = std::chrono::steady_clock::now();
  MappingOutput out;
  out.time = in.time;
  const Eigen::Isometry3d guess = correction_ * in.odometry_pose;
  Eigen::Isometry3d pose = guess;
  if (keyframes_ > 0) {
    const ScanToMapResult r =
        matcher_.match(guess, strided(in.edges_body, match_edges_),
                       strided(in.planes_body, match_planes_), edges_, planes_);
    out.iterations = r.iterations;
    out.edge_matches = r.edge_matches;
    out.plane_matches = r.plane_matches;
    out.degenerate_mask = r.degenerate_mask;
    // Accept a refinement only when it is finite and does not jump implausibly.
    const Eigen::Isometry3d step = guess.inverse() * r.pose;
    const bool plausible =
        r.ok && step.translation().norm() < 2.0 && Eigen::AngleAxisd(step.linear()).angle() < 0.3;
    if (plausible) {
      pose = r.pose;
      out.refined = true;
      correction_ = pose * in.odometry_pose.inverse();
    }
  }
  if (keyframes_ == 0 || (out.refined && is_keyframe(pose))) {
    insert_features(pose, in.edges_body, in.planes_body);
    store_.add(in.time, pose, in.edges_body, in.planes_body);
    last_keyframe_ = pose;
    ++keyframes_;
    out.keyframe = true;
    if (const auto loop = loops_.try_close(store_)) {
      const Eigen::Isometry3d delta = LoopCloser::distribute(store_, *loop);
      pose = delta * pose;
      correction_ = delta * correction_;
      last_keyframe_ = pose;
      rebuild_local_map();
      out.loop_closed = true;
    }
  }
  if (++scans_ % params_.evict_every == 0) {
    const Eigen::Vector3f c = pose.translation().cast<float>();
    edges_.evict_outside(c, params_.local_radius);
    planes_.evict_outside(c, params_.local_radius);
  }
  out.pose = pose;
  out.correction = correction_;
  out.process_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0)
          .count();
  return out;
}

}  // namespace lins::mapping

namespace lins::mapping {

MapRefinerParams params_from_config(const MappingConfig& c) {
  MapRefinerParams p;
  p.loop.enabled = c.loop_closure;
  p.local_radius = static_cast<float>(c.local_radius);
  p.keyframe_distance = c.keyframe_distance;
  p.keyframe_angle = c.keyframe_angle_deg * kDegToRad;
  return p;
}

}  // namespace lins::mapping
