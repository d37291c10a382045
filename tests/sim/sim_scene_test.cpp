// Ray casting: exact distances on simple geometry, and the grid walk finds the same first hit
// as testing every primitive (and the analytic ground) in every scene.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/sim/sim_scene_probe.hpp"
#include "tools/lins-sim/random.hpp"
#include "tools/lins-sim/scene.hpp"
#include "tools/lins-sim/sim_world.hpp"

namespace lins::sim {
namespace {

Scene flat_scene() {
  GridSpec g;
  g.x0 = -50;
  g.y0 = -50;
  g.cell = 2.0;
  g.nx = 50;
  g.ny = 50;
  Scene s("test", g);
  s.set_ground([](double, double) { return 0.0; }, Material{10.F, 0.F});
  return s;
}

TEST(SimPrimitives, ExactDistances) {
  Scene s = flat_scene();
  const auto m = s.add_material({50.F, 0.F});
  s.add(make_box(10.0, 0.0, 1.0, 2.0, 0.0, 3.0, 0.0, m));        // face at x = 9
  s.add(make_cylinder(0.0, 10.0, 0.5, 0.0, 5.0, m));             // surface at y = 9.5
  s.add(make_sphere(-10.0, 0.0, 2.0, 1.0, m));                   // surface at x = -9
  s.add(make_box(0.0, -10.0, 1.0, 1.0, 0.0, 2.0, M_PI / 4, m));  // diamond: corner at y=-10+sqrt2
  s.build_index();
  const Eigen::Vector3d o(0, 0, 2.0);
  EXPECT_NEAR(s.raycast(o, Eigen::Vector3d(1, 0, 0), 100).t, 9.0, 1e-12);
  EXPECT_NEAR(s.raycast(o, Eigen::Vector3d(0, 1, 0), 100).t, 9.5, 1e-12);
  EXPECT_NEAR(s.raycast(o, Eigen::Vector3d(-1, 0, 0), 100).t, 9.0, 1e-12);
  EXPECT_NEAR(s.raycast(o, Eigen::Vector3d(0, -1, 0), 100).t, 10.0 - std::sqrt(2.0), 1e-12);
  const RayHit g = s.raycast(o, Eigen::Vector3d(1, 1, -1).normalized(), 100);
  EXPECT_EQ(g.id, kGroundId);
  EXPECT_NEAR(g.t, 2.0 * std::sqrt(3.0), 1e-9);
  EXPECT_FALSE(s.raycast(o, Eigen::Vector3d(1, 1, 0.5).normalized(), 100).hit());
  EXPECT_FALSE(s.raycast(o, Eigen::Vector3d(1, 0, 0), 8.5).hit());  // beyond max range
}

TEST(SimPrimitives, BilinearGroundIsHitWhereItsHeightIs) {
  GridSpec g;
  g.x0 = -20;
  g.y0 = -20;
  g.cell = 2.0;
  g.nx = 20;
  g.ny = 20;
  Scene s("hills", g);
  s.set_ground([](double x, double y) { return 0.3 * std::sin(0.4 * x) + 0.2 * std::cos(0.3 * y); },
               Material{});
  s.build_index();
  SimRng rng(3, RngStream::kScene);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d o(rng.uniform(-5, 5), rng.uniform(-5, 5), 2.0);
    const double az = rng.uniform(0, 2 * M_PI);
    const double el = rng.uniform(-0.6, -0.15);  // lands inside the 40 m grid
    const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    const RayHit h = s.raycast(o, d, 100);
    ASSERT_TRUE(h.hit());
    const Eigen::Vector3d p = o + h.t * d;
    EXPECT_NEAR(p.z(), s.ground_height(p.x(), p.y()), 1e-9);
  }
}

// Reference: every primitive and a fine march over the ground.
double brute_force(const Scene& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max) {
  double best = kNoHit;
  for (const Primitive& p : s.primitives()) best = std::min(best, intersect(p, o, d));
  for (double t = 0.0; t < std::min(best, max); t += 0.01) {
    const Eigen::Vector3d q = o + t * d;
    if (q.z() <= s.ground_height(q.x(), q.y())) {
      best = std::min(best, t);
      break;
    }
  }
  return best <= max ? best : kNoHit;
}

class SimSceneGrid : public ::testing::TestWithParam<SceneKind> {};

TEST_P(SimSceneGrid, GridWalkMatchesBruteForce) {
  const SimWorld w = make_world(GetParam(), 5, 30.0);
  SimRng rng(9, RngStream::kScene);
  int hits = 0;
  for (int i = 0; i < 300; ++i) {
    const double t = rng.uniform(0.0, 30.0);
    const Eigen::Vector3d o = w.trajectory->at(t).p + Eigen::Vector3d(0, 0, 0.8);
    const double az = rng.uniform(0, 2 * M_PI);
    const double el = rng.uniform(-0.27, 0.27);
    const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    const RayHit h = w.scene->raycast(o, d, 100.0);
    const double ref = brute_force(*w.scene, o, d, 100.0);
    if (h.id == kCeilingId) continue;  // indoor ceiling is not in the reference
    if (std::isinf(ref)) {
      EXPECT_FALSE(h.hit()) << "ray " << i;
    } else {
      ASSERT_TRUE(h.hit()) << "ray " << i;
      EXPECT_NEAR(h.t, ref, 0.011) << "ray " << i;  // ground reference marches in 1 cm steps
      ++hits;
    }
  }
  EXPECT_GT(hits, 100);
}

INSTANTIATE_TEST_SUITE_P(AllScenes, SimSceneGrid,
                         ::testing::ValuesIn(all_scene_kinds().begin(), all_scene_kinds().end()),
                         test::scene_param_name);

// The seeded classes let rays jump over blocks wholly below them: the same first hit as the
// plain cell-by-cell walk, at the same distance to well under a micrometre.
TEST_P(SimSceneGrid, BlockSkipFindsThePlainWalksHit) {
  const SimWorld w = make_world(GetParam(), 4, 30.0);
  Scene plain = *w.scene;
  plain.set_block_skip(0);
  plain.build_index();
  SimRng rng(12, RngStream::kScene);
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d o =
        w.trajectory->at(rng.uniform(0.0, 30.0)).p + Eigen::Vector3d(0.3, -0.1, 0.8);
    const double az = rng.uniform(0, 2 * M_PI);
    const double el = rng.uniform(-0.27, 0.27);
    const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    const RayHit a = w.scene->raycast(o, d, 100.0);
    const RayHit b = plain.raycast(o, d, 100.0);
    ASSERT_EQ(a.id, b.id) << "ray " << i;
    if (a.hit()) {
      ASSERT_NEAR(a.t, b.t, 1e-7) << "ray " << i;
    }
  }
}

TEST(SimScene, SameSeedSameSceneDifferentSeedDifferentScene) {
  const SimWorld a = make_world(SceneKind::kCity, 1, 10.0);
  const SimWorld b = make_world(SceneKind::kCity, 1, 10.0);
  const SimWorld c = make_world(SceneKind::kCity, 2, 10.0);
  ASSERT_EQ(a.scene->primitive_count(), b.scene->primitive_count());
  for (std::size_t i = 0; i < a.scene->primitive_count(); ++i) {
    EXPECT_EQ(a.scene->primitives()[i].cx, b.scene->primitives()[i].cx);
    EXPECT_EQ(a.scene->primitives()[i].zmax, b.scene->primitives()[i].zmax);
  }
  bool differs = a.scene->primitive_count() != c.scene->primitive_count();
  for (std::size_t i = 0; !differs && i < a.scene->primitive_count(); ++i) {
    differs = a.scene->primitives()[i].zmax != c.scene->primitives()[i].zmax;
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace lins::sim
