// Test support: a ray-cast synthetic scene (ground, walls, boxes, poles), a smooth analytic
// trajectory with exact IMU data, and VLP-16-like scans rendered with per-point motion.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <vector>

#include "lins/common/imu_types.hpp"
#include "lins/common/lidar_types.hpp"
#include "lins/common/scan.hpp"

namespace lins::estimator::test {

struct Box {
  Eigen::Vector3d center;
  Eigen::Vector3d half;
  double yaw = 0.0;
};
struct Pole {
  double x, y, radius, height;
};

struct Scene {
  bool ground = true;
  std::vector<Box> boxes;
  std::vector<Pole> poles;
  /// Range along unit direction d from origin o, or -1 when nothing is hit within max_range.
  [[nodiscard]] double raycast(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                               double max_range) const;
};

/// A walled courtyard with boxes and poles: constrains all six degrees of freedom.
Scene courtyard_scene();
/// Ground plane only (an "open port"): x, y and yaw are unobservable from the lidar.
Scene open_ground_scene();

/// f(t) = w(t) * (c0 + c1 (t - t0) + sum a sin(omega t + phi)), w a quintic smoothstep
/// from 0 at t0 to 1 at t0 + ramp: smooth and exactly differentiable.
struct Signal {
  double c0 = 0.0, c1 = 0.0;
  std::vector<Eigen::Vector3d> sines;  ///< (a, omega, phi)
  double t0 = 0.0, ramp = 1.0;
  void eval(double t, double& f, double& df, double& ddf) const;
};

struct Trajectory {
  Eigen::Vector3d origin{0.0, 0.0, 1.0};
  Signal x, y, z, roll, pitch, yaw;
  [[nodiscard]] Eigen::Isometry3d pose(double t) const;  ///< T_world_body
  [[nodiscard]] Eigen::Vector3d velocity(double t) const;
  /// Exact IMU reading (specific force and body rate) at t, optional bias.
  [[nodiscard]] ImuSample imu(double t, std::int64_t base_ns) const;
};

/// Gentle ground-vehicle motion (~1.5 m/s) starting at `t_move` after a stationary period.
Trajectory vehicle_trajectory(double t_move, double speed = 1.5, double wiggle = 1.0);

LidarGeometry vlp16_geometry();

struct RenderedScan {
  std::vector<LidarPoint> points;
  Scan scan;  ///< points span refers to `points` (fix up after copies with rebind())
  void rebind() { scan.points = std::span<LidarPoint>(points.data(), points.size()); }
};

struct RenderOptions {
  double range_noise_std = 0.0;
  double max_range = 100.0;
  std::uint32_t columns = 1808;
  double firing_period_s = 55.296e-6;
};

/// One revolution starting at t_start (seconds): lidar pose T_wb(t) * T_bl at each firing.
RenderedScan render_scan(const Scene& scene, const Trajectory& traj,
                         const Eigen::Isometry3d& lidar_in_body, const LidarGeometry& geometry,
                         double t_start, std::int64_t base_ns, std::uint64_t sequence,
                         const RenderOptions& options, std::mt19937& rng);

}  // namespace lins::estimator::test
