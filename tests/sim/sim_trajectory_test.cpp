// The simulated motion: the IMU signals are the exact derivatives of the ground truth, the
// motion is smooth (no jumps in acceleration or angular rate), it starts at rest, stays within
// a ground vehicle's envelope and closes its loop.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/sim/sim_scene_probe.hpp"
#include "tools/lins-sim/imu_model.hpp"
#include "tools/lins-sim/planar_path.hpp"
#include "tools/lins-sim/scene_catalog.hpp"
#include "tools/lins-sim/sim_world.hpp"

namespace lins::sim {
namespace {

Eigen::Vector3d vee(const Eigen::Matrix3d& m) {
  return 0.5 * Eigen::Vector3d(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
}

class SimTrajectory : public ::testing::TestWithParam<SceneKind> {};
class SimTrajectoryAnyScene : public ::testing::TestWithParam<SceneKind> {};

// Central differences of position / velocity / orientation agree with the closed forms, so the
// IMU (specific force R^T (a + g), body rate) measures exactly the ground truth's derivatives;
// also with the off-road 30..100 Hz vibration (hence the 10 us step: its truncation error
// stays below the tolerance up to 100 Hz).
TEST_P(SimTrajectoryAnyScene, DerivativesMatchFiniteDifferences) {
  const SimWorld w = make_world(GetParam(), 7, 60.0);
  const double h = 1e-5;
  const Eigen::Vector3d g(0.0, 0.0, kGravity);
  for (double t = 0.5; t < 60.0; t += 1.37) {
    const TrajectoryState a = w.trajectory->at(t - h);
    const TrajectoryState b = w.trajectory->at(t + h);
    const TrajectoryState c = w.trajectory->at(t);
    EXPECT_LT(((b.p - a.p) / (2 * h) - c.v).norm(), 1e-5) << "t=" << t;
    EXPECT_LT(((b.v - a.v) / (2 * h) - c.a).norm(), 1e-4) << "t=" << t;
    const Eigen::Vector3d f_fd = c.R.transpose() * ((b.v - a.v) / (2 * h) + g);
    EXPECT_LT((f_fd - c.specific_force()).norm(), 1e-4) << "t=" << t;
    const Eigen::Vector3d w_fd = vee(c.R.transpose() * (b.R - a.R) / (2 * h));
    EXPECT_LT((w_fd - c.omega_body).norm(), 1e-5) << "t=" << t;
  }
}

INSTANTIATE_TEST_SUITE_P(AllScenes, SimTrajectoryAnyScene,
                         ::testing::ValuesIn(all_scene_kinds().begin(), all_scene_kinds().end()),
                         test::scene_param_name);

// C2: acceleration and angular rate change by at most jerk * dt between nearby samples.
TEST_P(SimTrajectory, AccelerationAndRateAreContinuous) {
  const SimWorld w = make_world(GetParam(), 3, 60.0);
  const test::StepChange change = test::max_step_change(*w.trajectory, 60.0, 1e-3);
  EXPECT_LT(change.accel, 0.1);  // < 100 m/s^3 of jerk anywhere
  EXPECT_LT(change.rate, 0.02);  // < 20 rad/s^2
}

TEST_P(SimTrajectory, StartsAtRestThenDrivesLikeAGroundVehicle) {
  const SimWorld w = make_world(GetParam(), 11, 60.0);
  const TrajectoryState s0 = w.trajectory->at(0.0);
  EXPECT_NEAR(s0.euler.z(), 0.0, 1e-12);  // first heading along +x
  for (double t = 0.0; t < 2.9; t += 0.1) {
    const TrajectoryState s = w.trajectory->at(t);
    EXPECT_EQ(s.v.norm(), 0.0);
    EXPECT_EQ(s.omega_body.norm(), 0.0);
    EXPECT_NEAR(s.specific_force().norm(), kGravity, 1e-9);
  }
  double vmax = 0.0;
  double amax = 0.0;
  double tilt_max = 0.0;
  for (double t = 3.0; t < 60.0; t += 0.01) {
    const TrajectoryState s = w.trajectory->at(t);
    vmax = std::max(vmax, s.v.norm());
    amax = std::max(amax, s.a.head<2>().norm());
    tilt_max = std::max({tilt_max, std::abs(s.euler.x()), std::abs(s.euler.y())});
  }
  EXPECT_GE(vmax, 2.0);
  EXPECT_LE(vmax, 10.5);
  EXPECT_LT(amax, 4.0);
  EXPECT_GT(tilt_max, 0.001);  // bumps exist
  EXPECT_LT(tilt_max, 0.1);    // but stay small
}

INSTANTIATE_TEST_SUITE_P(AllScenes, SimTrajectory,
                         ::testing::Values(SceneKind::kCity, SceneKind::kPort, SceneKind::kPark,
                                           SceneKind::kForest, SceneKind::kParking));

TEST(SimPath, LapsCloseExactlyOnTheStart) {
  for (const SceneKind k : {SceneKind::kCity, SceneKind::kPark, SceneKind::kParking,
                            SceneKind::kForest, SceneKind::kPort}) {
    const RouteSpec spec = route_spec(k, 1);
    const PlanarPath path(route_waypoints(spec, 2), spec.turn_radius);
    const PlanarState a = path.at(0.0);
    const PlanarState b = path.at(path.length());
    EXPECT_LT((a.p - b.p).norm(), 1e-6) << scene_kind_name(k);
    EXPECT_NEAR(std::remainder(a.theta - b.theta, 2 * M_PI), 0.0, 1e-9);
    EXPECT_LT(path.length(), 2.0 * loop_length(spec));  // turns cut corners
    EXPECT_GT(path.length(), 1.8 * loop_length(spec));
  }
}

TEST(SimPath, ReturnsNearTheStartWithinAMinuteInCityAndParking) {
  for (const SceneKind k : {SceneKind::kCity, SceneKind::kParking}) {
    const SimWorld w = make_world(k, 1, 60.0);
    const Eigen::Vector3d p0 = w.trajectory->at(0.0).p;
    double closest = 1e9;
    for (double t = 20.0; t < 60.0; t += 0.05) {
      closest = std::min(closest, (w.trajectory->at(t).p - p0).norm());
    }
    EXPECT_LT(closest, 3.0) << scene_kind_name(k);
  }
}

TEST(SimImu, NoiseFreeModelReturnsTheExactSignals) {
  const SimWorld w = make_world(SceneKind::kCity, 2, 20.0);
  ImuModel imu(ImuNoiseModel{0, 0, 0, 0, 0, 0}, 400.0, 2);
  const TrajectoryState s = w.trajectory->at(10.0);
  const ImuReading r = imu.sample(s);
  EXPECT_EQ((r.accel - s.specific_force()).norm(), 0.0);
  EXPECT_EQ((r.gyro - s.omega_body).norm(), 0.0);
}

TEST(SimImu, NoiseHasTheConfiguredDensity) {
  const ImuNoiseModel n;
  ImuModel imu(n, 400.0, 5);
  TrajectoryState rest;
  const Eigen::Vector3d truth = rest.specific_force();
  double sum2 = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  const int count = 20000;
  std::vector<Eigen::Vector3d> g;
  for (int i = 0; i < count; ++i) {
    const ImuReading r = imu.sample(rest);
    g.push_back(r.gyro - r.gyro_bias);
    (void)truth;
  }
  for (const auto& v : g) mean += v / count;
  for (const auto& v : g) sum2 += (v - mean).squaredNorm() / (3.0 * count);
  const double expected = n.gyro_density * std::sqrt(400.0);
  EXPECT_NEAR(std::sqrt(sum2), expected, 0.03 * expected);
}

}  // namespace
}  // namespace lins::sim
