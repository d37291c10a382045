// The estimator.* configuration keys: defaults equal the estimator's, a key set in the config
// changes what the LIO does, an out-of-range value is rejected naming the key; and the
// lidar / IMU consistency monitor's window arithmetic.
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "lins/core/config_loader.hpp"
#include "lins/estimator/consistency_monitor.hpp"
#include "lins/estimator/estimator_params.hpp"
#include "lins/estimator/lidar_inertial_odometry.hpp"
#include "tests/estimator/lio_harness.hpp"

namespace lins::estimator {
namespace {

TEST(EstimatorConfig, DefaultKeysGiveTheDefaultParameters) {
  EXPECT_EQ(params_from_config(default_config().estimator), EstimatorParams{});
}

TEST(EstimatorConfig, KeysReachTheParameters) {
  const Config c = default_config({"estimator.filter.max_iterations=2",
                                   "estimator.features.less_flat_voxel=0.4",
                                   "estimator.init.accel_bias=[0.1,0,-0.2]",
                                   "estimator.imu_buffer=1000",
                                   "estimator.covariance.point_correlation=9",
                                   "estimator.covariance.nis_scaling=false",
                                   "estimator.covariance.attitude_per_radian=0.002"});
  const EstimatorParams p = params_from_config(c.estimator);
  EXPECT_DOUBLE_EQ(p.covariance.point_correlation, 9.0);
  EXPECT_FALSE(p.covariance.nis_scaling);
  EXPECT_TRUE(p.covariance.residual_scaling);
  EXPECT_DOUBLE_EQ(p.covariance.attitude_per_radian, 0.002);
  EXPECT_EQ(p.filter.max_iterations, 2U);
  EXPECT_FLOAT_EQ(p.features.less_flat_voxel, 0.4F);
  EXPECT_DOUBLE_EQ(p.init.accel_bias[2], -0.2);
  EXPECT_EQ(p.imu_buffer, 1000U);
}

const test::Sequence& short_sequence() {
  static const test::Sequence seq = [] {
    test::SequenceSpec spec;
    spec.duration_s = 2.5;
    return test::make_sequence(test::courtyard_scene(), spec, test::rig_extrinsic());
  }();
  return seq;
}

test::RunSummary run_with(const std::vector<std::string>& overrides) {
  const test::Sequence& seq = short_sequence();
  Config c = default_config(overrides);
  c.extrinsic = test::to_config(seq.lidar_in_body);
  LidarInertialOdometry lio(c, test::vlp16_geometry());
  return test::run_lio(seq, lio);
}

TEST(EstimatorConfig, KeyInTheConfigChangesTheEstimator) {
  // Through LidarInertialOdometry(Config, geometry), as linsd builds it.
  const test::RunSummary base = run_with({});
  const test::RunSummary imu_only = run_with({"estimator.filter.lidar_update=false"});
  ASSERT_GT(base.tracking, 5U);
  EXPECT_EQ(imu_only.tracking, 0U);
  EXPECT_EQ(imu_only.degenerate, base.tracking + base.degenerate);
  const test::RunSummary one_iter = run_with({"estimator.filter.max_iterations=1"});
  for (const OdometryResult& r : one_iter.results) EXPECT_LE(r.iterations, 1U);
  // A covariance key changes the published covariance, never the pose.
  const test::RunSummary walk = run_with({"estimator.covariance.position_per_metre=1"});
  ASSERT_EQ(walk.results.size(), base.results.size());
  EXPECT_TRUE(walk.results.back().pose.matrix() == base.results.back().pose.matrix());
  EXPECT_GT(walk.results.back().pose_covariance(0, 0),
            base.results.back().pose_covariance(0, 0) + 0.5 * base.distance);
}

void expect_rejected(const std::string& set, const std::string& key) {
  try {
    static_cast<void>(default_config({set}));
    ADD_FAILURE() << set << " accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
  }
}

TEST(EstimatorConfig, OutOfRangeIsRejectedNamingTheKey) {
  expect_rejected("estimator.filter.max_iterations=0", "estimator.filter.max_iterations");
  expect_rejected("estimator.filter.lidar_noise_std=0", "estimator.filter.lidar_noise_std");
  expect_rejected("estimator.features.min_range=-1", "estimator.features.min_range");
  expect_rejected("estimator.init.accel_bias=[0,0,9]", "estimator.init.accel_bias");
  expect_rejected("estimator.filter.consistency_window=0", "estimator.filter.consistency_window");
  expect_rejected("estimator.covariance.point_correlation=0.5",
                  "estimator.covariance.point_correlation");
}

TEST(EstimatorConsistency, WindowedMeanNisPerDegreeOfFreedom) {
  ConsistencyMonitor m(3, 10.0);
  EXPECT_FALSE(m.add(60.0, 6));  // window not full yet
  EXPECT_FALSE(m.add(60.0, 6));
  EXPECT_DOUBLE_EQ(m.mean(), 10.0);
  EXPECT_FALSE(m.add(60.0, 6));  // full, mean 10: not above
  EXPECT_TRUE(m.add(66.0, 6));   // (60 + 60 + 66) / 18 > 10
  EXPECT_FALSE(m.add(0.0, 0));   // a scan without a test: (60 + 66) / 12 = 10.5
  EXPECT_DOUBLE_EQ(m.mean(), 10.5);
  EXPECT_FALSE(m.add(std::numeric_limits<double>::quiet_NaN(), 6));  // NaN carries no test
  EXPECT_DOUBLE_EQ(m.mean(), 11.0);
  m.clear();  // after a reset: 3 scans settle untested, then the window fills again
  EXPECT_DOUBLE_EQ(m.mean(), 0.0);
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(m.add(1000.0, 6));
  EXPECT_DOUBLE_EQ(m.mean(), 0.0);
  EXPECT_FALSE(m.add(60.0, 6));
  EXPECT_FALSE(m.add(60.0, 6));
  EXPECT_TRUE(m.add(66.0, 6));
}

}  // namespace
}  // namespace lins::estimator
