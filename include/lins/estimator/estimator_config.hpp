// The `estimator.*` section of the run configuration (included by lins/core/config.hpp). Plain
// std types, SI units, the same defaults as EstimatorParams (estimator_params.hpp);
// lins::estimator::params_from_config() maps it onto the estimator's parameters.
#pragma once

#include <array>
#include <cstdint>

// Aligned one-line doc comments: not reformatted.
// clang-format off
namespace lins {

struct EstimatorFeaturesConfig {
  std::uint32_t columns = 0;              ///< estimator.features.columns: range-image width (0 = from the lidar geometry)
  double min_range = 0.5;                 ///< estimator.features.min_range, m
  double max_range = 120.0;               ///< estimator.features.max_range, m
  double ground_max_elevation_deg = 0.0;  ///< estimator.features.ground_max_elevation_deg, deg
  double ground_max_slope_deg = 10.0;     ///< estimator.features.ground_max_slope_deg, deg
  double sensor_mount_angle_deg = 0.0;    ///< estimator.features.sensor_mount_angle_deg, deg
  std::uint32_t ground_column_stride = 5; ///< estimator.features.ground_column_stride
  double segment_theta_deg = 60.0;        ///< estimator.features.segment_theta_deg, deg
  std::uint32_t segment_min_points = 30;  ///< estimator.features.segment_min_points
  std::uint32_t segment_valid_points = 5; ///< estimator.features.segment_valid_points
  std::uint32_t segment_valid_rings = 3;  ///< estimator.features.segment_valid_rings
  std::uint32_t sectors = 6;              ///< estimator.features.sectors per ring
  std::uint32_t max_sharp = 2;            ///< estimator.features.max_sharp per sector
  std::uint32_t max_less_sharp = 20;      ///< estimator.features.max_less_sharp per sector
  std::uint32_t max_flat = 4;             ///< estimator.features.max_flat per sector
  double edge_threshold = 0.1;            ///< estimator.features.edge_threshold (curvature)
  double surf_threshold = 0.1;            ///< estimator.features.surf_threshold (curvature)
  double occlusion_gap = 0.3;             ///< estimator.features.occlusion_gap, m
  double parallel_ratio = 0.02;           ///< estimator.features.parallel_ratio
  double less_flat_voxel = 0.2;           ///< estimator.features.less_flat_voxel, m

  bool operator==(const EstimatorFeaturesConfig&) const = default;
};

struct EstimatorFilterConfig {
  std::uint32_t max_iterations = 5;         ///< estimator.filter.max_iterations
  double converge_translation = 1e-3;       ///< estimator.filter.converge_translation, m
  double converge_rotation = 1e-4;          ///< estimator.filter.converge_rotation, rad
  double lidar_noise_std = 0.05;            ///< estimator.filter.lidar_noise_std, m
  double huber_delta = 0.1;                 ///< estimator.filter.huber_delta, m
  double max_residual = 1.0;                ///< estimator.filter.max_residual, m
  double neighbor_voxel = 1.0;              ///< estimator.filter.neighbor_voxel, m
  double max_neighbor_distance = 1.0;       ///< estimator.filter.max_neighbor_distance, m
  double plane_tolerance = 0.05;            ///< estimator.filter.plane_tolerance, m
  double edge_tolerance = 0.05;             ///< estimator.filter.edge_tolerance, m
  double research_distance = 0.05;          ///< estimator.filter.research_distance, m
  std::uint32_t min_correspondences = 30;   ///< estimator.filter.min_correspondences
  double degeneracy_min_eigen = 400.0;      ///< estimator.filter.degeneracy_min_eigen, 1/m^2
  bool lidar_update = true;                 ///< estimator.filter.lidar_update
  double init_velocity_std = 0.05;          ///< estimator.filter.init_velocity_std, m/s
  double init_velocity_std_moving = 2.0;    ///< estimator.filter.init_velocity_std_moving, m/s
  double init_accel_bias_std = 0.05;        ///< estimator.filter.init_accel_bias_std, m/s^2
  double init_gyro_bias_std = 0.002;        ///< estimator.filter.init_gyro_bias_std, rad/s
  double init_gyro_bias_std_moving = 0.01;  ///< estimator.filter.init_gyro_bias_std_moving, rad/s
  double init_gravity_std = 0.05;           ///< estimator.filter.init_gravity_std, m/s^2
  double init_gravity_std_moving = 0.2;     ///< estimator.filter.init_gravity_std_moving, m/s^2
  double max_speed = 40.0;                  ///< estimator.filter.max_speed, m/s
  double max_step_translation = 5.0;        ///< estimator.filter.max_step_translation, m
  double max_rms_residual = 0.5;            ///< estimator.filter.max_rms_residual, m
  double max_covariance = 1e4;              ///< estimator.filter.max_covariance
  std::uint32_t consistency_window = 20;    ///< estimator.filter.consistency_window, scans
  double max_mean_nis = 5.0;                ///< estimator.filter.max_mean_nis (per degree of freedom)
  std::uint32_t inconsistent_reset_scans = 20;  ///< estimator.filter.inconsistent_reset_scans

  bool operator==(const EstimatorFilterConfig&) const = default;
};

struct EstimatorInitConfig {
  double window_s = 1.0;                            ///< estimator.init.window_s, s
  double gravity = 9.81;                            ///< estimator.init.gravity, m/s^2
  double stationary_gyro_std = 0.01;                ///< estimator.init.stationary_gyro_std, rad/s
  double stationary_accel_std = 0.05;               ///< estimator.init.stationary_accel_std, m/s^2
  std::array<double, 3> accel_bias{0.0, 0.0, 0.0};  ///< estimator.init.accel_bias, m/s^2

  bool operator==(const EstimatorInitConfig&) const = default;
};

/// The published pose covariance (issue 17; docs/accuracy.md "Honest covariance"). Only what is
/// published changes: the filter's own covariance, and so every estimate, is untouched.
/// The estimator uses this struct itself (estimator::CovarianceParams), with no copy.
struct EstimatorCovarianceConfig {
  /// estimator.covariance.point_correlation: N / N_eff, the lidar points per independent one
  /// (neighbouring residuals share the surface, the deskew and the extrinsic); the lidar
  /// information of a scan is divided by it (>= 1). Defaults fitted on the accuracy bench's dev
  /// set only (docs/accuracy.md).
  double point_correlation = 4.0;
  /// estimator.covariance.residual_scaling: divide the lidar information by the reduced
  /// chi-square of the scan's residuals when it is above 1 (the real noise is larger than
  /// estimator.filter.lidar_noise_std).
  bool residual_scaling = true;
  /// estimator.covariance.nis_scaling: divide it by the mean NIS per degree of freedom of the
  /// consistency window when above 1 (lidar and IMU disagree more than their covariances say).
  bool nis_scaling = true;
  /// Unmodelled errors (extrinsic, time offset, deskew) as random walks of the increment:
  double position_per_metre = 0.01;   ///< estimator.covariance.position_per_metre, m^2 per m
  double attitude_per_metre = 3e-6;   ///< estimator.covariance.attitude_per_metre, rad^2 per m
  double attitude_per_radian = 1e-4;  ///< estimator.covariance.attitude_per_radian, rad^2 per rad

  bool operator==(const EstimatorCovarianceConfig&) const = default;
};

struct EstimatorConfig {
  EstimatorFeaturesConfig features;
  EstimatorFilterConfig filter;
  EstimatorInitConfig init;
  EstimatorCovarianceConfig covariance;
  std::uint32_t max_scan_points = 80'000;  ///< estimator.max_scan_points
  std::uint32_t imu_buffer = 4096;         ///< estimator.imu_buffer, samples
  double max_imu_gap_s = 0.05;             ///< estimator.max_imu_gap_s, s

  bool operator==(const EstimatorConfig&) const = default;
};

}  // namespace lins
// clang-format on
