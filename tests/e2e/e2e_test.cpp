// End-to-end accuracy of the whole chain on simulated drives in the real wire formats:
// lins-sim (pcap + xlog + ground truth) -> linsd replay --deterministic -> lins-eval.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lins/trajectory/pose_covariance.hpp"
#include "lins/trajectory/tum.hpp"
#include "tests/e2e/e2e_support.hpp"

namespace {

namespace fs = std::filesystem;

int run(const std::string& cmd) {
  const int rc = std::system((cmd + " >/dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

using lins::e2e::json_number;
using lins::e2e::slurp;

using lins::to_seconds;
using lins::trajectory::read_tum;

/// The linsd binary's size and modification time: a rebuilt linsd gets fresh replays.
std::string linsd_stamp() {
  std::error_code ec;
  const auto size = fs::file_size(LINSD_EXE, ec);
  const auto mtime = fs::last_write_time(LINSD_EXE, ec).time_since_epoch().count();
  return std::to_string(size) + "_" + std::to_string(mtime);
}

/// Simulates `seconds` of `scene` and replays it. The drive is cached in the work directory;
/// the replay is cached per linsd binary (ctest runs every test in its own process).
struct Drive {
  fs::path dir;
  fs::path sim() const { return dir / "sim"; }
  fs::path run_dir() const { return dir / ("run_" + linsd_stamp()); }
};

Drive make_drive(const std::string& scene, int seconds, int seed, const std::string& extra = "") {
  Drive d{fs::path(LINS_E2E_WORK) / (scene + "_" + std::to_string(seconds) + "s_seed" +
                                    std::to_string(seed) + (extra.empty() ? "" : "_loop"))};
  if (!fs::exists(d.sim() / "groundtruth.tum")) {
    fs::remove_all(d.dir);
    fs::create_directories(d.dir);
    const int rc = run(std::string(LINS_SIM_EXE) + " --scene " + scene + " --seconds " +
                       std::to_string(seconds) + " --seed " + std::to_string(seed) + " --out " +
                       d.sim().string());
    EXPECT_EQ(rc, 0) << "lins-sim failed for " << scene;
  }
  if (!fs::exists(d.run_dir() / "stats.json")) {
    for (const auto& e : fs::directory_iterator(d.dir)) {  // replays of older linsd builds
      const std::string name = e.path().filename().string();
      if (name.rfind("run", 0) == 0 && e.path() != d.run_dir()) fs::remove_all(e.path());
    }
    const int rc = run(std::string(LINSD_EXE) + " replay -c " + (d.sim() / "config.yaml").string() +
                       " --lidar " + (d.sim() / "lidar.pcap").string() + " --imu " +
                       (d.sim() / "imu.xlog").string() + " --out " + d.run_dir().string() +
                       " --deterministic " + extra);
    EXPECT_EQ(rc, 0) << "linsd replay failed for " << scene;
  }
  return d;
}

std::string evaluate(const Drive& d, const std::string& traj) {
  const fs::path json = d.run_dir() / (traj + ".eval.json");
  const int rc = run(std::string(LINS_EVAL_EXE) + " --gt " + (d.sim() / "groundtruth.tum").string() +
                     " --est " + (d.run_dir() / (traj + ".tum")).string() + " --json " + json.string());
  EXPECT_EQ(rc, 0) << "lins-eval failed on " << traj;
  return slurp(json);
}

class E2eScene : public ::testing::TestWithParam<const char*> {};

// Issue 4: pure odometry <= 2 % end-point drift; issue 5: map-refined <= 1 % and better than PO.
TEST_P(E2eScene, DriftOfPureAndMapRefinedOdometry) {
  const Drive d = make_drive(GetParam(), 60, 1);
  const std::string po = evaluate(d, "odometry");
  const std::string mro = evaluate(d, "mapped");
  const double po_drift = json_number(po, "end_drift_pct");
  const double mro_drift = json_number(mro, "end_drift_pct");
  std::cout << "[measured] " << GetParam() << ": distance " << json_number(po, "distance_m")
            << " m, PO drift " << po_drift << " %, MRO drift " << mro_drift << " %, MRO ATE SE(3) "
            << json_number(mro, "ate_rmse_se3_m") << " m\n";
  EXPECT_LE(po_drift, 2.0);
  EXPECT_LE(mro_drift, 1.0);
  EXPECT_LT(mro_drift, po_drift);
}

INSTANTIATE_TEST_SUITE_P(AllScenes, E2eScene,
                         ::testing::Values("city", "port", "park", "forest", "parking"));

// Issue 5: one pose per IMU sample, monotonic time, no step beyond what the motion explains.
TEST(E2eStream, OnePosePerImuSampleWithoutJumps) {
  // Its own drive: ctest runs tests as parallel processes, and drives are built on first use.
  const Drive d = make_drive("city", 30, 2);
  const auto gt = read_tum(d.sim() / "groundtruth.tum");  // at IMU rate
  const auto poses = read_tum(d.run_dir() / "poses.tum");
  ASSERT_GT(gt.size(), 10000U);
  EXPECT_EQ(poses.size(), gt.size());
  double max_speed = 0;
  for (std::size_t i = 1; i < gt.size(); ++i) {
    const double dt = to_seconds(gt[i].time - gt[i - 1].time);
    max_speed = std::max(max_speed, (gt[i].p - gt[i - 1].p).norm() / dt);
  }
  std::size_t worst = 0;
  double worst_excess = -1;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const double dt = to_seconds(poses[i].time - poses[i - 1].time);
    ASSERT_GT(dt, 0.0) << "time not increasing at pose " << i;
    const double step = (poses[i].p - poses[i - 1].p).norm();
    // Motion (the fastest true speed) plus the predictor's correction-rate bound (0.5 m/s),
    // plus 1 mm of TUM rounding.
    const double excess = step - (max_speed + 0.5) * dt - 1e-3;
    if (excess > worst_excess) {
      worst_excess = excess;
      worst = i;
    }
  }
  EXPECT_LE(worst_excess, 0.0) << "step at pose " << worst << " exceeds the motion bound";
}

// poses.cov carries the published position covariance of every IMU-rate pose, line by line
// with poses.tum (same times), with the status that stats.json counts.
TEST(E2eStream, CovarianceFileFollowsThePosesLineByLine) {
  // Its own drive too: two ctest processes replaying one drive into one folder race.
  const Drive d = make_drive("city", 12, 3);
  const auto poses = read_tum(d.run_dir() / "poses.tum");
  const auto cov = lins::trajectory::read_pose_covariance(d.run_dir() / "poses.cov");
  std::array<std::size_t, 5> per_status{};
  std::size_t n = 0;
  for (const auto& c : cov) {
    ASSERT_LT(n, poses.size());
    EXPECT_EQ(c.time, poses[n].time) << "line " << n;
    ASSERT_LT(c.status, per_status.size()) << "line " << n;
    ++per_status[c.status];
    if (c.status != 0) {  // not initializing: a positive semi-definite 3x3 block
      EXPECT_GT(c.matrix().trace(), 0.0) << "line " << n;
      EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(c.matrix()).eigenvalues().minCoeff(),
                -1e-12)
          << "line " << n;
    }
    ++n;
  }
  EXPECT_EQ(n, poses.size());
  const std::string stats = slurp(d.run_dir() / "stats.json");
  EXPECT_EQ(per_status[0], json_number(stats, "counters.poses.initializing"));
  EXPECT_EQ(per_status[1], json_number(stats, "counters.poses.tracking"));
  EXPECT_EQ(per_status[2], json_number(stats, "counters.poses.degraded"));
  EXPECT_GT(per_status[1], n / 2);
}

// Issue 5: with loop closure on, the city drive (60 s, seed 1: once round the block, back past
// its start at ~44 s and on to 58 m from it) ends within 0.5 m of the truth (anchored at the
// start pose). It was 1.41 m while the map tilted by 1.8 deg in the first acceleration; the
// refiner and the loop closure now keep the filter's gravity-observable roll and pitch.
TEST(E2eLoop, LoopClosureBringsTheEndPointErrorUnderHalfAMetre) {
  const Drive d = make_drive("city", 60, 1, "--set mapping.loop_closure=true");
  const std::string mro = evaluate(d, "mapped");
  const double err = json_number(mro, "end_drift_m");
  std::cout << "[measured] city loop closure on: end-point error " << err << " m\n";
  EXPECT_LT(err, 0.5);
}

/// The published position covariance's diagonal at the scan rate (every 40th line of poses.cov:
/// 400 Hz IMU -> 10 Hz): "time status cxx cyy czz" (m^2, %.9g as in poses.cov).
std::string covariance_diagonal(const fs::path& poses_cov) {
  std::string out;
  const auto lines = lins::trajectory::read_pose_covariance(poses_cov);
  for (std::size_t i = 0; i < lines.size(); i += 40) {
    const auto& c = lines[i];
    char buf[128];
    std::snprintf(buf, sizeof buf, "%s %u %.9g %.9g %.9g\n",
                  lins::trajectory::format_seconds_ns(c.time).c_str(), c.status, c.upper[0],
                  c.upper[3], c.upper[5]);
    out += buf;
  }
  return out;
}

// Change indication (STYLE.md practice 6): a fixed short replay's trajectory and its covariance
// diagonal are committed (the trajectory alone hides a covariance change); any numeric change of
// the chain shows here and in review. Regenerate after an intended change with
//   d=build/tests/e2e/work/city_8s_seed7; c=tests/e2e/change_indication
//   cp $d/run_*/odometry.tum $c/city_8s_seed7_odometry.tum
//   cp $d/run_*/covariance_diagonal.txt $c/city_8s_seed7_covariance_diagonal.txt
TEST(E2eChangeIndication, FixedReplayMatchesTheCommittedTrajectoryAndCovariance) {
  const Drive d = make_drive("city", 8, 7);
  const fs::path dir = fs::path(LINS_E2E_SOURCE) / "change_indication";
  const fs::path committed = dir / "city_8s_seed7_odometry.tum";
  ASSERT_TRUE(fs::exists(committed)) << committed;
  const std::string now = slurp(d.run_dir() / "odometry.tum");
  ASSERT_FALSE(now.empty());
  EXPECT_EQ(now, slurp(committed)) << "the pure-odometry trajectory changed; if intended, "
                                      "regenerate the committed file (see the comment above)";
  const fs::path committed_cov = dir / "city_8s_seed7_covariance_diagonal.txt";
  ASSERT_TRUE(fs::exists(committed_cov)) << committed_cov;
  const std::string cov_now = covariance_diagonal(d.run_dir() / "poses.cov");
  std::ofstream(d.run_dir() / "covariance_diagonal.txt") << cov_now;
  ASSERT_GT(std::count(cov_now.begin(), cov_now.end(), '\n'), 70);
  EXPECT_EQ(cov_now, slurp(committed_cov)) << "the published covariance changed; if intended, "
                                              "regenerate the committed file (see above)";
}

}  // namespace
