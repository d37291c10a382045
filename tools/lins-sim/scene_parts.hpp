// Pieces the site generators share: keeping objects off the route, and the common objects
// (parked car, pole, tree) placed on the scene's ground.
#pragma once

#include <cstdint>

#include "tools/lins-sim/random.hpp"
#include "tools/lins-sim/scene_catalog.hpp"

namespace lins::sim {

/// True when (x, y) is more than `clearance` m from the route.
[[nodiscard]] bool clear_of_route(const RouteCorridor& c, double x, double y, double clearance);

/// A uniformly random point over the scene's grid.
[[nodiscard]] Eigen::Vector2d random_point(SimRng& rng, const GridSpec& g);

/// 3x^2 - 2x^3 on [0, 1], clamped outside.
[[nodiscard]] double smoothstep01(double x) noexcept;

/// A parked car: body box plus a narrower cabin on top (size drawn from rng).
void add_car(Scene& scene, double x, double y, double yaw, std::uint16_t body, std::uint16_t glass,
             SimRng& rng);
/// A 0.12 m pole of `height` on the ground.
void add_pole(Scene& scene, double x, double y, double height, std::uint16_t mat);
/// A tree: trunk cylinder and a partly transparent crown.
void add_tree(Scene& scene, double x, double y, double trunk_h, double crown_r, std::uint16_t bark,
              std::uint16_t leaves, double trunk_r);

}  // namespace lins::sim
