#include "tools/lins-sim/scene_parts.hpp"

#include <algorithm>
#include <cmath>

namespace lins::sim {

bool clear_of_route(const RouteCorridor& c, double x, double y, double clearance) {
  return c.distance(Eigen::Vector2d(x, y), clearance + 1.0) > clearance;
}

Eigen::Vector2d random_point(SimRng& rng, const GridSpec& g) {
  return {g.x0 + rng.uniform(0.0, g.nx * g.cell), g.y0 + rng.uniform(0.0, g.ny * g.cell)};
}

double smoothstep01(double x) noexcept {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

void add_car(Scene& scene, double x, double y, double yaw, std::uint16_t body, std::uint16_t glass,
             SimRng& rng) {
  const double ground = scene.ground_height(x, y);
  const double length = rng.uniform(3.9, 4.9);
  const double width = rng.uniform(1.7, 1.95);
  scene.add(make_box(x, y, 0.5 * length, 0.5 * width, ground + 0.25, ground + 0.95, yaw, body));
  scene.add(make_box(x - 0.1 * length * std::cos(yaw), y - 0.1 * length * std::sin(yaw),
                     0.28 * length, 0.45 * width, ground + 0.95, ground + rng.uniform(1.4, 1.6),
                     yaw, glass));
}

void add_pole(Scene& scene, double x, double y, double height, std::uint16_t mat) {
  const double g = scene.ground_height(x, y);
  scene.add(make_cylinder(x, y, 0.12, g, g + height, mat));
}

void add_tree(Scene& scene, double x, double y, double trunk_h, double crown_r, std::uint16_t bark,
              std::uint16_t leaves, double trunk_r) {
  const double g = scene.ground_height(x, y);
  scene.add(make_cylinder(x, y, trunk_r, g - 0.2, g + trunk_h, bark));
  scene.add(make_sphere(x, y, g + trunk_h + 0.7 * crown_r, crown_r, leaves));
}

}  // namespace lins::sim
