// The estimator.* configuration keys onto the estimator's parameters.
#include "lins/estimator/estimator_params.hpp"

namespace lins::estimator {
namespace {

float narrow(double v) { return static_cast<float>(v); }

FeatureParams features_from_config(const EstimatorFeaturesConfig& c) {
  FeatureParams p;
  p.columns = c.columns;
  p.min_range = narrow(c.min_range);
  p.max_range = narrow(c.max_range);
  p.ground_max_elevation_deg = narrow(c.ground_max_elevation_deg);
  p.ground_max_slope_deg = narrow(c.ground_max_slope_deg);
  p.sensor_mount_angle_deg = narrow(c.sensor_mount_angle_deg);
  p.ground_column_stride = c.ground_column_stride;
  p.segment_theta_deg = narrow(c.segment_theta_deg);
  p.segment_min_points = c.segment_min_points;
  p.segment_valid_points = c.segment_valid_points;
  p.segment_valid_rings = c.segment_valid_rings;
  p.sectors = c.sectors;
  p.max_sharp = c.max_sharp;
  p.max_less_sharp = c.max_less_sharp;
  p.max_flat = c.max_flat;
  p.edge_threshold = narrow(c.edge_threshold);
  p.surf_threshold = narrow(c.surf_threshold);
  p.occlusion_gap = narrow(c.occlusion_gap);
  p.parallel_ratio = narrow(c.parallel_ratio);
  p.less_flat_voxel = narrow(c.less_flat_voxel);
  return p;
}

FilterParams filter_from_config(const EstimatorFilterConfig& c) {
  FilterParams p;
  p.max_iterations = c.max_iterations;
  p.converge_translation = c.converge_translation;
  p.converge_rotation = c.converge_rotation;
  p.lidar_noise_std = c.lidar_noise_std;
  p.huber_delta = c.huber_delta;
  p.max_residual = c.max_residual;
  p.neighbor_voxel = narrow(c.neighbor_voxel);
  p.max_neighbor_distance = narrow(c.max_neighbor_distance);
  p.plane_tolerance = c.plane_tolerance;
  p.edge_tolerance = c.edge_tolerance;
  p.research_distance = c.research_distance;
  p.min_correspondences = c.min_correspondences;
  p.degeneracy_min_eigen = c.degeneracy_min_eigen;
  p.lidar_update = c.lidar_update;
  p.init_velocity_std = c.init_velocity_std;
  p.init_velocity_std_moving = c.init_velocity_std_moving;
  p.init_accel_bias_std = c.init_accel_bias_std;
  p.init_gyro_bias_std = c.init_gyro_bias_std;
  p.init_gyro_bias_std_moving = c.init_gyro_bias_std_moving;
  p.init_gravity_std = c.init_gravity_std;
  p.init_gravity_std_moving = c.init_gravity_std_moving;
  p.max_speed = c.max_speed;
  p.max_step_translation = c.max_step_translation;
  p.max_rms_residual = c.max_rms_residual;
  p.max_covariance = c.max_covariance;
  p.consistency_window = c.consistency_window;
  p.max_mean_nis = c.max_mean_nis;
  p.inconsistent_reset_scans = c.inconsistent_reset_scans;
  return p;
}

InitParams init_from_config(const EstimatorInitConfig& c) {
  InitParams p;
  p.window_s = c.window_s;
  p.gravity = c.gravity;
  p.stationary_gyro_std = c.stationary_gyro_std;
  p.stationary_accel_std = c.stationary_accel_std;
  p.accel_bias = c.accel_bias;
  return p;
}

}  // namespace

EstimatorParams params_from_config(const EstimatorConfig& c) {
  EstimatorParams p;
  p.features = features_from_config(c.features);
  p.filter = filter_from_config(c.filter);
  p.init = init_from_config(c.init);
  p.covariance = c.covariance;
  p.max_scan_points = c.max_scan_points;
  p.imu_buffer = c.imu_buffer;
  p.max_imu_gap_s = c.max_imu_gap_s;
  return p;
}

}  // namespace lins::estimator
