// The test sites: five mirroring the LINS paper's (city streets, an open port, a park, a forest
// road and an indoor parking lot) with fixed routes, and six classes for the accuracy bench
// (open yard, hilly forest, tunnel, multi-storey car park, rural road, off-road track) whose
// route, road and objects all change with the seed (scene_layouts.hpp). Each has a closed
// driving loop, a driving style, a road elevation field, and a generator that places objects
// from the seed around the route.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "tools/lins-sim/planar_path.hpp"
#include "tools/lins-sim/scene.hpp"
#include "tools/lins-sim/speed_profile.hpp"
#include "tools/lins-sim/trajectory.hpp"
#include "tools/lins-sim/wave_field.hpp"

namespace lins::sim {

enum class SceneKind : std::uint8_t {
  kCity,
  kPort,
  kPark,
  kForest,
  kParking,
  kYard,
  kHillForest,
  kTunnel,
  kCarPark,
  kRural,
  kOffRoad,
};

/// Every scene kind, in the order above.
[[nodiscard]] std::span<const SceneKind> all_scene_kinds() noexcept;
/// Parses a scene name (scene_kind_name of one of all_scene_kinds()); throws
/// std::invalid_argument naming the valid ones.
[[nodiscard]] SceneKind parse_scene_kind(const std::string& name);
[[nodiscard]] std::string scene_kind_name(SceneKind kind);

struct RouteSpec {
  std::vector<Eigen::Vector2d> loop;  ///< closed loop; the first leg points along +x
  double start_fraction = 0.4;        ///< start this far along the first leg
  double turn_radius = 10.0;          ///< m
  DrivingStyle style;
};

/// The route (the seed only matters for the seeded classes, kYard onwards).
[[nodiscard]] RouteSpec route_spec(SceneKind kind, std::uint64_t seed);

/// Waypoints that start at rest on the first leg and drive `laps` full laps back to the start.
[[nodiscard]] std::vector<Eigen::Vector2d> route_waypoints(const RouteSpec& spec, int laps);
/// Length of one lap, m.
[[nodiscard]] double loop_length(const RouteSpec& spec);

/// Road elevation of a scene (the ground under the route and the surface the vehicle follows).
[[nodiscard]] WaveField road_field(SceneKind kind, std::uint64_t seed);
/// Suspension heave / roll / pitch of a scene.
[[nodiscard]] VehicleBody vehicle_body(SceneKind kind, std::uint64_t seed);

/// Distance from points to the route (for keeping objects off the road).
class RouteCorridor {
 public:
  explicit RouteCorridor(const std::vector<Eigen::Vector2d>& samples, double cell = 5.0);
  /// Distance to the nearest route sample, capped at `cap` (searches cells within cap).
  [[nodiscard]] double distance(const Eigen::Vector2d& p, double cap) const;
  [[nodiscard]] Eigen::Vector4d bounds() const noexcept { return bounds_; }

 private:
  double cell_;
  Eigen::Vector4d bounds_;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<Eigen::Vector2d>> cells_;
};

/// Builds the scene geometry around the route.
[[nodiscard]] Scene build_scene(SceneKind kind, std::uint64_t seed, const PlanarPath& path,
                                const WaveField& road);

// Per-site generators (scene_sites_*.cpp).
void build_city(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor);
void build_park(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor);
void build_parking(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor);
void build_port(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor);
void build_forest(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor,
                  const WaveField& road);
void build_yard(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor);
void build_tunnel(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor);
void build_carpark(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor);
void build_hillforest(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor,
                      const WaveField& road);
void build_rural(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor);
void build_offroad(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor,
                   const WaveField& road);

}  // namespace lins::sim
