#include "lins/mapping/map_refiner.hpp"

#include <chrono>
#include <cmath>

namespace lins::mapping {

MapRefiner::MapRefiner(const MapRefinerParams& params)
    : params_(params),
      matcher_(params.matcher),
      edges_(params.edge_map),
      planes_(params.plane_map),
      global_(params.global_map) {}

bool MapRefiner::is_keyframe(const Eigen::Isometry3d& pose) const {
  if (keyframes_ == 0) return true;
  const Eigen::Isometry3d d = last_keyframe_.inverse() * pose;
  const double angle = Eigen::AngleAxisd(d.linear()).angle();
  return d.translation().norm() >= params_.keyframe_distance || angle >= params_.keyframe_angle;
}

void MapRefiner::insert_features(const Eigen::Isometry3d& pose, const MappingInput& in) {
  const Eigen::Isometry3f pf = pose.cast<float>();
  for (const Eigen::Vector3f& p : in.edges_body) {
    const Eigen::Vector3f w = pf * p;
    edges_.insert(w);
    global_.insert(w);
  }
  for (const Eigen::Vector3f& p : in.planes_body) {
    const Eigen::Vector3f w = pf * p;
    planes_.insert(w);
    global_.insert(w);
  }
}

MappingOutput MapRefiner::process(const MappingInput& in) {
  const auto t0 = std::chrono::steady_clock::now();
  MappingOutput out;
  out.time = in.time;
  const Eigen::Isometry3d guess = correction_ * in.odometry_pose;
  Eigen::Isometry3d pose = guess;
  if (keyframes_ > 0) {
    const ScanToMapResult r =
        matcher_.match(guess, in.edges_body, in.planes_body, edges_, planes_);
    out.iterations = r.iterations;
    out.edge_matches = r.edge_matches;
    out.plane_matches = r.plane_matches;
    out.degenerate_mask = r.degenerate_mask;
    // Accept a refinement only when it is finite and does not jump implausibly.
    const Eigen::Isometry3d step = guess.inverse() * r.pose;
    const bool plausible = r.ok && step.translation().norm() < 2.0 &&
                           Eigen::AngleAxisd(step.linear()).angle() < 0.3;
    if (plausible) {
      pose = r.pose;
      out.refined = true;
      correction_ = pose * in.odometry_pose.inverse();
    }
  }
  if (keyframes_ == 0 || (out.refined && is_keyframe(pose))) {
    insert_features(pose, in);
    last_keyframe_ = pose;
    ++keyframes_;
    out.keyframe = true;
  }
  if (++scans_ % params_.evict_every == 0) {
    const Eigen::Vector3f c = pose.translation().cast<float>();
    edges_.evict_outside(c, params_.local_radius);
    planes_.evict_outside(c, params_.local_radius);
  }
  out.pose = pose;
  out.correction = correction_;
  out.process_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                       std::chrono::steady_clock::now() - t0)
                       .count();
  return out;
}

}  // namespace lins::mapping
