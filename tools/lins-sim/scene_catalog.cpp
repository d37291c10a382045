#include "tools/lins-sim/scene_catalog.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "lins/common/angles.hpp"
#include "tools/lins-sim/random.hpp"
#include "tools/lins-sim/scene_layouts.hpp"

namespace lins::sim {
namespace {

struct SiteParams {
  double margin;              ///< scene extent beyond the route, m
  double cell;                ///< grid cell, m
  double road_amp;            ///< road elevation amplitude, m
  double road_lambda;         ///< shortest road wavelength, m
  double heave, roll, pitch;  ///< suspension amplitudes (m, rad, rad)
};

SiteParams site_params(SceneKind kind) {
  switch (kind) {
    case SceneKind::kCity:
      return {110.0, 2.0, 0.4, 90.0, 0.01, 0.4 * kDegToRad, 0.4 * kDegToRad};
    case SceneKind::kPort:
      return {110.0, 2.0, 0.15, 150.0, 0.01, 0.3 * kDegToRad, 0.3 * kDegToRad};
    case SceneKind::kPark:
      return {100.0, 2.0, 0.8, 70.0, 0.015, 0.6 * kDegToRad, 0.6 * kDegToRad};
    case SceneKind::kForest:
      return {70.0, 2.0, 2.0, 60.0, 0.02, 1.0 * kDegToRad, 0.8 * kDegToRad};
    case SceneKind::kParking:
      return {20.0, 1.0, 0.0, 100.0, 0.005, 0.2 * kDegToRad, 0.2 * kDegToRad};
    // The seeded classes' roads come from layout_road_field (road_amp, road_lambda unused).
    case SceneKind::kYard:
      return {110.0, 2.0, 0.0, 0.0, 0.01, 0.3 * kDegToRad, 0.3 * kDegToRad};
    case SceneKind::kHillForest:
      return {105.0, 2.0, 0.0, 0.0, 0.02, 1.0 * kDegToRad, 0.8 * kDegToRad};
    case SceneKind::kTunnel:
      return {105.0, 2.0, 0.0, 0.0, 0.008, 0.3 * kDegToRad, 0.3 * kDegToRad};
    case SceneKind::kCarPark:
      return {20.0, 1.0, 0.0, 0.0, 0.005, 0.2 * kDegToRad, 0.2 * kDegToRad};
    case SceneKind::kRural:
      return {105.0, 2.0, 0.0, 0.0, 0.012, 0.5 * kDegToRad, 0.5 * kDegToRad};
    case SceneKind::kOffRoad:
      return {105.0, 2.0, 0.0, 0.0, 0.015, 1.5 * kDegToRad, 1.2 * kDegToRad};
  }
  return {};
}

constexpr std::array<std::pair<SceneKind, const char*>, 11> kSceneNames{{
    {SceneKind::kCity, "city"},
    {SceneKind::kPort, "port"},
    {SceneKind::kPark, "park"},
    {SceneKind::kForest, "forest"},
    {SceneKind::kParking, "parking"},
    {SceneKind::kYard, "yard"},
    {SceneKind::kHillForest, "hillforest"},
    {SceneKind::kTunnel, "tunnel"},
    {SceneKind::kCarPark, "carpark"},
    {SceneKind::kRural, "rural"},
    {SceneKind::kOffRoad, "offroad"},
}};

constexpr std::array<SceneKind, kSceneNames.size()> kAllKinds = [] {
  std::array<SceneKind, kSceneNames.size()> out{};
  for (std::size_t i = 0; i < kSceneNames.size(); ++i) out[i] = kSceneNames[i].first;
  return out;
}();

}  // namespace

std::span<const SceneKind> all_scene_kinds() noexcept {
  return kAllKinds;
}

SceneKind parse_scene_kind(const std::string& name) {
  std::string valid;
  for (const auto& [kind, text] : kSceneNames) {
    if (name == text) return kind;
    valid += (valid.empty() ? "" : "|") + std::string(text);
  }
  throw std::invalid_argument("unknown scene '" + name + "' (" + valid + ")");
}

std::string scene_kind_name(SceneKind kind) {
  for (const auto& [k, text] : kSceneNames) {
    if (k == kind) return text;
  }
  return "?";
}

RouteSpec route_spec(SceneKind kind, std::uint64_t seed) {
  if (is_layout_scene(kind)) return layout_route_spec(kind, seed);
  RouteSpec r;
  using V = Eigen::Vector2d;
  switch (kind) {
    case SceneKind::kCity:  // streets on a 40 m grid, a loop around two blocks (~50 s a lap)
      r.loop = {V(0, 0), V(80, 0), V(80, 40), V(0, 40)};
      r.turn_radius = 9.0;
      r.style = {3.0, 6.0, 10.0, 5.0, 2.5, 2.0};
      break;
    case SceneKind::kPort:  // long straight legs along the quay
      r.loop = {V(0, 0), V(320, 0), V(320, 60), V(0, 60)};
      r.turn_radius = 18.0;
      r.style = {3.0, 7.0, 10.0, 6.0, 2.0, 1.2};
      break;
    case SceneKind::kPark:
      r.loop = {V(0, 0), V(90, 0), V(90, 50), V(0, 50)};
      r.turn_radius = 10.0;
      r.style = {3.0, 5.0, 8.0, 5.0, 2.5, 1.8};
      break;
    case SceneKind::kForest:  // a winding loop road
      r.loop = {V(0, 0), V(160, 0), V(230, 70), V(160, 140), V(0, 140), V(-60, 70)};
      r.turn_radius = 25.0;
      r.style = {3.0, 5.0, 9.0, 7.0, 2.5, 1.2};
      break;
    case SceneKind::kParking:  // lanes between pillar rows
      r.loop = {V(0, 0), V(40, 0), V(40, 24), V(0, 24)};
      r.turn_radius = 6.0;
      r.style = {3.0, 3.0, 4.5, 3.0, 2.0, 1.2};
      break;
    default:  // the seeded classes, above
      break;
  }
  return r;
}

std::vector<Eigen::Vector2d> route_waypoints(const RouteSpec& spec, int laps) {
  const Eigen::Vector2d start = spec.loop[0] + spec.start_fraction * (spec.loop[1] - spec.loop[0]);
  std::vector<Eigen::Vector2d> out{start};
  for (int lap = 0; lap < laps; ++lap) {
    for (std::size_t i = 1; i < spec.loop.size(); ++i) out.push_back(spec.loop[i]);
    out.push_back(spec.loop[0]);
    out.push_back(start);
  }
  return out;
}

double loop_length(const RouteSpec& spec) {
  double len = 0.0;
  for (std::size_t i = 0; i < spec.loop.size(); ++i) {
    len += (spec.loop[(i + 1) % spec.loop.size()] - spec.loop[i]).norm();
  }
  return len;
}

WaveField road_field(SceneKind kind, std::uint64_t seed) {
  if (is_layout_scene(kind)) return layout_road_field(kind, seed);
  const SiteParams sp = site_params(kind);
  if (sp.road_amp <= 0.0) return {};
  SimRng rng(seed, RngStream::kScene);
  return WaveField::random(rng, 3, sp.road_amp, sp.road_lambda, 3.0 * sp.road_lambda);
}

VehicleBody vehicle_body(SceneKind kind, std::uint64_t seed) {
  const SiteParams sp = site_params(kind);
  SimRng rng(seed, RngStream::kBody);
  VehicleBody b;
  b.imu_height = 1.0;
  b.bump_z = WaveField::random(rng, 3, sp.heave, 6.0, 15.0);
  b.bump_roll = WaveField::random(rng, 3, sp.roll, 5.0, 12.0);
  b.bump_pitch = WaveField::random(rng, 3, sp.pitch, 5.0, 12.0);
  if (kind == SceneKind::kOffRoad) {  // shorter ruts than on roads, and 30..100 Hz vibration
    b.bump_z = WaveField::random(rng, 3, sp.heave, 3.0, 8.0);
    b.bump_roll = WaveField::random(rng, 3, sp.roll, 3.0, 8.0);
    b.bump_pitch = WaveField::random(rng, 3, sp.pitch, 3.0, 8.0);
    b.vibration = layout_vibration(kind, seed);
  }
  return b;
}

RouteCorridor::RouteCorridor(const std::vector<Eigen::Vector2d>& samples, double cell)
    : cell_(cell) {
  bounds_ = {1e18, 1e18, -1e18, -1e18};
  for (const auto& p : samples) {
    bounds_ = {std::min(bounds_[0], p.x()), std::min(bounds_[1], p.y()),
               std::max(bounds_[2], p.x()), std::max(bounds_[3], p.y())};
  }
  nx_ = static_cast<int>((bounds_[2] - bounds_[0]) / cell_) + 1;
  ny_ = static_cast<int>((bounds_[3] - bounds_[1]) / cell_) + 1;
  cells_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
  for (const auto& p : samples) {
    const int ix = static_cast<int>((p.x() - bounds_[0]) / cell_);
    const int iy = static_cast<int>((p.y() - bounds_[1]) / cell_);
    cells_[static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(ix)]
        .push_back(p);
  }
}

double RouteCorridor::distance(const Eigen::Vector2d& p, double cap) const {
  double best = cap;
  const int r = static_cast<int>(std::ceil(cap / cell_));
  const int cx = static_cast<int>(std::floor((p.x() - bounds_[0]) / cell_));
  const int cy = static_cast<int>(std::floor((p.y() - bounds_[1]) / cell_));
  for (int iy = std::max(0, cy - r); iy <= std::min(ny_ - 1, cy + r); ++iy) {
    for (int ix = std::max(0, cx - r); ix <= std::min(nx_ - 1, cx + r); ++ix) {
      for (const auto& q : cells_[static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) +
                                  static_cast<std::size_t>(ix)]) {
        best = std::min(best, (q - p).norm());
      }
    }
  }
  return best;
}

Scene build_scene(SceneKind kind, std::uint64_t seed, const PlanarPath& path,
                  const WaveField& road) {
  const SiteParams sp = site_params(kind);
  const RouteCorridor corridor(path.sample(1.0));
  const Eigen::Vector4d b = corridor.bounds();
  GridSpec grid;
  grid.cell = sp.cell;
  grid.x0 = std::floor((b[0] - sp.margin) / sp.cell) * sp.cell;
  grid.y0 = std::floor((b[1] - sp.margin) / sp.cell) * sp.cell;
  grid.nx = static_cast<int>(std::ceil((b[2] + sp.margin - grid.x0) / sp.cell));
  grid.ny = static_cast<int>(std::ceil((b[3] + sp.margin - grid.y0) / sp.cell));
  Scene scene(scene_kind_name(kind), grid);
  scene.set_ground([&road](double x, double y) { return road.value(Eigen::Vector2d(x, y)); },
                   Material{12.F, 0.F});
  switch (kind) {
    case SceneKind::kCity:
      build_city(scene, seed, corridor);
      break;
    case SceneKind::kPort:
      build_port(scene, seed, corridor);
      break;
    case SceneKind::kPark:
      build_park(scene, seed, corridor);
      break;
    case SceneKind::kForest:
      build_forest(scene, seed, corridor, road);
      break;
    case SceneKind::kParking:
      build_parking(scene, seed, corridor);
      break;
    case SceneKind::kYard:
      build_yard(scene, seed, corridor);
      break;
    case SceneKind::kHillForest:
      build_hillforest(scene, seed, corridor, road);
      break;
    case SceneKind::kTunnel:
      build_tunnel(scene, seed, corridor);
      break;
    case SceneKind::kCarPark:
      build_carpark(scene, seed, corridor);
      break;
    case SceneKind::kRural:
      build_rural(scene, seed, corridor);
      break;
    case SceneKind::kOffRoad:
      build_offroad(scene, seed, corridor, road);
      break;
  }
  if (is_layout_scene(kind)) scene.set_block_skip(4);
  scene.build_index();
  return scene;
}

}  // namespace lins::sim
