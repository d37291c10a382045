// Helpers shared by the velodyne tests: synthetic packet specs and an independent point model.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

#include "drivers/velodyne/vlp16_encoder.hpp"

namespace lins::test {

/// A single-return spec: block azimuths start + step*b (mod 36000), distinct non-zero ranges.
inline Vlp16PacketSpec make_single_spec(std::uint16_t start, std::uint16_t step,
                                        std::uint8_t mode = vlp16_layout::kReturnStrongest) {
  Vlp16PacketSpec spec;
  spec.timestamp_us = 1'234'567'890U;
  spec.return_mode = mode;
  for (std::size_t b = 0; b < 12; ++b) {
    spec.azimuth_cdeg[b] = static_cast<std::uint16_t>((start + step * b) % 36000);
    for (std::size_t r = 0; r < 32; ++r) {
      spec.distance_raw[b][r] = static_cast<std::uint16_t>(1000 + 37 * b + 11 * r);  // 2..3.6 m
      spec.reflectivity[b][r] = static_cast<std::uint8_t>(b * 32 + r);
    }
  }
  return spec;
}

/// ROS-frame point of a return, computed directly from the manual's formulas (§1.7, §1.10).
struct ExpectedPoint {
  double x, y, z, azimuth_cdeg;
};
inline ExpectedPoint expected_point(double block_azimuth_cdeg, double step_cdeg, std::size_t record,
                                    std::uint16_t raw, double elevation_deg, double vo_m) {
  const double offset_us =
      2.304 * static_cast<double>(record % 16) + 55.296 * static_cast<double>(record / 16);
  const double az = block_azimuth_cdeg + step_cdeg * offset_us / 110.592;
  const double a = az / 100.0 * std::numbers::pi / 180.0;
  const double w = elevation_deg * std::numbers::pi / 180.0;
  const double d = raw * 0.002;
  return {d * std::cos(w) * std::cos(a), -d * std::cos(w) * std::sin(a), d * std::sin(w) + vo_m,
          std::fmod(az, 36000.0)};
}

}  // namespace lins::test
