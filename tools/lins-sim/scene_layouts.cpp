#include "tools/lins-sim/scene_layouts.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tools/lins-sim/planar_path.hpp"

namespace lins::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRamp = 0.3;  // PlanarPath's default curvature ramp

double wrap(double a) noexcept {
  return std::remainder(a, 2.0 * kPi);
}

double point_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double u = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + u * ab - p).norm();
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) noexcept {
  return a.x() * b.y() - a.y() * b.x();
}

double segment_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const double d1 = cross(b - a, c - a);
  const double d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c);
  const double d4 = cross(d - c, b - c);
  if (d1 * d2 < 0.0 && d3 * d4 < 0.0) return 0.0;  // they cross
  return std::min({point_segment(a, c, d), point_segment(b, c, d), point_segment(c, a, b),
                   point_segment(d, a, b)});
}

// Every leg keeps `min_straight` of straight road between its turns (the first leg is split by
// the start point), every turn is below max_turn and legs that share no vertex stay apart.
bool loop_is_drivable(const std::vector<Eigen::Vector2d>& v, const LoopShape& shape, double radius,
                      double start_fraction) {
  const std::size_t n = v.size();
  std::vector<double> setback(n);  // at vertex i
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d in = v[i] - v[(i + n - 1) % n];
    const Eigen::Vector2d out = v[(i + 1) % n] - v[i];
    const double turn = wrap(std::atan2(out.y(), out.x()) - std::atan2(in.y(), in.x()));
    if (std::abs(turn) > shape.max_turn) return false;
    setback[i] = std::abs(turn) > 1e-9 ? turn_setback(turn, radius, kRamp) : 0.0;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double len = (v[(i + 1) % n] - v[i]).norm();
    if (i == 0) {
      if (start_fraction * len - setback[0] < 0.5 * shape.min_straight) return false;
      if ((1.0 - start_fraction) * len - setback[1] < 0.5 * shape.min_straight) return false;
    } else if (len - setback[i] - setback[(i + 1) % n] < shape.min_straight) {
      return false;
    }
    for (std::size_t j = i + 2; j < n; ++j) {
      if ((j + 1) % n == i) continue;  // adjacent through the closing vertex
      if (segment_distance(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n]) < shape.min_separation) {
        return false;
      }
    }
  }
  return true;
}

// Moves v[0] to the origin and turns the first leg onto +x.
std::vector<Eigen::Vector2d> normalise_loop(std::vector<Eigen::Vector2d> v) {
  const Eigen::Vector2d o = v[0];
  const Eigen::Vector2d d = v[1] - v[0];
  const double a = -std::atan2(d.y(), d.x());
  const Eigen::Matrix2d rot = Eigen::Rotation2Dd(a).toRotationMatrix();
  for (auto& p : v) p = rot * (p - o);
  v[1].y() = 0.0;
  return v;
}

std::vector<Eigen::Vector2d> star_polygon(SimRng& rng, const LoopShape& s) {
  const int n =
      s.vertices_min +
      static_cast<int>(rng.below(static_cast<std::uint64_t>(s.vertices_max - s.vertices_min + 1)));
  const double mirror = rng.uniform() < 0.5 ? 1.0 : -1.0;  // counter-clockwise or clockwise
  std::vector<Eigen::Vector2d> v;
  for (int i = 0; i < n; ++i) {
    const double ang = 2.0 * kPi * (i + rng.uniform(-0.3, 0.3)) / n;
    const double r = rng.uniform(s.radius_min, s.radius_max);
    v.emplace_back(r * std::cos(ang), mirror * r * std::sin(ang));
  }
  return normalise_loop(std::move(v));
}

DrivingStyle style(double cruise_min, double cruise_max, double turn_max, double lateral,
                   double longitudinal) {
  return DrivingStyle{3.0, cruise_min, cruise_max, turn_max, lateral, longitudinal};
}

RouteSpec shaped_route(SimRng& rng, const LoopShape& shape, double r_min, double r_max,
                       DrivingStyle st) {
  RouteSpec r;
  r.turn_radius = rng.uniform(r_min, r_max);
  r.start_fraction = 0.4;
  r.loop = random_loop(rng, shape, r.turn_radius, r.start_fraction);
  r.style = st;
  return r;
}

RouteSpec yard_route(SimRng& rng) {
  RouteSpec r;
  const double len = rng.uniform(260.0, 420.0);
  const double wid = rng.uniform(80.0, 150.0);
  r.loop = {{0.0, 0.0},
            {len, 0.0},
            {len + rng.uniform(-20.0, 20.0), wid},
            {rng.uniform(-20.0, 20.0), wid}};
  r.turn_radius = rng.uniform(15.0, 25.0);
  r.start_fraction = 0.15;
  r.style = style(9.0, 15.0, 8.0, 2.5, 1.5);
  return r;
}

// Hills: one dominant wave whose steepest point is placed on the loop (so the route climbs its
// full `slope` there), a medium wave and small bumps.
struct HillSpec {
  double slope, lambda_min, lambda_max;
  double medium_slope, medium_min, medium_max;
  double bump_amplitude, bump_min, bump_max;
  int bumps;
};

Wave wave_with_slope(SimRng& rng, double slope, double lambda_min, double lambda_max) {
  const double dir = rng.uniform(0.0, 2.0 * kPi);
  const double k = 2.0 * kPi / rng.uniform(lambda_min, lambda_max);
  Wave w;
  w.k = k * Eigen::Vector2d(std::cos(dir), std::sin(dir));
  w.amplitude = slope / k;
  w.phase = rng.uniform(0.0, 2.0 * kPi);
  return w;
}

WaveField hill_field(SimRng& rng, const std::vector<Eigen::Vector2d>& loop, const HillSpec& h) {
  std::vector<Wave> waves;
  Wave main = wave_with_slope(rng, h.slope, h.lambda_min, h.lambda_max);
  const std::size_t leg = rng.below(loop.size());
  const Eigen::Vector2d q =
      loop[leg] + rng.uniform(0.3, 0.7) * (loop[(leg + 1) % loop.size()] - loop[leg]);
  main.phase = -main.k.dot(q);  // cos(k.q + phase) = 1: the steepest point of the wave at q
  waves.push_back(main);
  waves.push_back(wave_with_slope(rng, h.medium_slope, h.medium_min, h.medium_max));
  const WaveField bumps = WaveField::random(rng, h.bumps, h.bump_amplitude, h.bump_min, h.bump_max);
  for (const Wave& w : bumps.waves()) waves.push_back(w);
  return WaveField(std::move(waves));
}

void add_oscillations(SimRng& rng, std::vector<Oscillation>& out, double rate_min, double rate_max,
                      int order) {
  // `order` 2: the amplitude is given for the second derivative (acceleration), 1: the first.
  for (int i = 0; i < 2; ++i) {
    const double omega = 2.0 * kPi * rng.uniform(30.0, 100.0);
    const double peak = rng.uniform(rate_min, rate_max);
    out.push_back({peak / std::pow(omega, order), omega, rng.uniform(0.0, 2.0 * kPi)});
  }
}

}  // namespace

SimRng layout_rng(SceneKind kind, std::uint64_t seed, LayoutPart part) {
  return SimRng(mix_seed(seed, 0x5CE4E0000ULL + 16U * static_cast<std::uint64_t>(kind) +
                                   static_cast<std::uint64_t>(part)),
                RngStream::kScene);
}

std::vector<Eigen::Vector2d> random_loop(SimRng& rng, const LoopShape& shape, double turn_radius,
                                         double start_fraction) {
  for (int attempt = 0; attempt < 500; ++attempt) {
    std::vector<Eigen::Vector2d> v = star_polygon(rng, shape);
    if (loop_is_drivable(v, shape, turn_radius, start_fraction)) return v;
  }
  // Fallback: a regular polygon at the largest radius.
  std::vector<Eigen::Vector2d> v;
  for (int i = 0; i < shape.vertices_min; ++i) {
    const double ang = 2.0 * kPi * i / shape.vertices_min;
    v.emplace_back(shape.radius_max * std::cos(ang), shape.radius_max * std::sin(ang));
  }
  return normalise_loop(std::move(v));
}

TunnelLayout tunnel_layout(std::uint64_t seed) {
  SimRng rng = layout_rng(SceneKind::kTunnel, seed, LayoutPart::kRoute);
  TunnelLayout t;
  t.leg_length = rng.uniform(480.0, 700.0);
  t.return_offset = rng.uniform(80.0, 140.0);
  t.turn_radius = rng.uniform(15.0, 22.0);
  t.start_fraction = 0.1;
  t.entry_x = t.start_fraction * t.leg_length + rng.uniform(35.0, 60.0);
  t.exit_x = t.leg_length - 1.3 * t.turn_radius - rng.uniform(40.0, 70.0);
  t.half_width = rng.uniform(4.5, 6.0);
  t.roof_height = rng.uniform(5.0, 6.5);
  t.corner_shift_a = rng.uniform(-15.0, 15.0);
  t.corner_shift_b = rng.uniform(-15.0, 15.0);
  return t;
}

CarparkLayout carpark_layout(std::uint64_t seed) {
  SimRng rng = layout_rng(SceneKind::kCarPark, seed, LayoutPart::kRoute);
  CarparkLayout c;
  c.storey = rng.uniform(2.7, 3.1);
  c.clearance = rng.uniform(2.4, 2.7);
  c.ramp_length = 1.875 * c.storey / rng.uniform(0.16, 0.20);  // peak grade 16..20 %
  const int ramps = 2 + static_cast<int>(rng.below(2));
  double x = rng.uniform(28.0, 36.0);  // level 0 from the corner at x = 0
  for (int i = 0; i < ramps; ++i) {
    c.ramp_starts.push_back(x);
    x += c.ramp_length + rng.uniform(24.0, 34.0);
  }
  c.length = x;
  c.turn_radius = rng.uniform(4.5, 5.5);
  // Two bay rows between the lanes, and room for both turns at the ends of the short legs.
  c.width =
      std::max(rng.uniform(15.5, 19.0), 2.0 * turn_setback(0.5 * kPi, c.turn_radius, kRamp) + 2.0);
  c.start_fraction = 12.0 / c.length;
  return c;
}

WaveField CarparkLayout::floor_field() const {
  std::vector<SmoothStep> ramps;
  for (const double r : ramp_starts) {
    ramps.push_back({Eigen::Vector2d::UnitX(), r, ramp_length, storey});
  }
  return WaveField({}, std::move(ramps));
}

bool CarparkLayout::on_level(double x, double margin) const noexcept {
  return std::none_of(ramp_starts.begin(), ramp_starts.end(),
                      [&](double r) { return x > r - margin && x < r + ramp_length + margin; });
}

bool is_layout_scene(SceneKind kind) noexcept {
  return static_cast<int>(kind) >= static_cast<int>(SceneKind::kYard);
}

RouteSpec layout_route_spec(SceneKind kind, std::uint64_t seed) {
  SimRng rng = layout_rng(kind, seed, LayoutPart::kRoute);
  RouteSpec r;
  switch (kind) {
    case SceneKind::kYard:
      return yard_route(rng);
    case SceneKind::kHillForest:
      return shaped_route(rng, {6, 8, 70.0, 120.0, 1.6, 10.0, 35.0}, 10.0, 18.0,
                          style(4.0, 9.0, 6.0, 3.0, 1.5));
    case SceneKind::kRural:
      return shaped_route(rng, {5, 7, 180.0, 300.0, 1.5, 20.0, 60.0}, 30.0, 60.0,
                          style(10.0, 15.0, 12.0, 2.5, 1.5));
    case SceneKind::kOffRoad:
      return shaped_route(rng, {8, 11, 40.0, 75.0, 1.9, 4.0, 14.0}, 3.5, 7.0,
                          style(3.0, 9.0, 5.0, 5.0, 2.0));
    case SceneKind::kTunnel: {
      const TunnelLayout t = tunnel_layout(seed);
      r.loop = {{0.0, 0.0},
                {t.leg_length, 0.0},
                {t.leg_length + t.corner_shift_a, t.return_offset},
                {t.corner_shift_b, t.return_offset}};
      r.turn_radius = t.turn_radius;
      r.start_fraction = t.start_fraction;
      r.style = style(8.0, 15.0, 9.0, 2.5, 1.5);
      return r;
    }
    case SceneKind::kCarPark: {
      const CarparkLayout c = carpark_layout(seed);
      r.loop = {{0.0, 0.0}, {c.length, 0.0}, {c.length, c.width}, {0.0, c.width}};
      r.turn_radius = c.turn_radius;
      r.start_fraction = c.start_fraction;
      r.style = style(2.5, 5.0, 3.5, 2.5, 1.2);
      return r;
    }
    default:
      return r;
  }
}

WaveField layout_road_field(SceneKind kind, std::uint64_t seed) {
  SimRng rng = layout_rng(kind, seed, LayoutPart::kRoad);
  const std::vector<Eigen::Vector2d> loop = layout_route_spec(kind, seed).loop;
  switch (kind) {
    case SceneKind::kYard:  // paved: a few cm over hundreds of metres
      return WaveField::random(rng, 2, rng.uniform(0.05, 0.15), 150.0, 400.0);
    case SceneKind::kTunnel:
      return WaveField::random(rng, 2, 0.15, 300.0, 600.0);
    case SceneKind::kHillForest:  // <= 9.9 + 0.6 + 0.6 deg of slope, 9.9 - 1.2 on the loop
      return hill_field(rng, loop, {0.175, 90.0, 160.0, 0.01, 40.0, 70.0, 0.01, 6.0, 12.0, 2});
    case SceneKind::kRural:  // long gradients over 250..400 m hills
      return hill_field(rng, loop, {0.175, 250.0, 400.0, 0.01, 80.0, 150.0, 0.01, 6.0, 15.0, 2});
    case SceneKind::kOffRoad:  // hummocks and ruts
      return hill_field(rng, loop, {0.10, 40.0, 90.0, 0.03, 15.0, 30.0, 0.04, 4.0, 8.0, 4});
    case SceneKind::kCarPark:
      return carpark_layout(seed).floor_field();
    default:
      return {};
  }
}

BodyVibration layout_vibration(SceneKind kind, std::uint64_t seed) {
  BodyVibration v;
  if (kind != SceneKind::kOffRoad) return v;
  SimRng rng = layout_rng(kind, seed, LayoutPart::kVibration);
  add_oscillations(rng, v.linear[0], 0.15, 0.4, 2);  // m/s^2 peak per component
  add_oscillations(rng, v.linear[1], 0.15, 0.4, 2);
  add_oscillations(rng, v.linear[2], 0.3, 0.8, 2);
  for (auto& axis : v.angular) add_oscillations(rng, axis, 0.008, 0.025, 1);  // rad/s peak
  return v;
}

}  // namespace lins::sim
