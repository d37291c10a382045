// config.yaml written by lins-sim loads with the project's own loader and carries the true
// extrinsic, IMU rate, noise and lidar model.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "lins/core/config_loader.hpp"
#include "tools/lins-sim/metadata.hpp"

namespace lins::sim {
namespace {

TEST(SimConfig, LoadsWithTheProjectLoaderAndHoldsTheTruth) {
  namespace fs = std::filesystem;
  const fs::path p =
      fs::temp_directory_path() / ("lins_sim_cfg_" + std::to_string(::getpid()) + ".yaml");
  for (const LidarModel m : {LidarModel::kVlp16, LidarModel::kRs16}) {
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

}  // namespace
}  // namespace lins::sim
