// Motion on the seeded scene classes: within 0..15 m/s and 90 deg/s of yaw rate, loops that
// close, smooth where the class has no vibration, and off-road a 30..100 Hz body vibration that
// the IMU measures. Also the scene list the program prints.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "tests/sim/sim_scene_probe.hpp"
#include "tools/lins-sim/imu_model.hpp"
#include "tools/lins-sim/scene_catalog.hpp"
#include "tools/lins-sim/sim_world.hpp"

namespace lins::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr std::array<SceneKind, 6> kSeeded{SceneKind::kYard,   SceneKind::kHillForest,
                                           SceneKind::kTunnel, SceneKind::kCarPark,
                                           SceneKind::kRural,  SceneKind::kOffRoad};

TEST(SimClassMotion, StaysWithin15MpsAnd90DegPerSecond) {
  double offroad_yaw = 0.0;
  for (const SceneKind kind : kSeeded) {
    for (const std::uint64_t seed : {1U, 2U}) {
      const SimWorld w = make_world(kind, seed, 120.0);
      const std::string what = scene_kind_name(kind) + " seed " + std::to_string(seed);
      for (double t = 0.0; t < 2.9; t += 0.1) {
        EXPECT_LT(w.trajectory->at(t).v.norm(), 0.01) << what << " at rest";
      }
      double vmax = 0.0;
      double yaw_max = 0.0;
      for (double t = 0.0; t < 120.0; t += 0.005) {
        const TrajectoryState s = w.trajectory->at(t);
        vmax = std::max(vmax, s.v.norm());
        yaw_max = std::max(yaw_max, std::abs(s.omega_body.z()));
      }
      EXPECT_LE(vmax, 15.0) << what;
      EXPECT_GE(vmax, 3.0) << what;
      EXPECT_LE(yaw_max, 0.5 * kPi) << what;
      if (kind == SceneKind::kOffRoad) offroad_yaw = std::max(offroad_yaw, yaw_max);
    }
  }
  EXPECT_GT(offroad_yaw, 45.0 * kPi / 180.0);  // the off-road track has tight turns
}

// Every seed gives a drivable route (no leg too short for its turns) whose laps close (to
// 10 um: over the 20 tight off-road turns of two laps the arc integration leaves up to 3 um).
TEST(SimClassMotion, LapsCloseExactlyOnTheStart) {
  for (const SceneKind kind : kSeeded) {
    for (std::uint64_t seed = 1; seed <= 100; ++seed) {
      const RouteSpec spec = route_spec(kind, seed);
      const PlanarPath path(route_waypoints(spec, 2), spec.turn_radius);
      const PlanarState a = path.at(0.0);
      const PlanarState b = path.at(path.length());
      EXPECT_LT((a.p - b.p).norm(), 1e-5) << scene_kind_name(kind) << " seed " << seed;
      EXPECT_NEAR(std::remainder(a.theta - b.theta, 2 * kPi), 0.0, 1e-9);
      EXPECT_NEAR(a.theta, 0.0, 1e-12);  // first heading along +x
    }
  }
}

// Without vibration, acceleration and angular rate change by at most jerk * dt.
TEST(SimClassMotion, ClassesWithoutVibrationMoveSmoothly) {
  for (const SceneKind kind : kSeeded) {
    if (kind == SceneKind::kOffRoad) continue;
    const SimWorld w = make_world(kind, 3, 60.0);
    const test::StepChange change = test::max_step_change(*w.trajectory, 60.0, 1e-3);
    EXPECT_LT(change.accel, 0.1) << scene_kind_name(kind);  // < 100 m/s^3 of jerk
    EXPECT_LT(change.rate, 0.02) << scene_kind_name(kind);  // < 20 rad/s^2
  }
}

struct BandRms {
  double accel = 0.0;  ///< m/s^2, norm over the three axes
  double gyro = 0.0;   ///< rad/s
};

// RMS in 30..100 Hz of the noise-free 400 Hz IMU signal over 10 s (Hann window, DFT bins).
BandRms imu_band_rms(SceneKind kind, std::uint64_t seed) {
  const SimWorld w = make_world(kind, seed, 20.0);
  ImuModel imu(ImuNoiseModel{0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, 400.0, seed);
  constexpr int kN = 4000;
  constexpr double kRate = 400.0;
  std::vector<std::array<double, 6>> x(kN);
  std::vector<double> win(kN);
  double win2 = 0.0;
  for (int n = 0; n < kN; ++n) {
    const ImuReading r = imu.sample(w.trajectory->at(5.0 + n / kRate));
    x[static_cast<std::size_t>(n)] = {r.accel.x(), r.accel.y(), r.accel.z(),
                                      r.gyro.x(),  r.gyro.y(),  r.gyro.z()};
    win[static_cast<std::size_t>(n)] = 0.5 - 0.5 * std::cos(2.0 * kPi * n / kN);
    win2 += win[static_cast<std::size_t>(n)] * win[static_cast<std::size_t>(n)];
  }
  std::array<double, 6> band{};
  for (int k = static_cast<int>(30.0 * kN / kRate); k <= static_cast<int>(100.0 * kN / kRate);
       ++k) {
    std::array<std::complex<double>, 6> acc{};
    for (int n = 0; n < kN; ++n) {
      const std::complex<double> e =
          std::polar(win[static_cast<std::size_t>(n)], -2.0 * kPi * ((k * n) % kN) / kN);
      for (std::size_t c = 0; c < 6; ++c) acc[c] += e * x[static_cast<std::size_t>(n)][c];
    }
    for (std::size_t c = 0; c < 6; ++c) band[c] += std::norm(acc[c]);
  }
  // One-sided: RMS^2 = 2 sum |X_k|^2 / (N sum w^2).
  BandRms out;
  for (std::size_t c = 0; c < 3; ++c) out.accel += 2.0 * band[c] / (kN * win2);
  for (std::size_t c = 3; c < 6; ++c) out.gyro += 2.0 * band[c] / (kN * win2);
  out.accel = std::sqrt(out.accel);
  out.gyro = std::sqrt(out.gyro);
  return out;
}

TEST(SimClassMotion, OffroadImuCarries30To100HzVibrationUnlikeTheCity) {
  const BandRms city = imu_band_rms(SceneKind::kCity, 1);
  for (const std::uint64_t seed : {1U, 2U}) {
    const BandRms off = imu_band_rms(SceneKind::kOffRoad, seed);
    EXPECT_GT(off.accel, 0.3) << "seed " << seed;
    EXPECT_GT(off.gyro, 0.01) << "seed " << seed;
    EXPECT_GT(off.accel, 100.0 * city.accel) << "seed " << seed;
    EXPECT_GT(off.gyro, 100.0 * city.gyro) << "seed " << seed;
  }
}

TEST(SimSceneNames, EveryKindRoundTripsAndTheErrorListsThemAll) {
  EXPECT_EQ(all_scene_kinds().size(), 11U);
  std::string message;
  try {
    (void)parse_scene_kind("nowhere");
  } catch (const std::invalid_argument& e) {
    message = e.what();
  }
  for (const SceneKind kind : all_scene_kinds()) {
    EXPECT_EQ(parse_scene_kind(scene_kind_name(kind)), kind);
    EXPECT_NE(message.find(scene_kind_name(kind)), std::string::npos) << message;
  }
}

TEST(SimSceneNames, ListScenesPrintsOneNamePerLine) {
  FILE* pipe = ::popen(LINS_SIM_EXE " --list-scenes", "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  std::array<char, 256> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe) != nullptr) out += buf.data();
  EXPECT_EQ(::pclose(pipe), 0);
  std::string expected;
  for (const SceneKind kind : all_scene_kinds()) expected += scene_kind_name(kind) + "\n";
  EXPECT_EQ(out, expected);
}

}  // namespace
}  // namespace lins::sim
