// Test support: synthetic sequences (IMU + rendered scans + ground truth) and a driver that
// feeds them to LidarInertialOdometry the way the replay driver does, then scores the result.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "lins/core/config.hpp"
#include "lins/estimator/lidar_inertial_odometry.hpp"
#include "tests/estimator/synthetic_world.hpp"

namespace lins::estimator::test {

struct SequenceSpec {
  double duration_s = 5.0;
  double t_move = 1.2;
  double speed = 1.5;
  double wiggle = 1.0;  ///< scale of the lateral / vertical / attitude oscillations
  double imu_rate = 400.0;
  double accel_noise = 0.0;                              ///< white noise std per sample, m/s^2
  double gyro_noise = 0.0;                               ///< rad/s
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();  ///< added to every sample
  double range_noise = 0.01;
  std::uint32_t seed = 1;
};

struct Sequence {
  Trajectory trajectory;
  Eigen::Isometry3d lidar_in_body = Eigen::Isometry3d::Identity();
  std::int64_t base_ns = 1'700'000'000'000'000'000;
  std::vector<ImuSample> imu;
  std::vector<RenderedScan> scans;
};

/// The extrinsic used by the synthetic sensor rig: lidar yawed 90 deg, tilted, offset.
Eigen::Isometry3d rig_extrinsic();
ExtrinsicConfig to_config(const Eigen::Isometry3d& lidar_in_body);

Sequence make_sequence(const Scene& scene, const SequenceSpec& spec,
                       const Eigen::Isometry3d& lidar_in_body);

/// 6 s in the courtyard with IMU noise (0.02 m/s^2, 0.002 rad/s), the rig extrinsic; built once.
const Sequence& courtyard_sequence();

struct RunSummary {
  std::vector<OdometryResult> results;  ///< `deskewed` pointers are cleared
  double distance = 0.0;                ///< ground-truth path length since initialization
  double final_translation_error = 0.0;
  double final_rotation_error = 0.0;  ///< rad
  double max_translation_error = 0.0;
  std::uint32_t tracking = 0, degenerate = 0, resets = 0, initializing = 0;
};

/// Feeds IMU up to (and one sample past) each scan end, then the scan. `corrupt` may modify
/// IMU samples on the way in (fault injection).
template <typename Corrupt>
RunSummary run_lio(const Sequence& seq, LidarInertialOdometry& lio, Corrupt&& corrupt);
RunSummary run_lio(const Sequence& seq, LidarInertialOdometry& lio);

/// Scores results against ground truth (world = gravity-aligned, origin and yaw at init).
void score(const Sequence& seq, RunSummary& summary);

template <typename Corrupt>
RunSummary run_lio(const Sequence& seq, LidarInertialOdometry& lio, Corrupt&& corrupt) {
  RunSummary summary;
  std::size_t next_imu = 0;
  for (const RenderedScan& rs : seq.scans) {
    while (next_imu < seq.imu.size() && seq.imu[next_imu].time <= rs.scan.end_time) {
      ImuSample s = seq.imu[next_imu++];
      corrupt(s);
      lio.process_imu(s);
    }
    if (next_imu < seq.imu.size()) {  // one sample past the scan end
      ImuSample s = seq.imu[next_imu++];
      corrupt(s);
      lio.process_imu(s);
    }
    OdometryResult r = lio.process_scan(rs.scan);
    r.deskewed = nullptr;
    summary.results.push_back(r);
  }
  score(seq, summary);
  return summary;
}

}  // namespace lins::estimator::test
