// Open sites: a port (wide open, sparse containers, few edges) and a forest road (tree trunks
// on uneven ground).
#include <algorithm>
#include <array>
#include <cmath>

#include "tools/lins-sim/random.hpp"
#include "tools/lins-sim/scene_catalog.hpp"
#include "tools/lins-sim/scene_parts.hpp"

namespace lins::sim {

void build_port(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor) {
  SimRng rng(seed, RngStream::kScene);
  std::array<std::uint16_t, 3> steel{scene.add_material({55.F, 0.F}),
                                     scene.add_material({35.F, 0.F}),
                                     scene.add_material({70.F, 0.F})};
  const std::uint16_t metal = scene.add_material({65.F, 0.F});
  const GridSpec& g = scene.grid();
  const double w = g.nx * g.cell;
  const double h = g.ny * g.cell;
  constexpr double kLen = 12.19;
  constexpr double kWid = 2.44;
  constexpr double kHgt = 2.59;
  // Sparse container stacks in short rows, all axis-aligned (port yards are).
  for (int k = 0; k < 45; ++k) {
    const double x = g.x0 + rng.uniform(0.0, w);
    const double y = g.y0 + rng.uniform(0.0, h);
    const bool along_x = rng.uniform() < 0.7;
    const int row = 1 + static_cast<int>(rng.below(4));
    for (int c = 0; c < row; ++c) {
      const double cx = along_x ? x : x + c * (kWid + 0.3);
      const double cy = along_x ? y + c * (kWid + 0.3) : y;
      if (!clear_of_route(corridor, cx, cy, 12.0)) continue;
      const double gz = scene.ground_height(cx, cy);
      const int tiers = 1 + static_cast<int>(rng.below(3));
      for (int t = 0; t < tiers; ++t) {
        scene.add(make_box(cx, cy, along_x ? 0.5 * kLen : 0.5 * kWid,
                           along_x ? 0.5 * kWid : 0.5 * kLen, gz + t * kHgt, gz + (t + 1) * kHgt,
                           0.0, steel[rng.below(3)]));
      }
    }
  }
  // A few light masts and crane legs.
  for (int k = 0; k < 14; ++k) {
    const double x = g.x0 + rng.uniform(0.0, w);
    const double y = g.y0 + rng.uniform(0.0, h);
    if (!clear_of_route(corridor, x, y, 8.0)) continue;
    const double gz = scene.ground_height(x, y);
    scene.add(make_cylinder(x, y, 0.3, gz, gz + 25.0, metal));
  }
  for (int k = 0; k < 3; ++k) {
    const double x = g.x0 + rng.uniform(0.2 * w, 0.8 * w);
    const double y = g.y0 + rng.uniform(0.0, h);
    for (const double dy : {0.0, 18.0}) {
      if (!clear_of_route(corridor, x, y + dy, 10.0)) continue;
      const double gz = scene.ground_height(x, y + dy);
      scene.add(make_box(x, y + dy, 1.0, 1.0, gz, gz + 30.0, 0.0, metal));
    }
  }
}

void build_forest(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor,
                  const WaveField& road) {
  SimRng rng(seed, RngStream::kScene);
  // Uneven terrain off the road, blended into the smooth road surface within a few metres.
  const WaveField rough = WaveField::random(rng, 6, 0.8, 6.0, 18.0);
  scene.set_ground(
      [&](double x, double y) {
        const Eigen::Vector2d p(x, y);
        const double d = corridor.distance(p, 12.0);
        return road.value(p) + smoothstep01((d - 4.0) / 6.0) * rough.value(p);
      },
      Material{20.F, 0.F});
  const std::uint16_t bark = scene.add_material({22.F, 0.F});
  const std::uint16_t bark_light = scene.add_material({35.F, 0.F});
  const std::uint16_t leaves = scene.add_material({15.F, 0.6F});
  const GridSpec& g = scene.grid();
  const double area = g.nx * g.cell * g.ny * g.cell;
  const int trees = static_cast<int>(area / 28.0);
  for (int k = 0; k < trees; ++k) {
    const double x = g.x0 + rng.uniform(0.0, g.nx * g.cell);
    const double y = g.y0 + rng.uniform(0.0, g.ny * g.cell);
    const double clearance = rng.uniform(4.5, 7.0);
    if (!clear_of_route(corridor, x, y, clearance)) continue;
    const double gz = scene.ground_height(x, y);
    const double height = rng.uniform(8.0, 20.0);
    const double radius = rng.uniform(0.12, 0.4);
    scene.add(make_cylinder(x, y, radius, gz - 0.3, gz + height,
                            rng.uniform() < 0.5 ? bark : bark_light));
    if (rng.uniform() < 0.6) {
      const double crown = rng.uniform(1.5, 3.5);
      scene.add(make_sphere(x, y, gz + height - 0.5 * crown, crown, leaves));
    }
  }
}

}  // namespace lins::sim
