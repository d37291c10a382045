// Everything the sensors observe: the scene, its road, and the vehicle trajectory, built
// deterministically from (scene kind, seed, duration).
#pragma once

#include <cstdint>
#include <memory>

#include "tools/lins-sim/scene.hpp"
#include "tools/lins-sim/scene_catalog.hpp"
#include "tools/lins-sim/trajectory.hpp"

namespace lins::sim {

struct SimWorld {
  SceneKind kind = SceneKind::kCity;
  RouteSpec route;
  int laps = 1;
  std::unique_ptr<WaveField> road;
  std::unique_ptr<Scene> scene;
  std::unique_ptr<Trajectory> trajectory;
};

/// Builds the world for a run of `seconds` (enough laps that the route does not run out).
[[nodiscard]] SimWorld make_world(SceneKind kind, std::uint64_t seed, double seconds);

}  // namespace lins::sim
