// Tuning of the LIO module (feature extraction + robocentric iterated ESKF). An aggregate with
// defaults; the run configuration's `estimator.*` keys (names in the comments, schema in
// src/core/config_keys.cpp) map onto it through params_from_config().
#pragma once

#include <array>
#include <cstdint>

#include "lins/estimator/estimator_config.hpp"

namespace lins::estimator {

/// Feature extraction (LeGO-LOAM range image, ground, segmentation; LOAM curvature features).
struct FeatureParams {
  std::uint32_t columns =
      0;  ///< estimator.features.columns: range-image width (0 = from LidarGeometry period/rpm)
  float min_range = 0.5F;   ///< estimator.features.min_range, m
  float max_range = 120.F;  ///< estimator.features.max_range, m
  float ground_max_elevation_deg =
      0.F;  ///< estimator.features.ground_max_elevation_deg: rings below this are ground candidates
  float ground_max_slope_deg = 10.F;   ///< estimator.features.ground_max_slope_deg
  float sensor_mount_angle_deg = 0.F;  ///< estimator.features.sensor_mount_angle_deg
  std::uint32_t ground_column_stride =
      5;  ///< estimator.features.ground_column_stride: keep every n-th ground column
  float segment_theta_deg = 60.F;  ///< estimator.features.segment_theta_deg: LeGO angle criterion
  std::uint32_t segment_min_points =
      30;  ///< estimator.features.segment_min_points: always-valid cluster size
  std::uint32_t segment_valid_points =
      5;  ///< estimator.features.segment_valid_points: with segment_valid_rings rings
  std::uint32_t segment_valid_rings = 3;  ///< estimator.features.segment_valid_rings
  std::uint32_t sectors = 6;              ///< estimator.features.sectors per ring
  std::uint32_t max_sharp = 2;            ///< estimator.features.max_sharp per sector
  std::uint32_t max_less_sharp =
      20;                        ///< estimator.features.max_less_sharp per sector (includes sharp)
  std::uint32_t max_flat = 4;    ///< estimator.features.max_flat per sector
  float edge_threshold = 0.1F;   ///< estimator.features.edge_threshold (curvature)
  float surf_threshold = 0.1F;   ///< estimator.features.surf_threshold (curvature)
  float occlusion_gap = 0.3F;    ///< estimator.features.occlusion_gap, m
  float parallel_ratio = 0.02F;  ///< estimator.features.parallel_ratio: beam-parallel rejection
  float less_flat_voxel = 0.2F;  ///< estimator.features.less_flat_voxel, m

  bool operator==(const FeatureParams&) const = default;
};

/// The iterated ESKF.
struct FilterParams {
  std::uint32_t max_iterations = 5;    ///< estimator.filter.max_iterations
  double converge_translation = 1e-3;  ///< estimator.filter.converge_translation, m
  double converge_rotation = 1e-4;     ///< estimator.filter.converge_rotation, rad
  double lidar_noise_std = 0.05;       ///< estimator.filter.lidar_noise_std, m (M_k)
  double huber_delta = 0.1;            ///< estimator.filter.huber_delta, m (robust weight)
  double max_residual = 1.0;           ///< estimator.filter.max_residual, m (correspondence gate)
  float neighbor_voxel = 1.0F;         ///< estimator.filter.neighbor_voxel, m (voxel hash cell)
  float max_neighbor_distance = 1.0F;  ///< estimator.filter.max_neighbor_distance, m
  double plane_tolerance = 0.05;       ///< estimator.filter.plane_tolerance, m (planarity check)
  double edge_tolerance = 0.05;        ///< estimator.filter.edge_tolerance, m (line check)
  double research_distance =
      0.05;  ///< estimator.filter.research_distance, m: a feature moved more than this between
             ///< iterations is matched again (0 = search at every iteration)
  std::uint32_t min_correspondences = 30;  ///< estimator.filter.min_correspondences
  double degeneracy_min_eigen =
      400.0;                 ///< estimator.filter.degeneracy_min_eigen (information eigenvalue)
  bool lidar_update = true;  ///< estimator.filter.lidar_update (false: IMU only, tests)
  // Initial standard deviations of the error state.
  double init_velocity_std = 0.05;  ///< estimator.filter.init_velocity_std, m/s (stationary start)
  double init_velocity_std_moving = 2.0;    ///< estimator.filter.init_velocity_std_moving, m/s
  double init_accel_bias_std = 0.05;        ///< estimator.filter.init_accel_bias_std, m/s^2
  double init_gyro_bias_std = 0.002;        ///< estimator.filter.init_gyro_bias_std, rad/s
  double init_gyro_bias_std_moving = 0.01;  ///< estimator.filter.init_gyro_bias_std_moving, rad/s
  double init_gravity_std = 0.05;           ///< estimator.filter.init_gravity_std, m/s^2
  double init_gravity_std_moving = 0.2;     ///< estimator.filter.init_gravity_std_moving, m/s^2
  // Divergence detection.
  double max_speed = 40.0;            ///< estimator.filter.max_speed, m/s
  double max_step_translation = 5.0;  ///< estimator.filter.max_step_translation, m per scan
  double max_rms_residual = 0.5;      ///< estimator.filter.max_rms_residual, m
  double max_covariance = 1e4;        ///< estimator.filter.max_covariance (any diagonal entry)
  /// Lidar / IMU consistency: the NIS of the update (UpdateReport::nis) per degree of freedom,
  /// averaged over the last consistency_window scans, above max_mean_nis = inconsistent (a
  /// wrong extrinsic, a miscalibrated IMU): those scans are reported degraded.
  std::uint32_t consistency_window = 20;  ///< estimator.filter.consistency_window, scans
  double max_mean_nis = 5.0;              ///< estimator.filter.max_mean_nis
  /// After this many inconsistent scans with no consistent one between them (scans without a
  /// test do not count either way) the filter is treated as diverged and reset:
  /// the biases go back to those of the last scan that passed the test and the covariance to
  /// its start value (0 = never; estimator.filter.inconsistent_reset_scans).
  std::uint32_t inconsistent_reset_scans = 20;

  bool operator==(const FilterParams&) const = default;
};

/// Start-up from IMU data (Sect. III-C.5).
struct InitParams {
  double window_s = 1.0;               ///< estimator.init.window_s: IMU averaging window
  double gravity = 9.81;               ///< estimator.init.gravity, m/s^2
  double stationary_gyro_std = 0.01;   ///< estimator.init.stationary_gyro_std, rad/s
  double stationary_accel_std = 0.05;  ///< estimator.init.stationary_accel_std, m/s^2
  std::array<double, 3> accel_bias{0.0, 0.0,
                                   0.0};  ///< estimator.init.accel_bias (off-line calibration)

  bool operator==(const InitParams&) const = default;
};

/// The published pose covariance (issue 17): how the filter's optimistic increment covariance
/// is made to bound the real error. The filter's own covariance (its gain, every estimate) is
/// not changed; see published_covariance.hpp.
using CovarianceParams = EstimatorCovarianceConfig;  // the config struct itself (estimator_config.hpp)

struct EstimatorParams {
  FeatureParams features;
  FilterParams filter;
  InitParams init;
  CovarianceParams covariance;
  std::uint32_t max_scan_points =
      80'000;                       ///< estimator.max_scan_points: points per scan the buffers hold
  std::uint32_t imu_buffer = 4096;  ///< estimator.imu_buffer: IMU samples kept between scans
  double max_imu_gap_s = 0.05;      ///< estimator.max_imu_gap_s: larger gaps are counted

  bool operator==(const EstimatorParams&) const = default;
};

/// The estimator.* section of the run configuration as parameters (floats narrowed).
[[nodiscard]] EstimatorParams params_from_config(const EstimatorConfig& c);

}  // namespace lins::estimator
