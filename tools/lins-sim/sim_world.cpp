#include "tools/lins-sim/sim_world.hpp"

#include <algorithm>
#include <cmath>

#include "tools/lins-sim/random.hpp"

namespace lins::sim {

SimWorld make_world(SceneKind kind, std::uint64_t seed, double seconds) {
  SimWorld w;
  w.kind = kind;
  w.route = route_spec(kind, seed);
  const double lap = loop_length(w.route);
  w.laps = std::max(1, static_cast<int>(std::ceil(seconds * w.route.style.cruise_max / lap)) + 1);
  w.road = std::make_unique<WaveField>(road_field(kind, seed));
  PlanarPath path(route_waypoints(w.route, w.laps), w.route.turn_radius);
  SimRng route_rng(seed, RngStream::kRoute);
  SpeedProfile speed(path, w.route.style, route_rng);
  w.scene = std::make_unique<Scene>(build_scene(kind, seed, path, *w.road));
  w.trajectory = std::make_unique<Trajectory>(std::move(path), std::move(speed), w.road.get(),
                                              vehicle_body(kind, seed));
  return w;
}

}  // namespace lins::sim
