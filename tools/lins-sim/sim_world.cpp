#include "tools/lins-sim/sim_world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "tools/lins-sim/random.hpp"

namespace lins::sim {
namespace {

// A start mid-drive skips the plan up to the start speed: plan this much more driving.
constexpr double kStartSpeedPlanMargin_s = 120.0;

std::string speed_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace

SimWorld make_world(const WorldOptions& o) {
  SimWorld w;
  w.kind = o.kind;
  w.route = route_spec(o.kind, o.world_seed);  // the route belongs to the world: objects stand around it
  if (o.still_s) w.route.style.rest_s = *o.still_s;
  const double lap = loop_length(w.route);
  const double planned_s = o.seconds + (o.start_speed_mps > 0.0 ? kStartSpeedPlanMargin_s : 0.0);
  w.laps = std::max(1, static_cast<int>(std::ceil(planned_s * w.route.style.cruise_max / lap)) + 1);
  w.road = std::make_unique<WaveField>(road_field(o.kind, o.world_seed));
  PlanarPath path(route_waypoints(w.route, w.laps), w.route.turn_radius);
  SimRng route_rng(o.drive_seed, RngStream::kRoute);
  SpeedProfile speed(path, w.route.style, route_rng);
  if (o.start_speed_mps > 0.0) {
    w.start_time_s = speed.first_time_at_speed(o.start_speed_mps);
    if (w.start_time_s < 0.0) {
      throw std::invalid_argument("--start-speed " + speed_text(o.start_speed_mps) + ": the " +
                                  scene_kind_name(o.kind) + " drive never reaches it (cruise " +
                                  speed_text(w.route.style.cruise_min) + ".." +
                                  speed_text(w.route.style.cruise_max) + " m/s)");
    }
    speed.start_at(w.start_time_s);
  }
  w.scene = std::make_unique<Scene>(build_scene(o.kind, o.world_seed, path, *w.road));
  w.trajectory = std::make_unique<Trajectory>(std::move(path), std::move(speed), w.road.get(),
                                              vehicle_body(o.kind, o.drive_seed));
  return w;
}

SimWorld make_world(SceneKind kind, std::uint64_t seed, double seconds) {
  WorldOptions o;
  o.kind = kind;
  o.world_seed = seed;
  o.drive_seed = seed;
  o.seconds = seconds;
  return make_world(o);
}

}  // namespace lins::sim
