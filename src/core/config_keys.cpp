// The configuration schema: one line per key (dotted name, Config member, range/enum, doc).
// To add a key: add the field (with its default) to include/lins/core/config.hpp, then one
// make_key line below in its section. Keys of one section stay contiguous (dump order).
// clang-format off
#include <array>
#include <string>
#include <vector>

#include "lins/core/config_schema.hpp"

namespace lins::config {
namespace {

constexpr std::array kLidarModels{EnumName{"vlp16", static_cast<int>(LidarModel::kVlp16)},
                                  EnumName{"vlp16_hires", static_cast<int>(LidarModel::kVlp16HiRes)},
                                  EnumName{"rs16", static_cast<int>(LidarModel::kRs16)}};
constexpr std::array kOutputFormats{EnumName{"linsd", 0}, EnumName{"mavlink", 1}};

std::string check_resolution(double& v) {
  return (v == 0.005 || v == 0.01) ? std::string{} : "expected 0.005 or 0.01 (m per LSB)";
}
std::string check_returns(std::uint32_t& v) {
  return (v == 1 || v == 2) ? std::string{} : "expected 1 or 2";
}
std::string check_baud(std::uint32_t& v) {
  constexpr std::array kBauds{9600U, 14400U, 19200U, 38400U, 57600U, 115200U, 230400U, 460800U,
                              921600U, 1000000U, 2000000U, 3686400U, 4000000U};
  for (auto b : kBauds) {
    if (v == b) return {};
  }
  return "not a baud rate the MTi supports (9600 ... 4000000)";
}

std::vector<ConfigKey> build_keys() {
  using C = Config;
  return {
    // lidar.*
    make_key("lidar.model", [](C& c) { return &c.lidar.model; }, one_of(kLidarModels), "sensor model (wins over the packet's product byte)"),
    make_key("lidar.bind_address", [](C& c) { return &c.lidar.bind_address; }, any_value(), "local IPv4 address the UDP sockets bind to", [](std::string& v) { return check_ipv4_or_empty(v); }),
    make_key("lidar.port", [](C& c) { return &c.lidar.port; }, range(1, 65535), "UDP data port (Velodyne 2368, RS-16 MSOP 6699)"),
    make_key("lidar.aux_port", [](C& c) { return &c.lidar.aux_port; }, range(1, 65535), "UDP auxiliary port (Velodyne position 8308, RS-16 DIFOP 7788)"),
    make_key("lidar.sensor_address", [](C& c) { return &c.lidar.sensor_address; }, any_value(), "IPv4 source address accepted (\"\" = any)", [](std::string& v) { return check_ipv4_or_empty(v); }),
    make_key("lidar.min_range", [](C& c) { return &c.lidar.min_range; }, range(0.0, 10.0), "m, returns closer are dropped"),
    make_key("lidar.max_range", [](C& c) { return &c.lidar.max_range; }, above(0.0, 1000.0), "m, returns farther are dropped"),
    make_key("lidar.cut_azimuth_deg", [](C& c) { return &c.lidar.cut_azimuth_deg; }, below(0.0, 360.0), "deg, azimuth where one revolution ends and the next begins"),
    make_key("lidar.max_columns", [](C& c) { return &c.lidar.max_columns; }, range(100, 100000), "firings per revolution a scan buffer holds (3617 at 300 rpm)"),
    make_key("lidar.scan_pool_size", [](C& c) { return &c.lidar.scan_pool_size; }, range(2, 1024), "scan buffers allocated at start-up"),
    make_key("lidar.receive_buffer_bytes", [](C& c) { return &c.lidar.receive_buffer_bytes; }, range(4096, 1 << 30), "bytes, SO_RCVBUF requested for the lidar socket"),
    make_key("lidar.vertical_angles_deg", [](C& c) { return &c.lidar.vertical_angles_deg; }, Limits{-90.0, 90.0, false, false, {}, 32}, "deg, RS-16 fallback elevations in packet channel order ([] = nominal)"),
    make_key("lidar.rs16_distance_resolution", [](C& c) { return &c.lidar.rs16_distance_resolution; }, any_value(), "m per LSB of RS-16 distances (0.005 or 0.01 by firmware)", [](double& v) { return check_resolution(v); }),
    make_key("lidar.max_returns", [](C& c) { return &c.lidar.max_returns; }, range(1, 2), "returns per firing the scan buffers are sized for (1 or 2)", [](std::uint32_t& v) { return check_returns(v); }),
    make_key("lidar.max_scan_duration_s", [](C& c) { return &c.lidar.max_scan_duration_s; }, above(0.01, 2.0), "s, a scan is cut after this even without crossing the cut azimuth"),
    make_key("lidar.max_clock_offset_s", [](C& c) { return &c.lidar.max_clock_offset_s; }, above(0.0, 3600.0), "s, |sensor - receive clock| above this = not GPS locked (docs/time.md)"),
    // imu.*
    make_key("imu.device", [](C& c) { return &c.imu.device; }, any_value(), "serial device of the MTi"),
    make_key("imu.baud", [](C& c) { return &c.imu.baud; }, any_value(), "bit/s, serial baud rate", [](std::uint32_t& v) { return check_baud(v); }),
    make_key("imu.rate_hz", [](C& c) { return &c.imu.rate_hz; }, above(0.0, 2000.0), "Hz, configured inertial output rate"),
    make_key("imu.configure_device", [](C& c) { return &c.imu.configure_device; }, any_value(), "send GoToConfig / SetOutputConfiguration / GoToMeasurement at start"),
    make_key("imu.clock_segment_s", [](C& c) { return &c.imu.clock_segment_s; }, above(0.01, 60.0), "s, SampleTimeFine offset estimator: one minimum per segment"),
    make_key("imu.clock_segments", [](C& c) { return &c.imu.clock_segments; }, range(2, 64), "segments in the offset/drift fit"),
    make_key("imu.clock_jump_s", [](C& c) { return &c.imu.clock_jump_s; }, above(0.001, 3600.0), "s, offset change treated as a device reset / clock step"),
    make_key("imu.noise.accel_density", [](C& c) { return &c.imu.noise.accel_density; }, above(0.0, 10.0), "m/s^2/sqrt(Hz), accelerometer white noise"),
    make_key("imu.noise.gyro_density", [](C& c) { return &c.imu.noise.gyro_density; }, above(0.0, 1.0), "rad/s/sqrt(Hz), gyroscope white noise"),
    make_key("imu.noise.accel_bias_walk", [](C& c) { return &c.imu.noise.accel_bias_walk; }, above(0.0, 1.0), "m/s^3/sqrt(Hz), accelerometer bias random walk"),
    make_key("imu.noise.gyro_bias_walk", [](C& c) { return &c.imu.noise.gyro_bias_walk; }, above(0.0, 1.0), "rad/s^2/sqrt(Hz), gyroscope bias random walk"),
    // extrinsic.*
    make_key("extrinsic.lidar_in_imu.translation", [](C& c) { return &c.extrinsic.translation; }, range(-10.0, 10.0), "m, [x,y,z] of the lidar origin in the IMU frame"),
    make_key("extrinsic.lidar_in_imu.quaternion", [](C& c) { return &c.extrinsic.quaternion; }, any_value(), "[x,y,z,w] rotation lidar -> IMU frame (unit norm +-1e-3, normalised)", [](std::array<double, 4>& q) { return check_unit_quaternion(q); }),
    // output.*
    make_key("output.destination", [](C& c) { return &c.output.destination; }, any_value(), "host:port the pose datagrams are sent to", [](std::string& v) { return check_host_port(v); }),
    make_key("output.format", [](C& c) { return &c.output.format; }, one_of(kOutputFormats), "pose stream protocol: linsd | mavlink (ODOMETRY)"),

    make_key("mapping.enabled", [](C& c) { return &c.mapping.enabled; }, any_value(), "run the map-refined odometry (MRO) stage"),
    make_key("mapping.loop_closure", [](C& c) { return &c.mapping.loop_closure; }, any_value(), "close loops when a visited place is seen again"),
    make_key("mapping.local_radius", [](C& c) { return &c.mapping.local_radius; }, above(5.0, 1000.0), "m, local map kept around the vehicle"),
    make_key("mapping.keyframe_distance", [](C& c) { return &c.mapping.keyframe_distance; }, above(0.0, 100.0), "m travelled between map keyframes"),
    make_key("mapping.keyframe_angle_deg", [](C& c) { return &c.mapping.keyframe_angle_deg; }, above(0.0, 180.0), "deg turned between map keyframes"),
    make_key("mapping.map_path", [](C& c) { return &c.mapping.map_path; }, any_value(), "map file written by linsd run on request (SIGUSR1) and at shutdown"),
  };
}

}  // namespace

std::span<const ConfigKey> config_keys() {
  static const std::vector<ConfigKey> keys = build_keys();
  return keys;
}

}  // namespace lins::config
// clang-format on
