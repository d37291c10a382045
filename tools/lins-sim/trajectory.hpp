// The ground-truth motion of the IMU body frame (x forward, y left, z up) in the map frame
// (gravity-aligned, z up): the planar path driven with the speed profile, lifted onto the road
// elevation, with roll and pitch following the road slope plus suspension bumps (in space) and,
// optionally, high-frequency body vibration (in time, e.g. 30..100 Hz off-road). Position,
// velocity, acceleration, orientation and body angular rate are all evaluated in closed form, so
// the IMU signals are the exact derivatives of the ground truth.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "tools/lins-sim/planar_path.hpp"
#include "tools/lins-sim/speed_profile.hpp"
#include "tools/lins-sim/wave_field.hpp"

namespace lins::sim {

inline constexpr double kGravity = 9.80665;  ///< m/s^2, used for the specific force

/// amplitude * sin(omega t + phase).
struct Oscillation {
  double amplitude = 0.0;
  double omega = 0.0;  ///< rad/s
  double phase = 0.0;  ///< rad
};

/// Body vibration as sums of sines in time: a map-frame position offset (m) per axis and an
/// offset of the roll / pitch / yaw angles (rad). Empty = none.
struct BodyVibration {
  std::array<std::vector<Oscillation>, 3> linear;
  std::array<std::vector<Oscillation>, 3> angular;
  [[nodiscard]] bool empty() const noexcept;
};

struct VehicleBody {
  double imu_height = 1.0;  ///< IMU above the road surface, m
  WaveField bump_z;         ///< suspension heave, m
  WaveField bump_roll;      ///< rad
  WaveField bump_pitch;     ///< rad
  BodyVibration vibration;  ///< engine / track vibration in time
};

struct TrajectoryState {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();           ///< position in the map, m
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();       ///< body -> map rotation
  Eigen::Vector3d v = Eigen::Vector3d::Zero();           ///< velocity in the map, m/s
  Eigen::Vector3d a = Eigen::Vector3d::Zero();           ///< acceleration in the map, m/s^2
  Eigen::Vector3d omega_body = Eigen::Vector3d::Zero();  ///< angular rate in the body, rad/s
  Eigen::Vector3d euler = Eigen::Vector3d::Zero();       ///< roll, pitch, yaw (R = Rz Ry Rx), rad
  double s = 0.0;                                        ///< arc length, m

  /// What an ideal accelerometer measures: R^T (a - g), g = (0, 0, -kGravity).
  [[nodiscard]] Eigen::Vector3d specific_force() const {
    return R.transpose() * (a + Eigen::Vector3d(0.0, 0.0, kGravity));
  }
};

class Trajectory {
 public:
  Trajectory(PlanarPath path, SpeedProfile speed, const WaveField* road, VehicleBody body);

  /// The state at `t` seconds after the simulation start.
  [[nodiscard]] TrajectoryState at(double t) const noexcept;
  [[nodiscard]] const PlanarPath& path() const noexcept { return path_; }
  [[nodiscard]] const SpeedProfile& speed() const noexcept { return speed_; }

 private:
  PlanarPath path_;
  SpeedProfile speed_;
  const WaveField* road_;  ///< road elevation (owned by the scene), may be null = flat at 0
  VehicleBody body_;
};

/// R = Rz(yaw) Ry(pitch) Rx(roll).
[[nodiscard]] Eigen::Matrix3d rotation_from_euler(double roll, double pitch, double yaw) noexcept;
/// Body angular rate of ZYX Euler angles changing at (droll, dpitch, dyaw).
[[nodiscard]] Eigen::Vector3d body_rate_from_euler(const Eigen::Vector3d& euler,
                                                   const Eigen::Vector3d& euler_rate) noexcept;

}  // namespace lins::sim
