// Built seeded sites: an open yard (long straights far from sparse containers and cranes) and a
// tunnel (smooth walls along the route's axis). The car park is in scene_sites_carpark.cpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "tools/lins-sim/scene_catalog.hpp"
#include "tools/lins-sim/scene_layouts.hpp"
#include "tools/lins-sim/scene_parts.hpp"

namespace lins::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// A block of container stacks (rows x columns, 1..4 tiers) if all of it is `clearance` clear.
void add_container_block(Scene& scene, SimRng& rng, const RouteCorridor& corridor,
                         const std::array<std::uint16_t, 3>& steel, double clearance) {
  constexpr double kLen = 12.19;
  constexpr double kWid = 2.44;
  constexpr double kHgt = 2.59;
  const Eigen::Vector2d p = random_point(rng, scene.grid());
  const double yaw = rng.uniform() < 0.5 ? 0.0 : 0.5 * kPi;
  const int rows = 1 + static_cast<int>(rng.below(4));
  const int cols = 1 + static_cast<int>(rng.below(3));
  const Eigen::Vector2d along(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d across(-along.y(), along.x());
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const Eigen::Vector2d q = p + c * (kLen + 0.5) * along + r * (kWid + 0.3) * across;
      const int tiers = 1 + static_cast<int>(rng.below(4));
      if (!clear_of_route(corridor, q.x(), q.y(), clearance + 0.5 * kLen)) continue;
      const double gz = scene.ground_height(q.x(), q.y());
      for (int t = 0; t < tiers; ++t) {
        scene.add(make_box(q.x(), q.y(), 0.5 * kLen, 0.5 * kWid, gz + t * kHgt, gz + (t + 1) * kHgt,
                           yaw, steel[rng.below(3)]));
      }
    }
  }
}

// A rail-mounted gantry crane: four legs and two girders 25..30 m up.
void add_gantry_crane(Scene& scene, SimRng& rng, const RouteCorridor& corridor, std::uint16_t metal,
                      double clearance) {
  const Eigen::Vector2d p = random_point(rng, scene.grid());
  const double span = rng.uniform(20.0, 30.0);
  const double base = rng.uniform(12.0, 16.0);
  const double yaw = rng.uniform(0.0, kPi);
  const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d v(-u.y(), u.x());
  const std::array<Eigen::Vector2d, 4> legs{p, p + span * v, p + base * u, p + base * u + span * v};
  for (const auto& q : legs) {
    if (!clear_of_route(corridor, q.x(), q.y(), clearance)) return;
  }
  const double gz = scene.ground_height(p.x(), p.y());
  const double top = gz + rng.uniform(25.0, 30.0);
  for (const auto& q : legs) scene.add(make_box(q.x(), q.y(), 0.6, 0.6, gz - 0.5, top, yaw, metal));
  for (const double b : {0.0, base}) {
    const Eigen::Vector2d c = p + b * u + 0.5 * span * v;
    scene.add(make_box(c.x(), c.y(), 0.8, 0.5 * span + 6.0, top, top + 2.0, yaw, metal));
  }
}

}  // namespace

void build_yard(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor) {
  SimRng rng = layout_rng(SceneKind::kYard, seed, LayoutPart::kObjects);
  const std::array<std::uint16_t, 3> steel{scene.add_material({55.F, 0.F}),
                                           scene.add_material({35.F, 0.F}),
                                           scene.add_material({70.F, 0.F})};
  const std::uint16_t metal = scene.add_material({65.F, 0.F});
  // Everything stands well off the route: along a straight the lidar sees pavement within
  // 30 m and only a few distant surfaces that face the direction of travel.
  const int blocks = 22 + static_cast<int>(rng.below(18));
  for (int k = 0; k < blocks; ++k) {
    add_container_block(scene, rng, corridor, steel, rng.uniform(35.0, 70.0));
  }
  const int cranes = 2 + static_cast<int>(rng.below(3));
  for (int k = 0; k < cranes; ++k) add_gantry_crane(scene, rng, corridor, metal, 40.0);
  const int masts = 8 + static_cast<int>(rng.below(9));
  for (int k = 0; k < masts; ++k) {
    const Eigen::Vector2d p = random_point(rng, scene.grid());
    if (!clear_of_route(corridor, p.x(), p.y(), rng.uniform(32.0, 70.0))) continue;
    const double gz = scene.ground_height(p.x(), p.y());
    scene.add(make_cylinder(p.x(), p.y(), 0.35, gz, gz + rng.uniform(20.0, 30.0), metal));
  }
}

namespace {

// The tube: smooth side walls, walkways and a flat roof (every surface parallel to the axis),
// and portal head walls round both openings. Returns the half-width of its footprint.
double add_tunnel_tube(Scene& scene, SimRng& rng, const TunnelLayout& t) {
  const std::uint16_t wall = scene.add_material({40.F, 0.F});
  const std::uint16_t roof = scene.add_material({30.F, 0.F});
  const std::uint16_t kerb = scene.add_material({50.F, 0.F});
  double road_max = -1e9;
  for (double x = t.entry_x; x <= t.exit_x; x += 2.0) {
    road_max = std::max(road_max, scene.ground_height(x, 0.0));
  }
  constexpr double kWall = 0.8;
  const double roof_z = road_max + t.roof_height;
  const double cx = 0.5 * (t.entry_x + t.exit_x);
  const double half_len = 0.5 * (t.exit_x - t.entry_x);
  const double outer = t.half_width + kWall;
  for (const double side : {-1.0, 1.0}) {
    scene.add(make_box(cx, side * (t.half_width + 0.5 * kWall), half_len, 0.5 * kWall, -2.0,
                       roof_z + 1.0, 0.0, wall));
    scene.add(
        make_box(cx, side * (t.half_width - 0.5), half_len, 0.5, -2.0, road_max + 0.25, 0.0, kerb));
  }
  scene.add(make_box(cx, 0.0, half_len, outer, roof_z, roof_z + 1.0, 0.0, roof));
  const double head_half = rng.uniform(10.0, 20.0);
  const double head_top = roof_z + rng.uniform(3.0, 6.0);
  for (const double x : {t.entry_x - 0.5, t.exit_x + 0.5}) {
    for (const double side : {-1.0, 1.0}) {
      scene.add(make_box(x, side * (outer + 0.5 * head_half), 0.5, 0.5 * head_half, -2.0, head_top,
                         0.0, wall));
    }
    scene.add(make_box(x, 0.0, 0.5, outer, roof_z, head_top, 0.0, wall));
  }
  return outer + head_half;
}

}  // namespace

void build_tunnel(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor) {
  const TunnelLayout t = tunnel_layout(seed);
  SimRng rng = layout_rng(SceneKind::kTunnel, seed, LayoutPart::kObjects);
  const double tube_half = add_tunnel_tube(scene, rng, t);
  const std::uint16_t facade = scene.add_material({35.F, 0.F});
  const std::uint16_t bark = scene.add_material({25.F, 0.F});
  const std::uint16_t leaves = scene.add_material({18.F, 0.55F});
  const std::uint16_t metal = scene.add_material({70.F, 0.F});
  // Open country on the rest of the loop: buildings, trees and poles, none over the tunnel.
  auto off_tunnel = [&](const Eigen::Vector2d& p, double r) {
    return p.x() < t.entry_x - 2.0 - r || p.x() > t.exit_x + 2.0 + r ||
           std::abs(p.y()) > tube_half + 2.0 + r;
  };
  for (int k = 0; k < 40; ++k) {
    const Eigen::Vector2d p = random_point(rng, scene.grid());
    const double hx = rng.uniform(4.0, 12.0);
    const double hy = rng.uniform(4.0, 12.0);
    const double r = std::hypot(hx, hy);
    if (!off_tunnel(p, r) || !clear_of_route(corridor, p.x(), p.y(), r + 5.0)) continue;
    const double gz = scene.ground_height(p.x(), p.y());
    scene.add(make_box(p.x(), p.y(), hx, hy, gz - 1.0, gz + rng.uniform(4.0, 15.0),
                       rng.uniform(0.0, kPi), facade));
  }
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector2d p = random_point(rng, scene.grid());
    if (!off_tunnel(p, 3.0) || !clear_of_route(corridor, p.x(), p.y(), 5.0)) continue;
    add_tree(scene, p.x(), p.y(), rng.uniform(2.0, 5.0), rng.uniform(1.5, 3.0), bark, leaves,
             rng.uniform(0.12, 0.3));
  }
  for (int k = 0; k < 60; ++k) {
    const Eigen::Vector2d p = random_point(rng, scene.grid());
    if (!off_tunnel(p, 0.2) || !clear_of_route(corridor, p.x(), p.y(), 3.5)) continue;
    add_pole(scene, p.x(), p.y(), rng.uniform(5.0, 8.0), metal);
  }
}

}  // namespace lins::sim
