// Seeded sites on natural ground: a forest on hills (trunks and undergrowth, no buildings), a
// rural road over long gradients (fences, sparse trees, crop fields) and an off-road track
// (rough ground, trees, bushes, rocks).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "tools/lins-sim/planar_path.hpp"
#include "tools/lins-sim/scene_catalog.hpp"
#include "tools/lins-sim/scene_layouts.hpp"
#include "tools/lins-sim/scene_parts.hpp"

namespace lins::sim {
namespace {

constexpr double kPi = std::numbers::pi;

double grid_area(const GridSpec& g) {
  return g.nx * g.cell * g.ny * g.cell;
}

// Off-road roughness blended into the smooth road surface between `inner` and inner + width m.
void set_rough_ground(Scene& scene, const RouteCorridor& corridor, const WaveField& road,
                      const WaveField& rough, double inner, double width, Material m) {
  scene.set_ground(
      [&](double x, double y) {
        const Eigen::Vector2d p(x, y);
        const double d = corridor.distance(p, inner + width + 1.0);
        return road.value(p) + smoothstep01((d - inner) / width) * rough.value(p);
      },
      m);
}

// A bush or rock: a sphere sunk a little into the ground.
void add_lump(Scene& scene, SimRng& rng, const RouteCorridor& corridor, double r_min, double r_max,
              double clearance, std::uint16_t mat) {
  const Eigen::Vector2d p = random_point(rng, scene.grid());
  const double r = rng.uniform(r_min, r_max);
  if (!clear_of_route(corridor, p.x(), p.y(), clearance + r)) return;
  const double gz = scene.ground_height(p.x(), p.y());
  scene.add(make_sphere(p.x(), p.y(), gz + rng.uniform(0.0, 0.5) * r, r, mat));
}

// A fence along the straight part of a loop leg, `offset` m to one side: posts every 3 m and a
// top rail between them.
void add_fence(Scene& scene, const RouteCorridor& corridor, const Eigen::Vector2d& a,
               const Eigen::Vector2d& b, double offset, std::uint16_t wood) {
  const Eigen::Vector2d dir = (b - a).normalized();
  const Eigen::Vector2d side(-dir.y(), dir.x());
  const double len = (b - a).norm();
  const double yaw = std::atan2(dir.y(), dir.x());
  for (double s = 0.0; s + 3.0 <= len; s += 3.0) {
    const Eigen::Vector2d p = a + s * dir + offset * side;
    const Eigen::Vector2d mid = p + 1.5 * dir;
    if (!clear_of_route(corridor, p.x(), p.y(), std::abs(offset) - 1.0) ||
        !clear_of_route(corridor, mid.x(), mid.y(), std::abs(offset) - 1.0)) {
      continue;
    }
    const double gz = scene.ground_height(p.x(), p.y());
    scene.add(make_cylinder(p.x(), p.y(), 0.06, gz - 0.3, gz + 1.2, wood));
    const double gm = scene.ground_height(mid.x(), mid.y());
    scene.add(make_box(mid.x(), mid.y(), 1.5, 0.03, gm + 0.95, gm + 1.1, yaw, wood));
  }
}

// A crop field: rows of 6 m long, 0.5 m wide, partly transparent segments.
void add_crop_field(Scene& scene, SimRng& rng, const RouteCorridor& corridor, std::uint16_t crop) {
  const Eigen::Vector2d c = random_point(rng, scene.grid());
  const double half_l = rng.uniform(20.0, 55.0);
  const double half_w = rng.uniform(15.0, 40.0);
  const double yaw = rng.uniform(0.0, kPi);
  const double height = rng.uniform(0.5, 2.2);
  const double row = rng.uniform(1.5, 3.0);
  const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d v(-u.y(), u.x());
  for (double b = -half_w; b <= half_w; b += row) {
    for (double a = -half_l; a + 6.0 <= half_l; a += 6.0) {
      const Eigen::Vector2d p = c + (a + 3.0) * u + b * v;
      if (!clear_of_route(corridor, p.x(), p.y(), 10.0)) continue;
      const double gz = scene.ground_height(p.x(), p.y());
      scene.add(make_box(p.x(), p.y(), 3.0, 0.25, gz - 0.6, gz + height, yaw, crop));
    }
  }
}

// Fences (and hedgerow trees behind some) along the straight parts of the loop's legs, on
// either side; they stop where the turns begin (turn_setback + 10 m from each vertex).
void add_roadside_fences(Scene& scene, SimRng& rng, const RouteCorridor& corridor,
                         const RouteSpec& spec, std::uint16_t wood, std::uint16_t bark,
                         std::uint16_t leaves) {
  const std::size_t n = spec.loop.size();
  std::vector<double> setback(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d in = spec.loop[i] - spec.loop[(i + n - 1) % n];
    const Eigen::Vector2d out = spec.loop[(i + 1) % n] - spec.loop[i];
    const double turn =
        std::remainder(std::atan2(out.y(), out.x()) - std::atan2(in.y(), in.x()), 2.0 * kPi);
    setback[i] = turn_setback(turn, spec.turn_radius, 0.3) + 10.0;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = spec.loop[i];
    const Eigen::Vector2d b = spec.loop[(i + 1) % n];
    const Eigen::Vector2d dir = (b - a).normalized();
    const double len = (b - a).norm() - setback[i] - setback[(i + 1) % n];
    if (len < 10.0) continue;
    const Eigen::Vector2d fa = a + setback[i] * dir;
    for (const double side : {-1.0, 1.0}) {
      if (rng.uniform() < 0.4) continue;
      const double offset = side * rng.uniform(5.0, 9.0);
      add_fence(scene, corridor, fa, fa + len * dir, offset, wood);
      if (rng.uniform() < 0.5) continue;
      const Eigen::Vector2d nrm(-dir.y(), dir.x());
      for (double s = rng.uniform(0.0, 20.0); s < len; s += rng.uniform(15.0, 40.0)) {
        const Eigen::Vector2d p = fa + s * dir + (offset + side * 2.5) * nrm;
        if (!clear_of_route(corridor, p.x(), p.y(), 6.0)) continue;
        add_tree(scene, p.x(), p.y(), rng.uniform(3.0, 7.0), rng.uniform(2.0, 4.0), bark, leaves,
                 rng.uniform(0.2, 0.5));
      }
    }
  }
}

}  // namespace

void build_hillforest(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor,
                      const WaveField& road) {
  SimRng rng = layout_rng(SceneKind::kHillForest, seed, LayoutPart::kObjects);
  // Off the road the forest floor is a little rougher (slope <= 0.75 deg more).
  const WaveField rough = WaveField::random(rng, 4, 0.02, 10.0, 20.0);
  set_rough_ground(scene, corridor, road, rough, 4.0, 8.0, Material{20.F, 0.F});
  const std::uint16_t bark = scene.add_material({22.F, 0.F});
  const std::uint16_t bark_light = scene.add_material({35.F, 0.F});
  const std::uint16_t leaves = scene.add_material({15.F, 0.6F});
  const std::uint16_t brush = scene.add_material({18.F, 0.65F});
  const std::uint16_t wood = scene.add_material({28.F, 0.F});
  const GridSpec& g = scene.grid();
  const double area = grid_area(g);
  const int trees = static_cast<int>(area / rng.uniform(25.0, 40.0));
  for (int k = 0; k < trees; ++k) {
    const Eigen::Vector2d p = random_point(rng, g);
    if (!clear_of_route(corridor, p.x(), p.y(), rng.uniform(4.5, 7.0))) continue;
    const double gz = scene.ground_height(p.x(), p.y());
    const double height = rng.uniform(10.0, 24.0);
    scene.add(make_cylinder(p.x(), p.y(), rng.uniform(0.12, 0.45), gz - 0.3, gz + height,
                            rng.uniform() < 0.5 ? bark : bark_light));
    if (rng.uniform() < 0.5) {
      const double crown = rng.uniform(1.5, 3.5);
      scene.add(make_sphere(p.x(), p.y(), gz + height - 0.5 * crown, crown, leaves));
    }
  }
  const int bushes = static_cast<int>(area / rng.uniform(70.0, 110.0));
  for (int k = 0; k < bushes; ++k) add_lump(scene, rng, corridor, 0.4, 1.3, 3.0, brush);
  const int logs = static_cast<int>(area / 2500.0);
  for (int k = 0; k < logs; ++k) {  // fallen trunks
    const Eigen::Vector2d p = random_point(rng, g);
    if (!clear_of_route(corridor, p.x(), p.y(), 9.0)) continue;
    const double gz = scene.ground_height(p.x(), p.y());
    scene.add(make_box(p.x(), p.y(), rng.uniform(1.5, 4.0), 0.2, gz - 0.1, gz + 0.35,
                       rng.uniform(0.0, kPi), wood));
  }
}

void build_rural(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor) {
  const RouteSpec spec = route_spec(SceneKind::kRural, seed);
  SimRng rng = layout_rng(SceneKind::kRural, seed, LayoutPart::kObjects);
  const std::uint16_t wood = scene.add_material({30.F, 0.F});
  const std::uint16_t bark = scene.add_material({25.F, 0.F});
  const std::uint16_t leaves = scene.add_material({18.F, 0.55F});
  const std::uint16_t crop = scene.add_material({22.F, 0.5F});
  const std::uint16_t hay = scene.add_material({45.F, 0.F});
  const std::uint16_t barn = scene.add_material({35.F, 0.F});
  add_roadside_fences(scene, rng, corridor, spec, wood, bark, leaves);
  const GridSpec& g = scene.grid();
  const int trees = 60 + static_cast<int>(rng.below(60));
  for (int k = 0; k < trees; ++k) {
    const Eigen::Vector2d p = random_point(rng, g);
    if (!clear_of_route(corridor, p.x(), p.y(), 10.0)) continue;
    add_tree(scene, p.x(), p.y(), rng.uniform(3.0, 8.0), rng.uniform(2.0, 4.5), bark, leaves,
             rng.uniform(0.2, 0.6));
  }
  const int fields = 6 + static_cast<int>(rng.below(7));
  for (int k = 0; k < fields; ++k) add_crop_field(scene, rng, corridor, crop);
  const int bales = 10 + static_cast<int>(rng.below(30));
  for (int k = 0; k < bales; ++k) {
    const Eigen::Vector2d p = random_point(rng, g);
    if (!clear_of_route(corridor, p.x(), p.y(), 12.0)) continue;
    const double gz = scene.ground_height(p.x(), p.y());
    scene.add(make_cylinder(p.x(), p.y(), 0.75, gz - 0.2, gz + 1.2, hay));
  }
  const int barns = static_cast<int>(rng.below(4));
  for (int k = 0; k < barns; ++k) {
    const Eigen::Vector2d p = random_point(rng, g);
    const double hx = rng.uniform(5.0, 12.0);
    const double hy = rng.uniform(4.0, 8.0);
    if (!clear_of_route(corridor, p.x(), p.y(), 30.0 + std::hypot(hx, hy))) continue;
    const double gz = scene.ground_height(p.x(), p.y());
    scene.add(make_box(p.x(), p.y(), hx, hy, gz - 2.0, gz + rng.uniform(5.0, 9.0),
                       rng.uniform(0.0, kPi), barn));
  }
}

void build_offroad(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor,
                   const WaveField& road) {
  SimRng rng = layout_rng(SceneKind::kOffRoad, seed, LayoutPart::kObjects);
  const WaveField rough = WaveField::random(rng, 6, 0.35, 4.0, 14.0);
  set_rough_ground(scene, corridor, road, rough, 3.0, 5.0, Material{16.F, 0.F});
  const std::uint16_t bark = scene.add_material({25.F, 0.F});
  const std::uint16_t leaves = scene.add_material({15.F, 0.6F});
  const std::uint16_t brush = scene.add_material({18.F, 0.5F});
  const std::uint16_t rock = scene.add_material({40.F, 0.F});
  const GridSpec& g = scene.grid();
  const double area = grid_area(g);
  const int trees = static_cast<int>(area / rng.uniform(90.0, 160.0));
  for (int k = 0; k < trees; ++k) {
    const Eigen::Vector2d p = random_point(rng, g);
    if (!clear_of_route(corridor, p.x(), p.y(), rng.uniform(5.0, 7.0))) continue;
    add_tree(scene, p.x(), p.y(), rng.uniform(2.5, 8.0), rng.uniform(1.5, 3.5), bark, leaves,
             rng.uniform(0.12, 0.4));
  }
  const int bushes = static_cast<int>(area / rng.uniform(50.0, 90.0));
  for (int k = 0; k < bushes; ++k) add_lump(scene, rng, corridor, 0.4, 1.5, 2.5, brush);
  const int rocks = static_cast<int>(area / rng.uniform(250.0, 400.0));
  for (int k = 0; k < rocks; ++k) add_lump(scene, rng, corridor, 0.3, 1.2, 3.0, rock);
}

}  // namespace lins::sim
