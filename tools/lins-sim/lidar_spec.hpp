// What the simulator needs to know about a spinning 16-beam lidar: beam elevations and offsets
// in packet order, firing timing, rotation speed, range limits, noise, and the UDP addresses a
// real unit sends from and to.
#pragma once

#include <array>
#include <cstdint>

#include "lins/common/lidar_types.hpp"

namespace lins::sim {

struct LidarSensorSpec {
  LidarModel model = LidarModel::kVlp16;
  bool dual = false;
  std::array<double, 16> elevation_rad{};  ///< per laser, packet (firing) order
  std::array<double, 16>
      vertical_offset_m{};                 ///< VLP-16: added to z after the spherical conversion
  double horizontal_offset_m = 0.0;        ///< RS-16 lens centre offset Rx along the beam azimuth
  std::int32_t firing_ns = 2'304;          ///< between lasers of one sequence
  std::int32_t sequence_ns = 55'296;       ///< between firing sequences
  std::int32_t sequences_per_packet = 24;  ///< firing sequences covered by one data packet
  double rpm = 600.0;
  double distance_unit_m = 0.002;  ///< LSB of the distance field
  double min_range_m = 0.4;
  double max_range_m = 100.0;
  double range_sigma_m = 0.015;        ///< 1-sigma range noise
  double dropout_probability = 0.002;  ///< random missing returns (plus range/reflectivity falloff)
  std::uint32_t sensor_ip = 0xC0A801C9;  ///< 192.168.1.201
  std::uint32_t host_ip = 0xC0A8014D;    ///< 192.168.1.77
  std::uint16_t data_port = 2368;
  std::uint16_t aux_port = 8308;

  [[nodiscard]] std::int64_t packet_period_ns() const noexcept {
    return static_cast<std::int64_t>(sequences_per_packet) * sequence_ns;
  }
};

/// VLP-16 or Puck Hi-Res (`model` kVlp16HiRes: -10..+10 deg) with the factory calibration of
/// the project's Velodyne driver, strongest or dual return.
[[nodiscard]] LidarSensorSpec vlp16_spec(bool dual, LidarModel model = LidarModel::kVlp16);
/// RS-LiDAR-16 with nominal angles (wire-formats.md §2.5), 0.5 cm resolution, standard timing.
[[nodiscard]] LidarSensorSpec rs16_spec(bool dual);
/// The spec of any supported model.
[[nodiscard]] LidarSensorSpec lidar_sensor_spec(LidarModel model, bool dual);

}  // namespace lins::sim
