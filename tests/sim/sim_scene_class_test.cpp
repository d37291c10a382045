// The seeded scene classes (yard, hillforest, tunnel, carpark, rural, offroad): every seed builds
// a different scene of the same class, the route stays clear of objects, and the property that
// defines each class is really there (measured by casting rays or reading the ground).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lins/common/angles.hpp"
#include "tests/sim/sim_scene_probe.hpp"
#include "tools/lins-sim/scene_layouts.hpp"
#include "tools/lins-sim/sim_world.hpp"

namespace lins::sim {
namespace {

constexpr double kLidarHeight = 1.8;  // IMU 1 m over the road + the default 0.8 m extrinsic

// The path states of one lap every `step` m (all laps are the same loop).
std::vector<PlanarState> one_lap(const SimWorld& w, double step) {
  const PlanarPath& path = w.trajectory->path();
  const double lap = path.length() / w.laps;
  std::vector<PlanarState> out;
  for (double s = 0.0; s < lap; s += step) out.push_back(path.at(s));
  return out;
}

Eigen::Vector3d lidar_at(const SimWorld& w, const Eigen::Vector2d& p) {
  return {p.x(), p.y(), w.road->value(p) + kLidarHeight};
}

class SimSceneClass : public ::testing::TestWithParam<SceneKind> {};

TEST_P(SimSceneClass, EverySeedBuildsADifferentPlausibleScene) {
  std::vector<SimWorld> worlds;
  for (const std::uint64_t seed : {1U, 2U, 3U})
    worlds.push_back(make_world(GetParam(), seed, 60.0));
  for (const SimWorld& w : worlds) {
    EXPECT_GT(w.scene->primitive_count(), 50U);
    EXPECT_LT(w.scene->primitive_count(), 60000U);
    EXPECT_GT(loop_length(w.route), 200.0);
  }
  for (std::size_t i = 0; i < worlds.size(); ++i) {
    for (std::size_t j = i + 1; j < worlds.size(); ++j) {
      const RouteSpec& a = worlds[i].route;
      const RouteSpec& b = worlds[j].route;
      bool route_differs = a.loop.size() != b.loop.size();
      for (std::size_t k = 0; !route_differs && k < a.loop.size(); ++k) {
        route_differs = (a.loop[k] - b.loop[k]).norm() > 1.0;
      }
      EXPECT_TRUE(route_differs) << "seeds " << i + 1 << ", " << j + 1;
      const auto& pa = worlds[i].scene->primitives();
      const auto& pb = worlds[j].scene->primitives();
      bool objects_differ = pa.size() != pb.size();
      for (std::size_t k = 0; !objects_differ && k < pa.size(); ++k) {
        objects_differ = pa[k].cx != pb[k].cx || pa[k].zmax != pb[k].zmax;
      }
      EXPECT_TRUE(objects_differ) << "seeds " << i + 1 << ", " << j + 1;
    }
  }
  const SimWorld again = make_world(GetParam(), 2, 60.0);
  ASSERT_EQ(again.scene->primitive_count(), worlds[1].scene->primitive_count());
  for (std::size_t k = 0; k < again.scene->primitive_count(); ++k) {
    EXPECT_EQ(again.scene->primitives()[k].cx, worlds[1].scene->primitives()[k].cx);
  }
}

// Nothing within 1.2 m (half a vehicle width) of the route's centre line between 0.15 m and
// 2 m above the road.
TEST_P(SimSceneClass, RouteStaysClearOfObjects) {
  for (const std::uint64_t seed : {1U, 2U}) {
    const SimWorld w = make_world(GetParam(), seed, 60.0);
    const std::vector<PlanarState> lap = one_lap(w, 1.0);
    int violations = 0;
    for (const Primitive& p : w.scene->primitives()) {
      const Eigen::Vector4d f = footprint(p);
      for (const PlanarState& s : lap) {
        if (s.p.x() < f[0] - 1.5 || s.p.x() > f[2] + 1.5 || s.p.y() < f[1] - 1.5 ||
            s.p.y() > f[3] + 1.5) {
          continue;
        }
        const double road = w.road->value(s.p);
        if (p.zmax < road + 0.15 || p.zmin > road + 2.0) continue;
        if (test::horizontal_distance(p, s.p) < 1.2 && violations++ < 3) {
          ADD_FAILURE() << scene_kind_name(GetParam()) << " seed " << seed << ": object at ("
                        << p.cx << ", " << p.cy << ") by the route at (" << s.p.transpose() << ")";
        }
      }
    }
    EXPECT_EQ(violations, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(SeededClasses, SimSceneClass,
                         ::testing::Values(SceneKind::kYard, SceneKind::kHillForest,
                                           SceneKind::kTunnel, SceneKind::kCarPark,
                                           SceneKind::kRural, SceneKind::kOffRoad),
                         test::scene_param_name);

// On the middle of every long straight, the returns within 30 m are (nearly) all pavement,
// while structure exists farther out.
TEST(SimSceneClass, YardStraightsSeeOnlyPavementWithin30m) {
  for (const std::uint64_t seed : {1U, 2U}) {
    const SimWorld w = make_world(SceneKind::kYard, seed, 60.0);
    const PlanarPath& path = w.trajectory->path();
    const double lap = path.length() / w.laps;
    int positions = 0;
    int near = 0;
    int near_ground = 0;
    int far_objects = 0;
    for (const PathSegment& seg : path.segments()) {
      if (seg.is_turn() || seg.length < 150.0 || seg.s0 >= lap) continue;
      for (double s = seg.s0 + 0.2 * seg.length; s < seg.s0 + 0.8 * seg.length; s += 20.0) {
        ++positions;
        for (const test::ProbeReturn& r : test::probe_ring(*w.scene, lidar_at(w, path.at(s).p))) {
          if (r.range < 30.0) {
            ++near;
            near_ground += r.ground ? 1 : 0;
          } else if (!r.ground) {
            ++far_objects;
          }
        }
      }
    }
    EXPECT_GE(positions, 10) << "seed " << seed;
    ASSERT_GT(near, 1000);
    EXPECT_GE(static_cast<double>(near_ground) / near, 0.98) << "seed " << seed;
    EXPECT_GT(far_objects, 100) << "seed " << seed;
  }
}

// Hills: the road climbs at least 8 deg somewhere on the loop, and no ground (road or off it)
// is steeper than 12 deg.
TEST(SimSceneClass, HillForestAndRuralSlopesReach8DegAndStayBelow12) {
  for (const SceneKind kind : {SceneKind::kHillForest, SceneKind::kRural}) {
    for (const std::uint64_t seed : {1U, 2U, 3U}) {
      const SimWorld w = make_world(kind, seed, 60.0);
      double route_max = 0.0;
      for (const PlanarState& s : one_lap(w, 1.0)) {
        route_max = std::max(route_max, w.road->eval(s.p).gradient.norm());
      }
      const std::string what = scene_kind_name(kind) + " seed " + std::to_string(seed);
      EXPECT_GE(route_max, std::tan(8.0 * kDegToRad)) << what;
      EXPECT_LE(w.road->max_slope(), std::tan(12.0 * kDegToRad)) << what;
      const GridSpec& g = w.scene->grid();
      double ground_max = 0.0;
      for (int iy = 0; iy < g.ny; ++iy) {
        for (int ix = 0; ix < g.nx; ++ix) {
          const double x = g.x0 + ix * g.cell;
          const double y = g.y0 + iy * g.cell;
          const double h = w.scene->ground_height(x, y);
          const double gx = (w.scene->ground_height(x + g.cell, y) - h) / g.cell;
          const double gy = (w.scene->ground_height(x, y + g.cell) - h) / g.cell;
          ground_max = std::max(ground_max, std::hypot(gx, gy));
        }
      }
      EXPECT_LE(ground_max, std::tan(12.0 * kDegToRad)) << what;
    }
  }
}

// Deep inside the tunnel every return lies on a surface parallel to the axis (walls, floor,
// roof): nothing constrains motion along it. The route runs through and out.
TEST(SimSceneClass, TunnelInteriorOnlyShowsSurfacesAlongItsAxis) {
  for (const std::uint64_t seed : {1U, 2U}) {
    const TunnelLayout t = tunnel_layout(seed);
    const SimWorld w = make_world(SceneKind::kTunnel, seed, 60.0);
    EXPECT_GE(t.exit_x - t.entry_x, 250.0);
    int inside = 0;
    int outside = 0;
    for (const PlanarState& s : one_lap(w, 1.0)) {
      if (s.p.x() > t.entry_x && s.p.x() < t.exit_x && std::abs(s.p.y()) < 0.5) ++inside;
      if (std::abs(s.p.y()) > t.half_width + 20.0) ++outside;
    }
    EXPECT_GE(inside, static_cast<int>(t.exit_x - t.entry_x) - 2);
    EXPECT_GT(outside, 100);
    int positions = 0;
    for (double x = t.entry_x + 110.0; x < t.exit_x - 110.0; x += 10.0) {
      ++positions;
      const std::vector<test::ProbeReturn> ret =
          test::probe_ring(*w.scene, lidar_at(w, Eigen::Vector2d(x, 0.0)));
      EXPECT_GE(ret.size(), 16U * 360U * 95U / 100U) << "enclosed, x = " << x;
      int across = 0;
      for (const auto& r : ret) across += std::abs(r.normal.x()) > 0.02 ? 1 : 0;
      EXPECT_EQ(across, 0) << "x = " << x;
    }
    EXPECT_GE(positions, 3) << "seed " << seed;
  }
}

// The car park's route climbs at least one storey (within the first minute, too) and runs
// under decks less than 1 m above the lidar on every covered level.
TEST(SimSceneClass, CarparkRouteClimbsAStoreyUnderLowDecks) {
  for (const std::uint64_t seed : {1U, 2U, 3U}) {
    const CarparkLayout c = carpark_layout(seed);
    const SimWorld w = make_world(SceneKind::kCarPark, seed, 60.0);
    double zmin = 1e9;
    double zmax = -1e9;
    int covered = 0;
    int open = 0;
    const double top = (c.levels() - 1) * c.storey;
    for (const PlanarState& s : one_lap(w, 1.0)) {
      const double z = w.road->value(s.p);
      zmin = std::min(zmin, z);
      zmax = std::max(zmax, z);
      if (!c.on_level(s.p.x(), 1.0)) continue;
      const RayHit up = w.scene->raycast(lidar_at(w, s.p), Eigen::Vector3d::UnitZ(), 100.0);
      if (z < top - 0.1) {
        ++covered;
        EXPECT_TRUE(up.hit() && up.t <= c.clearance - kLidarHeight + 1e-9) << s.p.transpose();
      } else {
        ++open;
        EXPECT_FALSE(up.hit()) << "roof deck at " << s.p.transpose();
      }
    }
    EXPECT_GE(zmax - zmin, 2.5) << "seed " << seed;
    EXPECT_NEAR(zmax - zmin, top, 1e-6);
    EXPECT_GT(covered, 50);
    EXPECT_GT(open, 20);
    double tmin = 1e9;
    double tmax = -1e9;
    for (double t = 0.0; t < 60.0; t += 0.1) {
      const double z = w.trajectory->at(t).p.z();
      tmin = std::min(tmin, z);
      tmax = std::max(tmax, z);
    }
    EXPECT_GE(tmax - tmin, 2.5) << "seed " << seed << ": a storey within the first minute";
  }
}

}  // namespace
}  // namespace lins::sim
