// The run configuration: an aggregate with sane defaults (SI units). Loaded from YAML by
// load_config() (config_loader.hpp); every key can be overridden with --set key=value.
// Key names are part of the interface (tools, tests and users refer to them).
// Adding a field: add it here with its default, then one line in src/core/config_keys.cpp
// (docs/config.md). A new section (estimator.*, mapping.*, ...) is a new member struct here.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "lins/common/lidar_types.hpp"
#include "lins/common/realtime_settings.hpp"
#include "lins/estimator/estimator_config.hpp"

// Aligned one-line doc comments: not reformatted.
// clang-format off
namespace lins {

struct LidarConfig {
  LidarModel model = LidarModel::kVlp16;          ///< lidar.model: vlp16 | vlp16_hires | rs16 (wins over the packet byte)
  std::string bind_address = "0.0.0.0";           ///< lidar.bind_address
  std::uint16_t port = 2368;                      ///< lidar.port: data (Velodyne 2368, RS-16 MSOP 6699; the model's unless given)
  std::uint16_t aux_port = 8308;                  ///< lidar.aux_port: Velodyne position 8308, RS-16 DIFOP 7788 (the model's unless given)
  std::string sensor_address = "192.168.1.201";   ///< lidar.sensor_address: the only source accepted ("" = any; RS-16 default .200)
  double min_range = 0.4;                         ///< lidar.min_range, m
  double max_range = 130.0;                       ///< lidar.max_range, m
  double cut_azimuth_deg = 0.0;                   ///< lidar.cut_azimuth_deg: revolution boundary, deg [0,360)
  std::uint32_t max_columns = 4000;               ///< lidar.max_columns: firings per revolution the pool is sized for
  std::uint32_t scan_pool_size = 8;               ///< lidar.scan_pool_size: scan buffers allocated at start-up
  std::uint32_t receive_buffer_bytes = 4u << 20;  ///< lidar.receive_buffer_bytes: SO_RCVBUF request
  std::vector<double> vertical_angles_deg;        ///< lidar.vertical_angles_deg: RS-16 fallback (packet order), empty = nominal
  double rs16_distance_resolution = 0.005;        ///< lidar.rs16_distance_resolution, m per LSB (0.005 or 0.01)
  std::uint32_t max_returns = 2;                  ///< lidar.max_returns: returns per firing the pool is sized for (1|2)
  double max_scan_duration_s = 0.3;               ///< lidar.max_scan_duration_s: force a cut after this, s (> 1 rev at 300 rpm)
  double max_clock_offset_s = 0.25;               ///< lidar.max_clock_offset_s: |sensor - receive| above this = not GPS locked, s
  double max_packet_rate_factor = 1.5;            ///< lidar.max_packet_rate_factor: x the model's physical packet rate before packets are rejected
  double integrity_hold_s = 1.0;                  ///< lidar.integrity_hold_s: scans stay flagged (degraded) this long after a rejected packet, s

  bool operator==(const LidarConfig&) const = default;
};

/// The RS-LiDAR-16's factory network settings (its user guide): what `lidar.model: rs16` takes
/// for the keys the configuration does not give.
[[nodiscard]] inline LidarConfig rs16_factory_defaults() {
  LidarConfig c;
  c.model = LidarModel::kRs16;
  c.port = 6699;
  c.aux_port = 7788;
  c.sensor_address = "192.168.1.200";
  return c;
}

struct ImuNoise {
  double accel_density = 0.0014;      ///< imu.noise.accel_density, m/s^2/sqrt(Hz) (MTi-G-710: 60 ug/sqrt(Hz))
  double gyro_density = 1.7e-4;       ///< imu.noise.gyro_density, rad/s/sqrt(Hz) (0.01 deg/s/sqrt(Hz))
  double accel_bias_walk = 1.0e-4;    ///< imu.noise.accel_bias_walk, m/s^3/sqrt(Hz)
  double gyro_bias_walk = 1.0e-5;     ///< imu.noise.gyro_bias_walk, rad/s^2/sqrt(Hz)

  bool operator==(const ImuNoise&) const = default;
};

struct ImuConfig {
  std::string device = "/dev/ttyUSB0";  ///< imu.device
  std::uint32_t baud = 115200;          ///< imu.baud
  double rate_hz = 400.0;               ///< imu.rate_hz: configured output rate
  bool configure_device = true;         ///< imu.configure_device: send GoToConfig/SetOutputConfiguration/GoToMeasurement
  double clock_segment_s = 1.0;         ///< imu.clock_segment_s: offset-estimator segment (min per segment), s
  std::uint32_t clock_segments = 16;    ///< imu.clock_segments: segments in the drift fit (history = product)
  double clock_jump_s = 0.5;            ///< imu.clock_jump_s: offset change treated as a device reset / clock step, s
  double max_acceleration = 16.0 * 9.80665;          ///< imu.max_acceleration, m/s^2: larger |component| = not a measurement (MTi +-16 g)
  double max_angular_rate = 34.906585039886591;      ///< imu.max_angular_rate, rad/s: larger |component| = not a measurement (MTi +-2000 deg/s)
  ImuNoise noise;

  bool operator==(const ImuConfig&) const = default;
};

struct ExtrinsicConfig {
  std::array<double, 3> translation{0.0, 0.0, 0.0};          ///< extrinsic.lidar_in_imu.translation [x,y,z] m
  std::array<double, 4> quaternion{0.0, 0.0, 0.0, 1.0};      ///< extrinsic.lidar_in_imu.quaternion [x,y,z,w]

  bool operator==(const ExtrinsicConfig&) const = default;
};

/// One entry of output.streams: a UDP destination or a serial device, its format and rate.
struct OutputStreamConfig {
  std::string destination;       ///< host:port / [v6]:port (unicast or multicast) ... or
  std::string serial;            ///< ... a serial device (exactly one of the two)
  std::uint32_t baud = 57600;    ///< bit/s, serial only (8N1: baud / 10 bytes/s)
  std::string format = "linsd";  ///< linsd | mavlink
  double rate_hz = 0.0;          ///< Hz, 0 = every IMU sample; else evenly decimated to this rate

  bool operator==(const OutputStreamConfig&) const = default;
};
inline constexpr std::size_t kMaxOutputStreams = 8;

struct OutputConfig {
  std::string destination = "127.0.0.1:9870";  ///< output.destination host:port (one-stream shorthand)
  std::string format = "linsd";                ///< output.format: linsd | mavlink (one-stream shorthand)
  std::vector<OutputStreamConfig> streams;     ///< output.streams: [] = the one stream above

  bool operator==(const OutputConfig&) const = default;
};

/// The streams the daemon sends: output.streams, or the one stream output.destination /
/// output.format at every IMU sample when output.streams is empty.
[[nodiscard]] inline std::vector<OutputStreamConfig> effective_output_streams(const OutputConfig& o) {
  if (!o.streams.empty()) return o.streams;
  OutputStreamConfig s;
  s.destination = o.destination;
  s.format = o.format;
  return {s};
}

struct MavlinkConfig {
  std::uint8_t system_id = 1;       ///< mavlink.system_id: the vehicle's (autopilot's) system id
  std::uint8_t component_id = 197;  ///< mavlink.component_id: MAV_COMP_ID_VISUAL_INERTIAL_ODOMETRY

  bool operator==(const MavlinkConfig&) const = default;
};

struct MappingConfig {
  bool enabled = true;              ///< mapping.enabled: map-refined odometry (MRO) stage on
  bool loop_closure = false;        ///< mapping.loop_closure: close loops on revisits
  double local_radius = 80.0;       ///< mapping.local_radius, m: local map kept around the vehicle
  double keyframe_distance = 1.0;   ///< mapping.keyframe_distance, m between map keyframes
  double keyframe_angle_deg = 8.6;  ///< mapping.keyframe_angle_deg, deg between map keyframes
  std::string map_path = "map.pcd"; ///< mapping.map_path: where `linsd run` saves the map (relative to its state dir)

  bool operator==(const MappingConfig&) const = default;
};

struct DaemonConfig {
  /// daemon.memory_budget_mb, MiB: what the configuration allocates at start-up (scan pool,
  /// estimator and mapping-job buffers) must fit; checked by --check-config, run and replay.
  std::uint32_t memory_budget_mb = 1024;

  bool operator==(const DaemonConfig&) const = default;
};

struct Config {
  LidarConfig lidar;
  ImuConfig imu;
  ExtrinsicConfig extrinsic;  ///< extrinsic.lidar_in_imu.*
  OutputConfig output;
  MavlinkConfig mavlink;      ///< mavlink.* (MAVLink output streams)
  MappingConfig mapping;
  EstimatorConfig estimator;  ///< estimator.* (lins/estimator/estimator_config.hpp)
  RealtimeConfig realtime;    ///< realtime.* (include/lins/common/realtime_settings.hpp)
  DaemonConfig daemon;        ///< daemon.*

  bool operator==(const Config&) const = default;
};

}  // namespace lins
// clang-format on
