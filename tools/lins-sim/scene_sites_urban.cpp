// Urban sites: city streets between building blocks, a park, an indoor parking lot.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "tools/lins-sim/random.hpp"
#include "tools/lins-sim/scene_catalog.hpp"
#include "tools/lins-sim/scene_parts.hpp"

namespace lins::sim {
namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

void build_city(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor) {
  SimRng rng(seed, RngStream::kScene);
  const std::uint16_t concrete = scene.add_material({45.F, 0.F});
  const std::uint16_t facade = scene.add_material({30.F, 0.F});
  const std::uint16_t glass = scene.add_material({8.F, 0.F});
  const std::uint16_t paint = scene.add_material({60.F, 0.F});
  const std::uint16_t metal = scene.add_material({70.F, 0.F});
  const std::uint16_t sign = scene.add_material({200.F, 0.F});
  constexpr double kPitch = 40.0;
  constexpr double kHalfStreet = 7.0;
  const GridSpec& g = scene.grid();
  const int i0 = static_cast<int>(std::floor(g.x0 / kPitch));
  const int i1 = static_cast<int>(std::ceil((g.x0 + g.nx * g.cell) / kPitch));
  const int j0 = static_cast<int>(std::floor(g.y0 / kPitch));
  const int j1 = static_cast<int>(std::ceil((g.y0 + g.ny * g.cell) / kPitch));
  for (int i = i0; i < i1; ++i) {
    for (int j = j0; j < j1; ++j) {
      // Block between streets x = i*P, (i+1)*P and y = j*P, (j+1)*P, split into lots.
      const double bx0 = i * kPitch + kHalfStreet + 2.0;  // 2 m sidewalk
      const double by0 = j * kPitch + kHalfStreet + 2.0;
      const double size = kPitch - 2.0 * (kHalfStreet + 2.0);
      const int split = rng.uniform() < 0.5 ? 2 : 1;
      const double lot = size / split;
      for (int a = 0; a < split; ++a) {
        for (int b = 0; b < split; ++b) {
          if (rng.uniform() < 0.08) continue;  // empty lot
          const double inset = rng.uniform(0.0, 1.5);
          const double cx = bx0 + (a + 0.5) * lot;
          const double cy = by0 + (b + 0.5) * lot;
          const double h = rng.uniform(6.0, 35.0);
          const double gz = scene.ground_height(cx, cy);
          const std::uint16_t m = rng.uniform() < 0.5 ? concrete : facade;
          scene.add(
              make_box(cx, cy, 0.5 * lot - inset, 0.5 * lot - inset, gz - 1.0, gz + h, 0.0, m));
        }
      }
    }
  }
  // Street furniture along both sides of every street line.
  for (int i = i0; i < i1; ++i) {
    for (int side = -1; side <= 1; side += 2) {
      for (double t = g.y0 + 5.0; t < g.y0 + g.ny * g.cell - 5.0; t += 6.5) {
        const double near_int = std::fmod(std::abs(t - std::round(t / kPitch) * kPitch), kPitch);
        if (near_int < kHalfStreet + 4.0) continue;
        const double x_car = i * kPitch + side * (kHalfStreet - 1.6);
        const double x_pole = i * kPitch + side * (kHalfStreet + 0.8);
        if (rng.uniform() < 0.45 && clear_of_route(corridor, x_car, t, 3.2)) {
          add_car(scene, x_car, t, 0.5 * kPi + rng.uniform(-0.05, 0.05), paint, glass, rng);
        }
        if (rng.uniform() < 0.25) add_pole(scene, x_pole, t, rng.uniform(5.0, 8.0), metal);
      }
    }
  }
  for (int j = j0; j < j1; ++j) {
    for (int side = -1; side <= 1; side += 2) {
      for (double t = g.x0 + 5.0; t < g.x0 + g.nx * g.cell - 5.0; t += 6.5) {
        const double near_int = std::fmod(std::abs(t - std::round(t / kPitch) * kPitch), kPitch);
        if (near_int < kHalfStreet + 4.0) continue;
        const double y_car = j * kPitch + side * (kHalfStreet - 1.6);
        const double y_pole = j * kPitch + side * (kHalfStreet + 0.8);
        if (rng.uniform() < 0.45 && clear_of_route(corridor, t, y_car, 3.2)) {
          add_car(scene, t, y_car, rng.uniform(-0.05, 0.05), paint, glass, rng);
        }
        if (rng.uniform() < 0.25) {
          add_pole(scene, t, y_pole, rng.uniform(5.0, 8.0), metal);
          if (rng.uniform() < 0.3) {  // a retro-reflective sign on the pole
            const double gz = scene.ground_height(t, y_pole);
            scene.add(make_box(t, y_pole, 0.4, 0.03, gz + 2.2, gz + 2.9, 0.0, sign));
          }
        }
      }
    }
  }
}

void build_park(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor) {
  SimRng rng(seed, RngStream::kScene);
  const std::uint16_t wall = scene.add_material({40.F, 0.F});
  const std::uint16_t bark = scene.add_material({25.F, 0.F});
  const std::uint16_t leaves = scene.add_material({18.F, 0.55F});
  const std::uint16_t paint = scene.add_material({60.F, 0.F});
  const std::uint16_t glass = scene.add_material({8.F, 0.F});
  const std::uint16_t metal = scene.add_material({70.F, 0.F});
  const GridSpec& g = scene.grid();
  const double w = g.nx * g.cell;
  const double h = g.ny * g.cell;
  for (int k = 0; k < 28; ++k) {  // buildings
    const double x = g.x0 + rng.uniform(0.0, w);
    const double y = g.y0 + rng.uniform(0.0, h);
    const double hx = rng.uniform(5.0, 15.0);
    const double hy = rng.uniform(5.0, 15.0);
    if (!clear_of_route(corridor, x, y, std::hypot(hx, hy) + 3.0)) continue;
    const double gz = scene.ground_height(x, y);
    scene.add(
        make_box(x, y, hx, hy, gz - 1.0, gz + rng.uniform(4.0, 18.0), rng.uniform(0.0, kPi), wall));
  }
  for (int k = 0; k < 900; ++k) {  // trees
    const double x = g.x0 + rng.uniform(0.0, w);
    const double y = g.y0 + rng.uniform(0.0, h);
    if (!clear_of_route(corridor, x, y, 4.5)) continue;
    add_tree(scene, x, y, rng.uniform(2.0, 4.5), rng.uniform(1.5, 3.0), bark, leaves,
             rng.uniform(0.12, 0.3));
  }
  for (int k = 0; k < 80; ++k) {  // cars in small clusters (parking spots)
    const double x = g.x0 + rng.uniform(0.0, w);
    const double y = g.y0 + rng.uniform(0.0, h);
    const double yaw = rng.uniform(0.0, kPi);
    for (int c = 0; c < 3; ++c) {
      const double cx = x - std::sin(yaw) * 2.6 * c;
      const double cy = y + std::cos(yaw) * 2.6 * c;
      if (clear_of_route(corridor, cx, cy, 3.5)) add_car(scene, cx, cy, yaw, paint, glass, rng);
    }
  }
  for (int k = 0; k < 60; ++k) {  // lamp posts
    const double x = g.x0 + rng.uniform(0.0, w);
    const double y = g.y0 + rng.uniform(0.0, h);
    if (clear_of_route(corridor, x, y, 3.0)) add_pole(scene, x, y, rng.uniform(4.0, 6.0), metal);
  }
}

void build_parking(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor) {
  SimRng rng(seed, RngStream::kScene);
  const std::uint16_t concrete = scene.add_material({50.F, 0.F});
  const std::uint16_t paint = scene.add_material({60.F, 0.F});
  const std::uint16_t glass = scene.add_material({8.F, 0.F});
  constexpr double kCeiling = 3.2;
  scene.set_ceiling(kCeiling, Material{35.F, 0.F});
  const GridSpec& g = scene.grid();
  const double x0 = g.x0 + 1.0;
  const double y0 = g.y0 + 1.0;
  const double x1 = g.x0 + g.nx * g.cell - 1.0;
  const double y1 = g.y0 + g.ny * g.cell - 1.0;
  const double xm = 0.5 * (x0 + x1);
  const double ym = 0.5 * (y0 + y1);
  scene.add(make_box(xm, y0, 0.5 * (x1 - x0), 0.2, -0.1, kCeiling, 0.0, concrete));
  scene.add(make_box(xm, y1, 0.5 * (x1 - x0), 0.2, -0.1, kCeiling, 0.0, concrete));
  scene.add(make_box(x0, ym, 0.2, 0.5 * (y1 - y0), -0.1, kCeiling, 0.0, concrete));
  scene.add(make_box(x1, ym, 0.2, 0.5 * (y1 - y0), -0.1, kCeiling, 0.0, concrete));
  // Pillars on an 8 m grid offset from the lanes; ceiling beams along x every 8 m.
  for (double x = -12.0; x < x1; x += 8.0) {
    for (double y = -12.0; y < y1; y += 8.0) {
      if (x < x0 + 1.0 || y < y0 + 1.0) continue;
      if (!clear_of_route(corridor, x, y, 2.5)) continue;
      if (rng.uniform() < 0.3) {
        scene.add(make_cylinder(x, y, 0.35, 0.0, kCeiling, concrete));
      } else {
        scene.add(make_box(x, y, 0.3, 0.3, 0.0, kCeiling, 0.0, concrete));
      }
    }
  }
  for (double y = -12.0; y < y1; y += 8.0) {
    if (y > y0)
      scene.add(make_box(xm, y, 0.5 * (x1 - x0), 0.2, kCeiling - 0.5, kCeiling, 0.0, concrete));
  }
  // Cars in bays: 2.6 m wide slots between pillars.
  for (double x = x0 + 2.0; x < x1 - 2.0; x += 2.6) {
    for (double y = -8.0; y < y1; y += 8.0) {
      if (y < y0 + 3.0 || rng.uniform() < 0.35) continue;
      if (clear_of_route(corridor, x, y, 3.0)) {
        add_car(scene, x, y, 0.5 * kPi + rng.uniform(-0.04, 0.04), paint, glass, rng);
      }
    }
  }
}

}  // namespace lins::sim
