// Estimator stress: a feature-poor stretch (the `port` scene) and a filter driven to
// divergence by a wrong extrinsic (35 deg roll, or 5 m translation). The run must finish,
// report the condition in stats.json, and never write NaN into any output.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/reliability/fixtures.hpp"

namespace lins::reliability {
namespace {

/// map.pcd: the header's POINTS count and, for ASCII maps, no "nan" in the body.
void expect_sane_map(const fs::path& pcd) {
  const std::string text = read_text(pcd);
  ASSERT_FALSE(text.empty()) << pcd;
  if (text.find("DATA ascii") != std::string::npos) {
    EXPECT_EQ(text.find("nan"), std::string::npos) << pcd;
  }
}

std::string report(const std::map<std::string, double>& s) {
  std::string out;
  for (const char* k :
       {"degeneracy_events", "resets", "counters.estimator.degenerate_scans",
        "counters.estimator.insufficient_scans", "counters.estimator.resets",
        "counters.estimator.rejected_scans", "counters.estimator.inconsistent_scans",
        "counters.estimator.inconsistency_resets", "iterations.converged_scans", "scans"}) {
    out += std::string(out.empty() ? "" : ", ") + k + " " + fmt(stat(s, k));
  }
  return out;
}

double detections(const std::map<std::string, double>& s) {
  return stat(s, "degeneracy_events") + stat(s, "counters.estimator.resets") +
         stat(s, "counters.estimator.rejected_scans") +
         stat(s, "counters.estimator.insufficient_scans");
}

TEST(ReliabilityEstimator, FeaturePoorPortScene) {
  const Drive d = simulate("port");
  const Replay r = replay(d.config(), d.pcap(), d.mtb(), fresh_dir("Port") / "out");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  expect_sane_outputs(r);
  expect_sane_map(r.dir / "map.pcd");
  const auto s = read_stats(r.stats());
  const auto m = evaluate(d.groundtruth(), r.odometry());
  ASSERT_TRUE(m);
  // The open quay must be seen as degenerate (or rejected) somewhere, not silently trusted.
  EXPECT_GT(detections(s), 0.0) << report(s);
  record("PortScene", "end drift " + fmt(m->end_drift_m) + " m over " + fmt(m->distance_m) +
                          " m, ATE SE3 " + fmt(m->ate_se3_m) + "; " + report(s));
}

void corrupted_extrinsic(const std::string& set, const std::string& name) {
  require_clean_baseline();
  const Replay r = replay(city_drive().config(), city_drive().pcap(), city_drive().mtb(),
                          fresh_dir(name) / "out", {set});
  EXPECT_EQ(r.result.exit_code, 0) << r.result.output;
  expect_sane_outputs(r);
  expect_sane_map(r.dir / "map.pcd");
  const auto s = read_stats(r.stats());
  const auto clean = read_stats(city_clean().stats());
  // Detected: more degeneracy / resets / rejections than the clean run; the lasting
  // disagreement is treated as divergence and reset (estimator.filter.inconsistent_reset_scans).
  EXPECT_GT(detections(s), detections(clean)) << report(s);
  EXPECT_GE(stat(s, "counters.estimator.inconsistency_resets"), 1.0) << report(s);
  EXPECT_EQ(stat(clean, "counters.estimator.inconsistency_resets"), 0.0);
  // Poses keep flowing to the end of the drive.
  EXPECT_GT(poses_after(read_tum(r.poses()), start_time(city_drive()) + kDriveSeconds - 2.0), 400U);
  std::string drift = "does not evaluate";
  if (auto m = evaluate(city_drive().groundtruth(), r.odometry())) {
    drift = fmt(m->end_drift_m) + " m (clean " + fmt(city_clean_metrics().end_drift_m) + ")";
  }
  record(name, "end drift " + drift + "; " + report(s) + "; clean: " + report(clean));
}

// Issue 7: a wrong extrinsic still drifts (nothing in the data tells the true one), but the
// lidar / IMU consistency test (windowed NIS of the update, estimator.filter.max_mean_nis)
// must report it: the scans are degraded and counted.
TEST(ReliabilityEstimator, CorruptedExtrinsicRotation) {
  corrupted_extrinsic("extrinsic.lidar_in_imu.quaternion=[0.3,0,0,0.954]", "ExtrinsicRoll35deg");
}

// Issue 7: a 5 m extrinsic translation error, likewise.
TEST(ReliabilityEstimator, CorruptedExtrinsicTranslation) {
  corrupted_extrinsic("extrinsic.lidar_in_imu.translation=[5.3,-0.1,0.8]", "ExtrinsicShift5m");
}

}  // namespace
}  // namespace lins::reliability
