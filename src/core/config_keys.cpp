// The configuration schema: one line per key (dotted name, Config member, range/enum, doc).
// To add a key: add the field (with its default) to include/lins/core/config.hpp, then one
// make_key line below in its section. Keys of one section stay contiguous (dump order).
// clang-format off
#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "lins/core/config_schema.hpp"

namespace lins::config {
namespace {

constexpr EnumName model_choice(LidarModel m) { return {to_string(m), static_cast<int>(m)}; }
constexpr std::array kLidarModels{model_choice(LidarModel::kVlp16),
                                  model_choice(LidarModel::kVlp16HiRes),
                                  model_choice(LidarModel::kRs16)};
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

// ---- output.streams: one key whose value is a list of stream mappings -----------------------
// Decoded here field by field with the schema's own codecs (same types, ranges and messages).
constexpr std::array kSerialBauds{9600U,   19200U,  38400U,   57600U,   115200U,  230400U,
                                  460800U, 500000U, 576000U,  921600U,  1000000U, 1500000U,
                                  2000000U, 3000000U, 4000000U};
const ConfigKey kStreamDestination{"destination", "string", "", any_value()};
const ConfigKey kStreamSerial{"serial", "string", "", any_value()};
const ConfigKey kStreamBaud{"baud", "uint32", "", any_value()};
const ConfigKey kStreamFormat{"format", "string", "", one_of(kOutputFormats)};
const ConfigKey kStreamRate{"rate_hz", "double", "", range(0.0, 2000.0)};
constexpr const char* kStreamFields = "destination | serial, baud, format, rate_hz";

std::string check_serial_baud(std::uint32_t v) {
  for (auto b : kSerialBauds) {
    if (v == b) return {};
  }
  return "not a standard serial baud rate (9600, 19200, 38400, 57600, 115200, 230400, 460800, "
         "500000, 576000, 921600, 1000000, 1500000, 2000000, 3000000, 4000000)";
}

std::string decode_stream_field(const std::string& name, const YAML::Node& v, OutputStreamConfig& s) {
  if (name == "destination") {
    std::string err = decode_value(kStreamDestination, v, s.destination);
    return err.empty() ? check_host_port(s.destination) : err;
  }
  if (name == "serial") {
    std::string err = decode_value(kStreamSerial, v, s.serial);
    return err.empty() && s.serial.empty() ? "expected a device path" : err;
  }
  if (name == "baud") {
    std::string err = decode_value(kStreamBaud, v, s.baud);
    return err.empty() ? check_serial_baud(s.baud) : err;
  }
  if (name == "format") return decode_value(kStreamFormat, v, s.format);
  if (name == "rate_hz") return decode_value(kStreamRate, v, s.rate_hz);
  return std::string("unknown key (keys of a stream: ") + kStreamFields + ")";
}

std::string decode_stream(const YAML::Node& n, OutputStreamConfig& s) {
  if (!n.IsMap()) return std::string("expected a mapping (") + kStreamFields + ")";
  std::vector<std::string> seen;
  for (const auto& kv : n) {
    const std::string name = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
    for (const auto& o : seen) {
      if (o == name) return "duplicate key '" + name + "'";
    }
    seen.push_back(name);
    if (std::string err = decode_stream_field(name, kv.second, s); !err.empty()) {
      return "'" + name + "': " + err;
    }
  }
  const bool has_baud = std::find(seen.begin(), seen.end(), "baud") != seen.end();
  if (s.destination.empty() == s.serial.empty()) {
    return "give exactly one of destination (host:port, UDP) and serial (device)";
  }
  if (has_baud && s.serial.empty()) return "'baud' applies to serial streams only";
  return {};
}

std::string apply_output_streams(const ConfigKey& /*key*/, const YAML::Node& node, Config& c) {
  if (node.IsNull()) {
    c.output.streams.clear();  // "streams:" or "streams: ~": the one-stream shorthand
    return {};
  }
  if (!node.IsSequence()) {
    return std::string("expected a list of streams, each a mapping (") + kStreamFields + ")";
  }
  if (node.size() > kMaxOutputStreams) {
    return "at most " + std::to_string(kMaxOutputStreams) + " streams, got " +
           std::to_string(node.size());
  }
  std::vector<OutputStreamConfig> streams(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) {
    if (std::string err = decode_stream(node[i], streams[i]); !err.empty()) {
      const YAML::Mark m = node[i].Mark();
      return "stream " + std::to_string(i) +
             (m.is_null() ? std::string() : " (line " + std::to_string(m.line + 1) + ")") + ": " +
             err;
    }
  }
  c.output.streams = std::move(streams);
  return {};
}

void emit_output_streams(const ConfigKey& /*key*/, const Config& c, YAML::Emitter& out) {
  out << YAML::Flow << YAML::BeginSeq;
  for (const OutputStreamConfig& s : c.output.streams) {
    out << YAML::BeginMap;
    if (s.serial.empty()) {
      out << YAML::Key << "destination" << YAML::Value;
      emit_value(kStreamDestination, s.destination, out);
    } else {
      out << YAML::Key << "serial" << YAML::Value;
      emit_value(kStreamSerial, s.serial, out);
      out << YAML::Key << "baud" << YAML::Value;
      emit_integer(s.baud, out);
    }
    out << YAML::Key << "format" << YAML::Value;
    emit_value(kStreamFormat, s.format, out);
    out << YAML::Key << "rate_hz" << YAML::Value;
    emit_value(kStreamRate, s.rate_hz, out);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

ConfigKey output_streams_key() {
  return ConfigKey{"output.streams", "[stream...]",
                   "pose streams, each {destination: host:port | serial: DEVICE, baud: N}, format, "
                   "rate_hz (0 = every IMU sample); [] = output.destination / output.format",
                   any_value(), &apply_output_streams, &emit_output_streams};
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
    make_key("lidar.max_packet_rate_factor", [](C& c) { return &c.lidar.max_packet_rate_factor; }, above(1.0, 100.0), "packets faster than this x the model's physical rate (1 / packet duration) are rejected as not from one sensor"),
    make_key("lidar.integrity_hold_s", [](C& c) { return &c.lidar.integrity_hold_s; }, range(0.0, 60.0), "s, after a packet rejected by the stream-integrity check, scans stay flagged (pose status degraded)"),
    // imu.*
    make_key("imu.device", [](C& c) { return &c.imu.device; }, any_value(), "serial device of the MTi"),
    make_key("imu.baud", [](C& c) { return &c.imu.baud; }, any_value(), "bit/s, serial baud rate", [](std::uint32_t& v) { return check_baud(v); }),
    make_key("imu.rate_hz", [](C& c) { return &c.imu.rate_hz; }, above(0.0, 2000.0), "Hz, configured inertial output rate"),
    make_key("imu.configure_device", [](C& c) { return &c.imu.configure_device; }, any_value(), "send GoToConfig / SetOutputConfiguration / GoToMeasurement at start"),
    make_key("imu.clock_segment_s", [](C& c) { return &c.imu.clock_segment_s; }, above(0.01, 60.0), "s, SampleTimeFine offset estimator: one minimum per segment"),
    make_key("imu.clock_segments", [](C& c) { return &c.imu.clock_segments; }, range(2, 64), "segments in the offset/drift fit"),
    make_key("imu.clock_jump_s", [](C& c) { return &c.imu.clock_jump_s; }, above(0.001, 3600.0), "s, offset change treated as a device reset / clock step"),
    make_key("imu.max_acceleration", [](C& c) { return &c.imu.max_acceleration; }, above(0.0, 10000.0), "m/s^2, a sample with a larger |acceleration component| (or a non-finite one) is dropped and counted (MTi: 16 g)"),
    make_key("imu.max_angular_rate", [](C& c) { return &c.imu.max_angular_rate; }, above(0.0, 1000.0), "rad/s, a sample with a larger |rate component| (or a non-finite one) is dropped and counted (MTi: 2000 deg/s)"),
    make_key("imu.noise.accel_density", [](C& c) { return &c.imu.noise.accel_density; }, above(0.0, 10.0), "m/s^2/sqrt(Hz), accelerometer white noise"),
    make_key("imu.noise.gyro_density", [](C& c) { return &c.imu.noise.gyro_density; }, above(0.0, 1.0), "rad/s/sqrt(Hz), gyroscope white noise"),
    make_key("imu.noise.accel_bias_walk", [](C& c) { return &c.imu.noise.accel_bias_walk; }, above(0.0, 1.0), "m/s^3/sqrt(Hz), accelerometer bias random walk"),
    make_key("imu.noise.gyro_bias_walk", [](C& c) { return &c.imu.noise.gyro_bias_walk; }, above(0.0, 1.0), "rad/s^2/sqrt(Hz), gyroscope bias random walk"),
    // extrinsic.*
    make_key("extrinsic.lidar_in_imu.translation", [](C& c) { return &c.extrinsic.translation; }, range(-10.0, 10.0), "m, [x,y,z] of the lidar origin in the IMU frame"),
    make_key("extrinsic.lidar_in_imu.quaternion", [](C& c) { return &c.extrinsic.quaternion; }, any_value(), "[x,y,z,w] rotation lidar -> IMU frame (unit norm +-1e-3, normalised)", [](std::array<double, 4>& q) { return check_unit_quaternion(q); }),
    // output.*
    make_key("output.destination", [](C& c) { return &c.output.destination; }, any_value(), "host:port the pose datagrams are sent to (one-stream shorthand: used when output.streams is empty)", [](std::string& v) { return check_host_port(v); }),
    make_key("output.format", [](C& c) { return &c.output.format; }, one_of(kOutputFormats), "pose stream protocol: linsd | mavlink (ODOMETRY)"),
    output_streams_key(),
    // mavlink.* (every MAVLink stream; docs/integration.md)
    make_key("mavlink.system_id", [](C& c) { return &c.mavlink.system_id; }, range(1, 255), "MAVLink system id of the pose streams: the vehicle's (autopilot's SYSID_THISMAV / MAV_SYS_ID)"),
    make_key("mavlink.component_id", [](C& c) { return &c.mavlink.component_id; }, range(1, 255), "MAVLink component id of the pose streams (197 = MAV_COMP_ID_VISUAL_INERTIAL_ODOMETRY)"),

    make_key("mapping.enabled", [](C& c) { return &c.mapping.enabled; }, any_value(), "run the map-refined odometry (MRO) stage"),
    make_key("mapping.loop_closure", [](C& c) { return &c.mapping.loop_closure; }, any_value(), "close loops when a visited place is seen again"),
    make_key("mapping.local_radius", [](C& c) { return &c.mapping.local_radius; }, above(5.0, 1000.0), "m, local map kept around the vehicle"),
    make_key("mapping.keyframe_distance", [](C& c) { return &c.mapping.keyframe_distance; }, above(0.0, 100.0), "m travelled between map keyframes"),
    make_key("mapping.keyframe_angle_deg", [](C& c) { return &c.mapping.keyframe_angle_deg; }, above(0.0, 180.0), "deg turned between map keyframes"),
    make_key("mapping.map_path", [](C& c) { return &c.mapping.map_path; }, any_value(), "map file written by linsd run on request (SIGUSR1) and at shutdown"),
    // estimator.* (LIO: feature extraction + robocentric iterated ESKF, docs/estimator.md)
    make_key("estimator.features.columns", [](C& c) { return &c.estimator.features.columns; }, range(0, 100000), "range-image width in columns (0 = from the lidar geometry)"),
    make_key("estimator.features.min_range", [](C& c) { return &c.estimator.features.min_range; }, range(0.0, 100.0), "m, closer points are not used for features"),
    make_key("estimator.features.max_range", [](C& c) { return &c.estimator.features.max_range; }, above(0.0, 1000.0), "m, farther points are not used for features"),
    make_key("estimator.features.ground_max_elevation_deg", [](C& c) { return &c.estimator.features.ground_max_elevation_deg; }, range(-90.0, 90.0), "deg, rings below this elevation are ground candidates"),
    make_key("estimator.features.ground_max_slope_deg", [](C& c) { return &c.estimator.features.ground_max_slope_deg; }, range(0.0, 90.0), "deg, steepest ground slope between adjacent rings"),
    make_key("estimator.features.sensor_mount_angle_deg", [](C& c) { return &c.estimator.features.sensor_mount_angle_deg; }, range(-90.0, 90.0), "deg, lidar pitch on the vehicle (ground test)"),
    make_key("estimator.features.ground_column_stride", [](C& c) { return &c.estimator.features.ground_column_stride; }, range(1, 1000), "keep every n-th ground column as a planar candidate"),
    make_key("estimator.features.segment_theta_deg", [](C& c) { return &c.estimator.features.segment_theta_deg; }, above(0.0, 90.0), "deg, LeGO-LOAM segmentation angle criterion"),
    make_key("estimator.features.segment_min_points", [](C& c) { return &c.estimator.features.segment_min_points; }, range(1, 100000), "points of a cluster that is always kept"),
    make_key("estimator.features.segment_valid_points", [](C& c) { return &c.estimator.features.segment_valid_points; }, range(1, 100000), "points of a cluster kept when it spans segment_valid_rings rings"),
    make_key("estimator.features.segment_valid_rings", [](C& c) { return &c.estimator.features.segment_valid_rings; }, range(1, 32), "rings a small cluster must span to be kept"),
    make_key("estimator.features.sectors", [](C& c) { return &c.estimator.features.sectors; }, range(1, 64), "sectors per ring for the feature quotas"),
    make_key("estimator.features.max_sharp", [](C& c) { return &c.estimator.features.max_sharp; }, range(0, 1000), "sharp (edge) features per sector"),
    make_key("estimator.features.max_less_sharp", [](C& c) { return &c.estimator.features.max_less_sharp; }, range(0, 1000), "less-sharp features per sector (includes the sharp ones)"),
    make_key("estimator.features.max_flat", [](C& c) { return &c.estimator.features.max_flat; }, range(0, 1000), "flat (planar) features per sector"),
    make_key("estimator.features.edge_threshold", [](C& c) { return &c.estimator.features.edge_threshold; }, above(0.0, 100.0), "curvature above which a point is an edge"),
    make_key("estimator.features.surf_threshold", [](C& c) { return &c.estimator.features.surf_threshold; }, above(0.0, 100.0), "curvature below which a point is planar"),
    make_key("estimator.features.occlusion_gap", [](C& c) { return &c.estimator.features.occlusion_gap; }, above(0.0, 100.0), "m, range jump between neighbours marking an occlusion"),
    make_key("estimator.features.parallel_ratio", [](C& c) { return &c.estimator.features.parallel_ratio; }, range(0.0, 1.0), "relative range step marking a beam-parallel surface"),
    make_key("estimator.features.less_flat_voxel", [](C& c) { return &c.estimator.features.less_flat_voxel; }, above(0.0, 10.0), "m, voxel of the less-flat downsampling"),
    make_key("estimator.filter.max_iterations", [](C& c) { return &c.estimator.filter.max_iterations; }, range(1, 50), "iterations of the iterated update (Eq. (12)-(17))"),
    make_key("estimator.filter.converge_translation", [](C& c) { return &c.estimator.filter.converge_translation; }, above(0.0, 1.0), "m, iteration step below which the update has converged"),
    make_key("estimator.filter.converge_rotation", [](C& c) { return &c.estimator.filter.converge_rotation; }, above(0.0, 1.0), "rad, iteration step below which the update has converged"),
    make_key("estimator.filter.lidar_noise_std", [](C& c) { return &c.estimator.filter.lidar_noise_std; }, above(0.0, 10.0), "m, std of a point-to-edge/plane distance (M_k, Eq. (12))"),
    make_key("estimator.filter.huber_delta", [](C& c) { return &c.estimator.filter.huber_delta; }, above(0.0, 10.0), "m, residual beyond which the Huber weight falls off"),
    make_key("estimator.filter.max_residual", [](C& c) { return &c.estimator.filter.max_residual; }, above(0.0, 100.0), "m, correspondences with a larger distance are dropped"),
    make_key("estimator.filter.neighbor_voxel", [](C& c) { return &c.estimator.filter.neighbor_voxel; }, above(0.01, 100.0), "m, cell of the voxel hash over the previous scan's features (>= max_neighbor_distance)"),
    make_key("estimator.filter.max_neighbor_distance", [](C& c) { return &c.estimator.filter.max_neighbor_distance; }, above(0.0, 100.0), "m, farthest neighbour of a correspondence"),
    make_key("estimator.filter.plane_tolerance", [](C& c) { return &c.estimator.filter.plane_tolerance; }, above(0.0, 10.0), "m, neighbours must lie this close to their plane"),
    make_key("estimator.filter.edge_tolerance", [](C& c) { return &c.estimator.filter.edge_tolerance; }, above(0.0, 10.0), "m, neighbours must lie this close to their line"),
    make_key("estimator.filter.research_distance", [](C& c) { return &c.estimator.filter.research_distance; }, range(0.0, 10.0), "m, a feature moved more than this between iterations is matched again (0 = every iteration)"),
    make_key("estimator.filter.min_correspondences", [](C& c) { return &c.estimator.filter.min_correspondences; }, range(6, 100000), "fewer matches: the scan is not used (IMU only)"),
    make_key("estimator.filter.degeneracy_min_eigen", [](C& c) { return &c.estimator.filter.degeneracy_min_eigen; }, range(0.0, 1e12), "1/m^2, lidar information eigenvalue below which a direction is degenerate"),
    make_key("estimator.filter.lidar_update", [](C& c) { return &c.estimator.filter.lidar_update; }, any_value(), "apply the lidar update (false: IMU only, for tests)"),
    make_key("estimator.filter.init_velocity_std", [](C& c) { return &c.estimator.filter.init_velocity_std; }, above(0.0, 100.0), "m/s, initial velocity std (stationary start)"),
    make_key("estimator.filter.init_velocity_std_moving", [](C& c) { return &c.estimator.filter.init_velocity_std_moving; }, above(0.0, 100.0), "m/s, initial velocity std (moving start, and after a reset)"),
    make_key("estimator.filter.init_accel_bias_std", [](C& c) { return &c.estimator.filter.init_accel_bias_std; }, above(0.0, 10.0), "m/s^2, initial accelerometer bias std"),
    make_key("estimator.filter.init_gyro_bias_std", [](C& c) { return &c.estimator.filter.init_gyro_bias_std; }, above(0.0, 1.0), "rad/s, initial gyroscope bias std (stationary start)"),
    make_key("estimator.filter.init_gyro_bias_std_moving", [](C& c) { return &c.estimator.filter.init_gyro_bias_std_moving; }, above(0.0, 1.0), "rad/s, initial gyroscope bias std (moving start)"),
    make_key("estimator.filter.init_gravity_std", [](C& c) { return &c.estimator.filter.init_gravity_std; }, above(0.0, 10.0), "m/s^2, initial gravity std (stationary start)"),
    make_key("estimator.filter.init_gravity_std_moving", [](C& c) { return &c.estimator.filter.init_gravity_std_moving; }, above(0.0, 10.0), "m/s^2, initial gravity std (moving start)"),
    make_key("estimator.filter.max_speed", [](C& c) { return &c.estimator.filter.max_speed; }, above(0.0, 1000.0), "m/s, faster = divergence (reset)"),
    make_key("estimator.filter.max_step_translation", [](C& c) { return &c.estimator.filter.max_step_translation; }, above(0.0, 1000.0), "m, larger motion between two scans = divergence (reset)"),
    make_key("estimator.filter.max_rms_residual", [](C& c) { return &c.estimator.filter.max_rms_residual; }, above(0.0, 100.0), "m, larger weighted RMS residual after the update = divergence (reset)"),
    make_key("estimator.filter.max_covariance", [](C& c) { return &c.estimator.filter.max_covariance; }, above(0.0, 1e12), "largest error-state variance before a reset (SI units of each state)"),
    make_key("estimator.filter.consistency_window", [](C& c) { return &c.estimator.filter.consistency_window; }, range(1, 1000), "scans over which the lidar/IMU consistency (NIS) is averaged"),
    make_key("estimator.filter.max_mean_nis", [](C& c) { return &c.estimator.filter.max_mean_nis; }, above(0.0, 1e9), "mean NIS per degree of freedom over the window above which lidar and IMU disagree (scans reported degraded)"),
    make_key("estimator.filter.inconsistent_reset_scans", [](C& c) { return &c.estimator.filter.inconsistent_reset_scans; }, range(0, 100000), "inconsistent scans with no consistent one between them that count as divergence: biases back to the last consistent scan's, covariance re-initialised (0 = never)"),
    make_key("estimator.init.window_s", [](C& c) { return &c.estimator.init.window_s; }, above(0.05, 60.0), "s, IMU averaging window of the start-up"),
    make_key("estimator.init.gravity", [](C& c) { return &c.estimator.init.gravity; }, above(9.0, 10.5), "m/s^2, local gravity magnitude"),
    make_key("estimator.init.stationary_gyro_std", [](C& c) { return &c.estimator.init.stationary_gyro_std; }, above(0.0, 10.0), "rad/s, gyro std below which the start is stationary"),
    make_key("estimator.init.stationary_accel_std", [](C& c) { return &c.estimator.init.stationary_accel_std; }, above(0.0, 100.0), "m/s^2, accelerometer std below which the start is stationary"),
    make_key("estimator.init.accel_bias", [](C& c) { return &c.estimator.init.accel_bias; }, range(-5.0, 5.0), "m/s^2, [x,y,z] accelerometer bias from an off-line calibration"),
    make_key("estimator.covariance.point_correlation", [](C& c) { return &c.estimator.covariance.point_correlation; }, range(1.0, 1e6), "lidar points per independent one (N / N_eff): the published covariance divides each scan's lidar information by it"),
    make_key("estimator.covariance.residual_scaling", [](C& c) { return &c.estimator.covariance.residual_scaling; }, any_value(), "divide the lidar information of the published covariance by the residuals' reduced chi-square when above 1"),
    make_key("estimator.covariance.nis_scaling", [](C& c) { return &c.estimator.covariance.nis_scaling; }, any_value(), "divide it by the consistency window's mean NIS per degree of freedom when above 1"),
    make_key("estimator.covariance.position_per_metre", [](C& c) { return &c.estimator.covariance.position_per_metre; }, range(0.0, 100.0), "m^2 per m travelled, position variance (each axis) of unmodelled errors added to each scan's increment"),
    make_key("estimator.covariance.attitude_per_metre", [](C& c) { return &c.estimator.covariance.attitude_per_metre; }, range(0.0, 100.0), "rad^2 per m travelled, attitude variance (each axis) of unmodelled errors added to each scan's increment"),
    make_key("estimator.covariance.attitude_per_radian", [](C& c) { return &c.estimator.covariance.attitude_per_radian; }, range(0.0, 100.0), "rad^2 per rad turned, attitude variance (each axis) of unmodelled errors added to each scan's increment"),
    make_key("estimator.max_scan_points", [](C& c) { return &c.estimator.max_scan_points; }, range(1000, 10000000), "points per scan the estimator buffers hold"),
    make_key("estimator.imu_buffer", [](C& c) { return &c.estimator.imu_buffer; }, range(64, 1000000), "IMU samples kept between two scans"),
    make_key("estimator.max_imu_gap_s", [](C& c) { return &c.estimator.max_imu_gap_s; }, above(0.0, 10.0), "s, longer IMU intervals are counted as gaps"),
    // realtime.* (each degrades to a logged warning when not permitted)
    make_key("realtime.mlockall", [](C& c) { return &c.realtime.mlockall; }, any_value(), "lock all memory (mlockall) at start-up; needs RLIMIT_MEMLOCK / CAP_IPC_LOCK"),
    make_key("realtime.lidar_rx.cpu", [](C& c) { return &c.realtime.lidar_rx.cpu; }, range(-1, 1023), "CPU the lidar receive thread is pinned to; -1 = not pinned"),
    make_key("realtime.lidar_rx.priority", [](C& c) { return &c.realtime.lidar_rx.priority; }, range(0, 99), "SCHED_FIFO priority of the lidar receive thread (needs CAP_SYS_NICE); 0 = normal scheduling"),
    make_key("realtime.imu_rx.cpu", [](C& c) { return &c.realtime.imu_rx.cpu; }, range(-1, 1023), "CPU the IMU receive thread is pinned to; -1 = not pinned"),
    make_key("realtime.imu_rx.priority", [](C& c) { return &c.realtime.imu_rx.priority; }, range(0, 99), "SCHED_FIFO priority of the IMU receive thread (needs CAP_SYS_NICE); 0 = normal scheduling"),
    make_key("realtime.estimator.cpu", [](C& c) { return &c.realtime.estimator.cpu; }, range(-1, 1023), "CPU the estimator (odometry) thread is pinned to; -1 = not pinned"),
    make_key("realtime.estimator.priority", [](C& c) { return &c.realtime.estimator.priority; }, range(0, 99), "SCHED_FIFO priority of the estimator (odometry) thread (needs CAP_SYS_NICE); 0 = normal scheduling"),
    make_key("realtime.mapping.cpu", [](C& c) { return &c.realtime.mapping.cpu; }, range(-1, 1023), "CPU the mapping thread is pinned to; -1 = not pinned"),
    make_key("realtime.mapping.priority", [](C& c) { return &c.realtime.mapping.priority; }, range(0, 99), "SCHED_FIFO priority of the mapping thread (needs CAP_SYS_NICE); 0 = normal scheduling"),
    make_key("realtime.output.cpu", [](C& c) { return &c.realtime.output.cpu; }, range(-1, 1023), "CPU the pose output thread is pinned to; -1 = not pinned"),
    make_key("realtime.output.priority", [](C& c) { return &c.realtime.output.priority; }, range(0, 99), "SCHED_FIFO priority of the pose output thread (needs CAP_SYS_NICE); 0 = normal scheduling"),
    // daemon.*
    make_key("daemon.memory_budget_mb", [](C& c) { return &c.daemon.memory_budget_mb; }, range(16, 1048576), "MiB, start-up allocations (scan pool, estimator and mapping buffers) must fit (docs/daemon.md)"),
  };
}

}  // namespace

std::span<const ConfigKey> config_keys() {
  static const std::vector<ConfigKey> keys = build_keys();
  return keys;
}

}  // namespace lins::config
// clang-format on
