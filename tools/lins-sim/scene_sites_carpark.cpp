// The carpark site: a split-level multi-storey car park (scene_layouts.hpp, CarparkLayout).
// Levels follow one another along x joined by ramps; decks over every level but the open roof
// deck, stepped decks over the ramps, walls round it, pillars, beams and cars in bays.
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

#include "tools/lins-sim/scene_catalog.hpp"
#include "tools/lins-sim/scene_layouts.hpp"
#include "tools/lins-sim/scene_parts.hpp"

namespace lins::sim {
namespace {

constexpr double kSlab = 0.3;   // deck thickness, m
constexpr double kStep = 2.0;   // deck steps over a ramp, m
constexpr double kPitch = 7.8;  // pillar spacing: three 2.6 m bays

struct Carpark {
  CarparkLayout c;
  WaveField floor;
  double x0, x1, y0, y1;  ///< outer walls

  explicit Carpark(std::uint64_t seed)
      : c(carpark_layout(seed)),
        floor(c.floor_field()),
        x0(-9.0),
        x1(c.length + 9.0),
        y0(-8.5),
        y1(c.width + 8.5) {}
  [[nodiscard]] double floor_at(double x) const { return floor.value(Eigen::Vector2d(x, 0.0)); }
  [[nodiscard]] double xm() const { return 0.5 * (x0 + x1); }
  [[nodiscard]] double ym() const { return 0.5 * (y0 + y1); }
  [[nodiscard]] double top_z() const { return (c.levels() - 1) * c.storey; }
  /// Underside of the deck over x; none over the open roof deck.
  [[nodiscard]] std::optional<double> ceiling_at(double x) const {
    for (const double r : c.ramp_starts) {
      if (x >= r && x < r + c.ramp_length) {
        const double step_end = r + kStep * (std::floor((x - r) / kStep) + 1.0);
        return floor_at(std::min(step_end, r + c.ramp_length)) + c.clearance;
      }
    }
    if (x >= c.ramp_starts.back() + c.ramp_length) return std::nullopt;
    return floor_at(x) + c.clearance;
  }
};

// Ground, outer walls (with a 1.1 m parapet round the roof deck) and the decks.
void add_shell(Scene& scene, const Carpark& p, std::uint16_t concrete, std::uint16_t deck) {
  // Inside, the ground is the floor the route drives on; outside the walls (beyond a grid cell,
  // so the bilinear ground inside stays flat) the street at z = 0, seen from the roof deck.
  scene.set_ground(
      [&](double x, double y) {
        const double out = 1.25;
        const bool inside = x > p.x0 - out && x < p.x1 + out && y > p.y0 - out && y < p.y1 + out;
        return inside ? p.floor_at(x) : 0.0;
      },
      Material{12.F, 0.F});
  const double half_x = 0.5 * (p.x1 - p.x0);
  const double half_y = 0.5 * (p.y1 - p.y0);
  for (const double y : {p.y0, p.y1}) {
    scene.add(make_box(p.xm(), y, half_x, 0.2, -1.0, p.top_z() + 1.1, 0.0, concrete));
  }
  for (const double x : {p.x0, p.x1}) {
    scene.add(make_box(x, p.ym(), 0.2, half_y, -1.0, p.top_z() + 1.1, 0.0, concrete));
  }
  double level_start = p.x0;
  for (int i = 0; i + 1 < p.c.levels(); ++i) {
    const double r = p.c.ramp_starts[static_cast<std::size_t>(i)];
    const double z = i * p.c.storey + p.c.clearance;
    scene.add(make_box(0.5 * (level_start + r), p.ym(), 0.5 * (r - level_start), half_y, z,
                       z + kSlab, 0.0, deck));
    level_start = r + p.c.ramp_length;
  }
  for (const double r : p.c.ramp_starts) {
    for (double x = r; x < r + p.c.ramp_length - 1e-9; x += kStep) {
      const double x_end = std::min(x + kStep, r + p.c.ramp_length);
      const double z = *p.ceiling_at(x);
      scene.add(
          make_box(0.5 * (x + x_end), p.ym(), 0.5 * (x_end - x), half_y, z, z + kSlab, 0.0, deck));
    }
  }
}

}  // namespace

void build_carpark(Scene& scene, std::uint64_t seed, const RouteCorridor& corridor) {
  const Carpark p(seed);
  SimRng rng = layout_rng(SceneKind::kCarPark, seed, LayoutPart::kObjects);
  const std::uint16_t concrete = scene.add_material({50.F, 0.F});
  const std::uint16_t deck = scene.add_material({35.F, 0.F});
  const std::uint16_t paint = scene.add_material({60.F, 0.F});
  const std::uint16_t glass = scene.add_material({8.F, 0.F});
  const std::uint16_t metal = scene.add_material({70.F, 0.F});
  add_shell(scene, p, concrete, deck);
  // Pillars in three rows (beside each lane and between the inner bays) every 7.8 m, beams
  // under the decks along them, lamp posts on the roof deck; cars in the bays on flat levels.
  const double width = p.c.width;
  const std::array<double, 3> pillar_rows{-3.1, 0.5 * width, width + 3.1};
  const std::array<double, 4> bay_rows{-5.4, 5.2, width - 5.2, width + 5.4};
  for (double px = p.x0 + rng.uniform(3.0, 6.0); px < p.x1 - 2.0; px += kPitch) {
    const std::optional<double> ceiling = p.ceiling_at(px);
    if (ceiling) {
      for (const double py : pillar_rows) {
        if (!clear_of_route(corridor, px, py, 1.8)) continue;
        scene.add(make_box(px, py, 0.3, 0.3, p.floor_at(px) - 0.1, *ceiling, 0.0, concrete));
      }
      if (p.c.on_level(px, 0.5)) {
        scene.add(make_box(px, p.ym(), 0.2, 0.5 * (p.y1 - p.y0), *ceiling - 0.35, *ceiling, 0.0,
                           concrete));
      }
    } else if (clear_of_route(corridor, px, 0.5 * width, 1.8)) {
      add_pole(scene, px, 0.5 * width, 4.5, metal);
    }
    if (!p.c.on_level(px, 0.5) || !p.c.on_level(px + kPitch, 0.5)) continue;
    for (int bay = 0; bay < 3; ++bay) {
      for (const double by : bay_rows) {
        const double bx = px + 1.3 + 2.6 * bay;
        if (rng.uniform() < 0.35 || !clear_of_route(corridor, bx, by, 3.0)) continue;
        add_car(scene, bx, by, 0.5 * std::numbers::pi + rng.uniform(-0.04, 0.04), paint, glass,
                rng);
      }
    }
  }
}

}  // namespace lins::sim
