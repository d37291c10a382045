// One simulation run: builds the world, fires the lidar and samples the IMU in receive-time
// order, and hands every datagram / IMU frame to a sink (the output files, or live playback).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "lins/common/lidar_types.hpp"
#include "lins/common/time.hpp"
#include "tools/lins-sim/faults.hpp"
#include "tools/lins-sim/imu_errors.hpp"
#include "tools/lins-sim/imu_model.hpp"
#include "tools/lins-sim/imu_stream.hpp"
#include "tools/lins-sim/lidar_spec.hpp"
#include "tools/lins-sim/lidar_stream.hpp"
#include "tools/lins-sim/scene_catalog.hpp"
#include "tools/lins-sim/sim_world.hpp"

namespace lins::sim {

inline constexpr TimeNs kDefaultStartTime = 1'717'229'700LL * kNsPerSec;  ///< 2024-06-01T08:15:00Z

struct SimOptions {
  SceneKind scene = SceneKind::kCity;
  double seconds = 60.0;
  std::uint64_t seed = 1;                   ///< the drive: speeds, suspension, noise, faults
  std::optional<std::uint64_t> world_seed;  ///< scene layout and road (default: seed)
  std::optional<double> still_s;            ///< at rest before driving off (default: scene's)
  double start_speed_mps = 0.0;             ///< > 0: start mid-drive at this speed
  LidarModel lidar = LidarModel::kVlp16;
  bool dual_return = false;
  double imu_rate_hz = 400.0;
  TimeNs start_time = kDefaultStartTime;
  Eigen::Vector3d lidar_in_imu_translation{0.3, -0.1, 0.8};  ///< m
  Eigen::Vector3d lidar_in_imu_rpy_deg{1.5, -2.0, 3.0};      ///< roll, pitch, yaw
  /// config.yaml carries the true extrinsic composed with this error (configured_lidar_in_imu).
  Eigen::Vector3d config_extrinsic_error_rpy_deg = Eigen::Vector3d::Zero();
  Eigen::Vector3d config_extrinsic_error_m = Eigen::Vector3d::Zero();
  TimeNs lidar_time_offset = 0;  ///< lidar stamps = true time + this (LidarStreamOptions)
  bool lidar_noise = true;       ///< range noise and random dropouts
  bool imu_noise = true;         ///< white noise, turn-on bias and bias walk
  ImuErrorMode imu_errors = ImuErrorMode::kIdealBias;  ///< kNone implies imu_noise false
  std::optional<double> imu_scale_error_max;           ///< fraction; overrides the mode's
  std::optional<double> imu_misalignment_max_rad;      ///< overrides the mode's
  FaultOptions faults;
  std::string command_line;  ///< recorded in meta.json

  [[nodiscard]] Eigen::Isometry3d lidar_in_imu() const;
  /// What config.yaml says: rotation R_error * R_true (R_error = Rz Ry Rx of the error angles,
  /// in the IMU frame), translation t_true + error_m.
  [[nodiscard]] Eigen::Isometry3d configured_lidar_in_imu() const;
  [[nodiscard]] bool has_config_extrinsic_error() const noexcept {
    return !config_extrinsic_error_rpy_deg.isZero(0.0) || !config_extrinsic_error_m.isZero(0.0);
  }
  [[nodiscard]] std::uint64_t scene_seed() const noexcept { return world_seed.value_or(seed); }
  [[nodiscard]] WorldOptions world_options() const;
  [[nodiscard]] LidarSensorSpec lidar_spec() const;
  [[nodiscard]] ImuNoiseModel imu_noise_model() const;
  [[nodiscard]] ImuErrorSpec imu_error_spec() const;
  /// The true errors beyond the noise model, drawn from the seed.
  [[nodiscard]] ImuErrorModel imu_error_model() const;
  /// Lowest standard baud that carries the IMU frames at the chosen rate.
  [[nodiscard]] std::uint32_t imu_baud() const;
};

/// Receives the run's outputs in receive-time order.
class SimSink {
 public:
  virtual ~SimSink() = default;
  virtual void on_datagram(const Datagram& d) = 0;
  /// Every IMU sample, including dropped ones (`frame.dropped`): the ground truth is written
  /// at IMU rate regardless of faults.
  virtual void on_imu(const ImuFrame& frame) = 0;
};

struct SimSummary {
  LidarStreamStats lidar;
  std::uint64_t rays = 0;
  std::uint64_t imu_samples = 0;
  std::uint64_t imu_frames_sent = 0;
  double distance_m = 0.0;
  double max_speed_mps = 0.0;
  double start_end_distance_m = 0.0;  ///< loop closure: final position to first position
  double closest_return_m = 0.0;      ///< after the first 20 s, the closest approach to the start
  Eigen::Vector3d first_position = Eigen::Vector3d::Zero();  ///< map frame
  double first_speed_mps = 0.0;
  double rest_s = 0.0;              ///< at rest before driving off (plan time)
  double drive_start_time_s = 0.0;  ///< plan time of the first sample (> 0: started mid-drive)
  Eigen::Vector3d accel_bias0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_end = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_end = Eigen::Vector3d::Zero();
  std::size_t primitives = 0;
  int laps = 0;
  double loop_length_m = 0.0;
  double wall_seconds = 0.0;
  FaultLog faults;
};

/// Runs the whole simulation into `sink`.
[[nodiscard]] SimSummary run_simulation(const SimOptions& options, SimSink& sink);

}  // namespace lins::sim
