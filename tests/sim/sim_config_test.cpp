// config.yaml written by lins-sim loads with the project's own loader and carries the true
// extrinsic, IMU rate, noise and lidar model.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "lins/common/angles.hpp"
#include "lins/core/config_loader.hpp"
#include "tools/lins-sim/metadata.hpp"

namespace lins::sim {
namespace {

TEST(SimConfig, LoadsWithTheProjectLoaderAndHoldsTheTruth) {
  namespace fs = std::filesystem;
  const fs::path p =
      fs::temp_directory_path() / ("lins_sim_cfg_" + std::to_string(::getpid()) + ".yaml");
  for (const LidarModel m : {LidarModel::kVlp16, LidarModel::kVlp16HiRes, LidarModel::kRs16}) {
    SimOptions o;
    o.lidar = m;
    o.imu_rate_hz = 200.0;
    o.lidar_in_imu_rpy_deg = Eigen::Vector3d(2.0, -1.0, 4.0);
    std::ofstream(p) << make_config_yaml(o);
    const Config c = load_config(p, {});
    EXPECT_EQ(c.lidar.model, m);
    EXPECT_EQ(c.imu.rate_hz, 200.0);
    EXPECT_EQ(c.lidar.port, m == LidarModel::kRs16 ? 6699 : 2368);
    const Eigen::Isometry3d t = o.lidar_in_imu();
    const Eigen::Quaterniond q(t.linear());
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(c.extrinsic.translation[i], t.translation()[i], 1e-9);
    EXPECT_NEAR(c.extrinsic.quaternion[0], q.x(), 1e-9);
    EXPECT_NEAR(c.extrinsic.quaternion[1], q.y(), 1e-9);
    EXPECT_NEAR(c.extrinsic.quaternion[2], q.z(), 1e-9);
    EXPECT_NEAR(c.extrinsic.quaternion[3], q.w(), 1e-9);
    const ImuNoiseModel n = o.imu_noise_model();
    EXPECT_NEAR(c.imu.noise.accel_density, n.accel_density, 1e-9);
    EXPECT_NEAR(c.imu.noise.gyro_density, n.gyro_density, 1e-9);
    EXPECT_NEAR(c.imu.noise.accel_bias_walk, n.accel_bias_walk, 1e-12);
    EXPECT_NEAR(c.imu.noise.gyro_bias_walk, n.gyro_bias_walk, 1e-12);
    EXPECT_EQ(c.imu.baud, o.imu_baud());
  }
  fs::remove(p);
}

// --config-extrinsic-error-*: config.yaml holds the true extrinsic composed with exactly the
// requested error; the data (lidar_in_imu()) keep the true one.
TEST(SimConfig, CarriesTheTrueExtrinsicComposedWithTheRequestedError) {
  namespace fs = std::filesystem;
  const fs::path p =
      fs::temp_directory_path() / ("lins_sim_cfg_err_" + std::to_string(::getpid()) + ".yaml");
  SimOptions o;
  o.lidar_in_imu_rpy_deg = Eigen::Vector3d(0.5, 30.0, -4.0);
  o.lidar_in_imu_translation = Eigen::Vector3d(0.9, -0.3, 0.6);
  const Eigen::Isometry3d truth = o.lidar_in_imu();
  EXPECT_EQ(o.configured_lidar_in_imu().matrix(), truth.matrix());  // no error: the truth
  o.config_extrinsic_error_rpy_deg = Eigen::Vector3d(1.0, -1.0, 1.5);
  o.config_extrinsic_error_m = Eigen::Vector3d(0.05, -0.04, 0.05);
  EXPECT_EQ(o.lidar_in_imu().matrix(), truth.matrix());
  std::ofstream(p) << make_config_yaml(o);
  const Config c = load_config(p, {});
  const Eigen::Quaterniond q(c.extrinsic.quaternion[3], c.extrinsic.quaternion[0],
                             c.extrinsic.quaternion[1], c.extrinsic.quaternion[2]);
  const Eigen::Vector3d t(c.extrinsic.translation[0], c.extrinsic.translation[1],
                          c.extrinsic.translation[2]);
  const Eigen::Matrix3d r_err = (Eigen::AngleAxisd(1.5 * kDegToRad, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(-1.0 * kDegToRad, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(1.0 * kDegToRad, Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
  // The written (10-digit) quaternion: within 1e-9 of R_error * R_true.
  EXPECT_LT((q.toRotationMatrix() * truth.linear().transpose() - r_err).norm(), 1e-8);
  EXPECT_LT((t - truth.translation() - o.config_extrinsic_error_m).norm(), 1e-9);
  const double angle = Eigen::AngleAxisd(q.toRotationMatrix() * truth.linear().transpose()).angle();
  EXPECT_NEAR(angle, Eigen::AngleAxisd(r_err).angle(), 1e-8);
  EXPECT_GT(angle, 2.0 * kDegToRad);
  const std::string meta = make_meta_json(o, SimSummary{});
  EXPECT_NE(meta.find("\"configured_lidar_in_imu\""), std::string::npos);
  EXPECT_NE(meta.find("\"translation_m\": [0.05, -0.04, 0.05]"), std::string::npos);
  EXPECT_NE(meta.find("\"rpy_deg\": [1, -1, 1.5]"), std::string::npos);
  fs::remove(p);
}

}  // namespace
}  // namespace lins::sim
