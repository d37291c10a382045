// Seeded layouts of the scene classes added for the accuracy bench (yard, hillforest, tunnel,
// carpark, rural, offroad): every seed gives a different route (a random loop or a randomised
// rectangle), road elevation, driving style and, off-road, body vibration. The five original
// sites keep their fixed routes (scene_catalog.cpp).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "tools/lins-sim/random.hpp"
#include "tools/lins-sim/scene_catalog.hpp"

namespace lins::sim {

/// What a layout random stream is used for (each its own stream, so adding objects to a scene
/// never moves its route).
enum class LayoutPart : std::uint64_t { kRoute = 1, kRoad = 2, kObjects = 3, kVibration = 4 };

[[nodiscard]] SimRng layout_rng(SceneKind kind, std::uint64_t seed, LayoutPart part);

/// A star-shaped random loop: `vertices` points at increasing angles around a centre.
struct LoopShape {
  int vertices_min = 6;
  int vertices_max = 8;
  double radius_min = 60.0;  ///< m from the centre
  double radius_max = 120.0;
  double max_turn = 1.9;         ///< rad, largest turn at a vertex
  double min_straight = 10.0;    ///< m of straight road between two turns
  double min_separation = 30.0;  ///< m between legs that do not share a vertex
};

/// Loop vertices with the first leg along +x from the origin, valid for `turn_radius` and the
/// route start at `start_fraction` of the first leg (every leg has room for its turns).
[[nodiscard]] std::vector<Eigen::Vector2d> random_loop(SimRng& rng, const LoopShape& shape,
                                                       double turn_radius, double start_fraction);

/// The tunnel scene: the first leg runs through a straight tunnel along +x (centre line y = 0),
/// the loop returns on an open road at y ~ return_offset.
struct TunnelLayout {
  double leg_length = 0.0;     ///< m, first leg (0,0) -> (leg_length, 0)
  double return_offset = 0.0;  ///< m, y of the return road
  double entry_x = 0.0;        ///< m, portal the route enters
  double exit_x = 0.0;         ///< m, portal it leaves by
  double half_width = 0.0;     ///< m, wall face to centre line
  double roof_height = 0.0;    ///< m, road to the roof's underside
  double turn_radius = 0.0;
  double start_fraction = 0.1;
  double corner_shift_a = 0.0, corner_shift_b = 0.0;  ///< m, x shifts of the return leg's ends
};
[[nodiscard]] TunnelLayout tunnel_layout(std::uint64_t seed);

/// The carpark scene: a split-level multi-storey car park. Levels follow one another along +x
/// (level i floor at i * storey), joined by ramps; the route is a rectangle whose leg along y = 0
/// climbs every ramp and whose leg along y = width comes back down. Decks (ceiling slabs) are
/// scene geometry above each level but the top one, which is an open roof deck.
struct CarparkLayout {
  double storey = 0.0;              ///< m between level floors
  double clearance = 0.0;           ///< m, floor to the deck's underside
  double ramp_length = 0.0;         ///< m along x
  std::vector<double> ramp_starts;  ///< m, x where each ramp begins
  double length = 0.0;              ///< m, the first leg (0,0) -> (length, 0)
  double width = 0.0;               ///< m between the two lanes
  double turn_radius = 0.0;
  double start_fraction = 0.1;
  [[nodiscard]] int levels() const noexcept { return static_cast<int>(ramp_starts.size()) + 1; }
  /// The floor as a road field: one smooth step of `storey` per ramp.
  [[nodiscard]] WaveField floor_field() const;
  /// True when x is on a flat level at least `margin` m from any ramp.
  [[nodiscard]] bool on_level(double x, double margin) const noexcept;
};
[[nodiscard]] CarparkLayout carpark_layout(std::uint64_t seed);

/// True for the six seeded classes above.
[[nodiscard]] bool is_layout_scene(SceneKind kind) noexcept;
/// Route, road and body of a seeded class.
[[nodiscard]] RouteSpec layout_route_spec(SceneKind kind, std::uint64_t seed);
[[nodiscard]] WaveField layout_road_field(SceneKind kind, std::uint64_t seed);
/// 30..100 Hz body vibration (off-road; empty for the other classes).
[[nodiscard]] BodyVibration layout_vibration(SceneKind kind, std::uint64_t seed);

}  // namespace lins::sim
