// The IMU sample the estimator consumes, after decoding and time resolution.
#pragma once

#include <array>
#include <cstdint>

#include "lins/common/time.hpp"

namespace lins {

struct ImuSample {
  TimeNs time = 0;                      ///< run clock
  std::array<double, 3> accel{};        ///< specific force, m/s^2, IMU body frame (includes gravity reaction: +9.81 z at rest, z up)
  std::array<double, 3> gyro{};         ///< angular rate, rad/s, IMU body frame
  std::uint32_t packet_counter = 0;     ///< unwrapped device counter
  std::uint32_t status_word = 0;        ///< device status bits (0 when not sent)
};

}  // namespace lins
