// Everything the sensors observe: the scene, its road, and the vehicle trajectory, built
// deterministically from (scene kind, world seed, drive seed, duration, start).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "tools/lins-sim/scene.hpp"
#include "tools/lins-sim/scene_catalog.hpp"
#include "tools/lins-sim/trajectory.hpp"

namespace lins::sim {

struct WorldOptions {
  SceneKind kind = SceneKind::kCity;
  std::uint64_t world_seed = 1;   ///< scene layout and road elevation
  std::uint64_t drive_seed = 1;   ///< cruise speeds and suspension motion
  double seconds = 60.0;          ///< recording length
  std::optional<double> still_s;  ///< time at rest before driving off (default: the scene's)
  double start_speed_mps = 0.0;   ///< > 0: the recording starts when the vehicle first reaches it
};

struct SimWorld {
  SceneKind kind = SceneKind::kCity;
  RouteSpec route;  ///< with the rest time actually used
  int laps = 1;
  double start_time_s = 0.0;  ///< plan time at which the recording starts (0 = at rest)
  std::unique_ptr<WaveField> road;
  std::unique_ptr<Scene> scene;
  std::unique_ptr<Trajectory> trajectory;
};

/// Builds the world for a run of `seconds` (enough laps that the route does not run out).
/// Throws std::invalid_argument when the drive never reaches the start speed.
[[nodiscard]] SimWorld make_world(const WorldOptions& options);
/// The same with one seed for the world and the drive, from rest.
[[nodiscard]] SimWorld make_world(SceneKind kind, std::uint64_t seed, double seconds);

}  // namespace lins::sim
