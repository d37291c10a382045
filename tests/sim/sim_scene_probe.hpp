// Test helpers that look at a scene the way the lidar does: a VLP-16-like ring of rays from a
// point, the surface normal where a ray hit, and how far a primitive is from a route point;
// and how much the motion changes between nearby samples.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "tools/lins-sim/scene.hpp"
#include "tools/lins-sim/scene_catalog.hpp"
#include "tools/lins-sim/trajectory.hpp"

namespace lins::sim::test {

struct ProbeReturn {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double range = 0.0;
  bool ground = false;
};

/// 16 beams from -15 to +15 deg every 2 deg, every 1 deg of azimuth, out to 100 m.
[[nodiscard]] std::vector<ProbeReturn> probe_ring(const Scene& scene,
                                                  const Eigen::Vector3d& origin);

/// Unit outward normal of primitive `p` at a point on its surface.
[[nodiscard]] Eigen::Vector3d surface_normal(const Primitive& p, const Eigen::Vector3d& x);

/// Horizontal distance from (x, y) to the primitive's footprint (0 inside).
[[nodiscard]] double horizontal_distance(const Primitive& p, const Eigen::Vector2d& x);

/// Names parameterised tests after the scene ("AllScenes/SimSceneGrid.X/offroad").
inline std::string scene_param_name(const ::testing::TestParamInfo<SceneKind>& info) {
  return scene_kind_name(info.param);
}

/// Largest change of acceleration (m/s^2) and body rate (rad/s) between samples dt apart over
/// [0, seconds).
struct StepChange {
  double accel = 0.0;
  double rate = 0.0;
};
[[nodiscard]] StepChange max_step_change(const Trajectory& trajectory, double seconds, double dt);

}  // namespace lins::sim::test
