// The pose the output stage publishes at IMU rate: the IMU body frame (FLU: x forward, y left,
// z up) in the gravity-aligned world frame (z up, origin at the first pose).
#pragma once

#include <array>
#include <cstdint>

#include "lins/common/pose_status.hpp"
#include "lins/common/time.hpp"

namespace lins::pipeline {

/// The tracking status (shared with the output predictor): lins::PoseStatus.
using lins::PoseStatus;
inline constexpr std::uint8_t kPoseStatusCount = 5;

[[nodiscard]] constexpr const char* to_string(PoseStatus s) noexcept {
  switch (s) {
    case PoseStatus::kInitializing:
      return "initializing";
    case PoseStatus::kTracking:
      return "tracking";
    case PoseStatus::kDegraded:
      return "degraded";
    case PoseStatus::kImuOnly:
      return "imu-only";
    case PoseStatus::kReset:
      return "reset";
  }
  return "unknown";
}

struct PoseSample {
  TimeNs time = 0;  ///< sensor clock (the IMU sample's time), ns since the epoch
  PoseStatus status = PoseStatus::kInitializing;
  std::uint8_t reset_counter = 0;                 ///< bumped on every jump: filter reset or snap (wraps)
  std::array<double, 3> position{};               ///< m, world
  std::array<double, 4> orientation{1, 0, 0, 0};  ///< w, x, y, z: world <- body
  std::array<double, 3> velocity{};               ///< m/s, world
  std::array<double, 3> angular_rate{};           ///< rad/s, body
  /// 6x6 covariance of (x, y, z, rx, ry, rz) (position in m, rotation error in rad),
  /// row-major upper triangle: (0,0) (0,1) .. (0,5) (1,1) .. (5,5).
  std::array<float, 21> covariance{};
  bool covariance_valid = false;
};

/// Index of element (row, col), row <= col, in a 21-element row-major upper triangle.
[[nodiscard]] constexpr int upper_triangle_index(int row, int col) noexcept {
  return row * 6 - row * (row - 1) / 2 + (col - row);
}

}  // namespace lins::pipeline
