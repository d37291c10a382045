// A navigation state in the gravity-aligned world frame, and strapdown propagation of it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "lins/common/imu_types.hpp"
#include "lins/common/time.hpp"

namespace lins::fusion {

struct NavState {
  TimeNs time = 0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();            ///< IMU body origin in world, m
  Eigen::Vector3d v = Eigen::Vector3d::Zero();            ///< world velocity, m/s
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  ///< body-to-world rotation
  Eigen::Vector3d ba = Eigen::Vector3d::Zero();           ///< accelerometer bias, m/s^2
  Eigen::Vector3d bg = Eigen::Vector3d::Zero();           ///< gyro bias, rad/s
  Eigen::Vector3d g = Eigen::Vector3d(0, 0, -9.80665);    ///< gravity in world, m/s^2
};

/// Advances `s` from s.time to b.time with midpoint integration of samples a (at s.time) and b.
/// Rotation on SO(3) with the mean bias-corrected rate; acceleration averaged in the world frame
/// (nav::midpoint_step).
void propagate(NavState& s, const ImuSample& a, const ImuSample& b);

}  // namespace lins::fusion
