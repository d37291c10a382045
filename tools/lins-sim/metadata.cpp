#include "tools/lins-sim/metadata.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "lins/common/angles.hpp"
#include "lins/core/config_loader.hpp"
#include "tools/lins-sim/json_writer.hpp"

namespace lins::sim {
namespace {

std::string fmt(double v) {
  return json_number(v);
}

std::vector<double> vec(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

std::vector<double> quat_xyzw(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  return {q.x(), q.y(), q.z(), q.w()};
}

// Consecutive indices collapse into ranges: [first, last] with their first time.
void write_ranges(JsonWriter& j, std::string_view key, const std::vector<DroppedRecord>& recs,
                  bool with_counter) {
  j.begin_array(key);
  std::size_t i = 0;
  while (i < recs.size()) {
    std::size_t k = i;
    while (k + 1 < recs.size() && recs[k + 1].index == recs[k].index + 1) ++k;
    j.begin_object()
        .value("first_index", recs[i].index)
        .value("last_index", recs[k].index)
        .value("count", static_cast<std::uint64_t>(k - i + 1))
        .value("first_time_ns", static_cast<std::int64_t>(recs[i].time))
        .value("last_time_ns", static_cast<std::int64_t>(recs[k].time));
    if (with_counter) {
      j.value("first_packet_counter", recs[i].counter)
          .value("last_packet_counter", recs[k].counter);
    }
    j.end_object();
    i = k + 1;
  }
  j.end_array();
}

void write_corruptions(JsonWriter& j, std::string_view key, const std::vector<CorruptedByte>& cs,
                       bool file_offset) {
  j.begin_array(key);
  for (const CorruptedByte& c : cs) {
    j.begin_object()
        .value("index", c.index)
        .value("time_ns", static_cast<std::int64_t>(c.time))
        .value("offset", c.offset)
        .value("before", static_cast<unsigned>(c.before))
        .value("after", static_cast<unsigned>(c.after));
    if (file_offset) j.value("file_offset", c.file_offset);
    j.end_object();
  }
  j.end_array();
}

void write_faults(JsonWriter& j, const SimOptions& o, const FaultLog& f) {
  j.begin_object("faults");
  j.begin_object("options").value("packet_loss", o.faults.packet_loss);
  j.begin_array("lidar_blackouts");
  for (const auto& iv : o.faults.lidar_blackouts) {
    j.begin_object().value("start_s", iv.start_s).value("duration_s", iv.duration_s).end_object();
  }
  j.end_array().begin_array("imu_gaps");
  for (const auto& iv : o.faults.imu_gaps) {
    j.begin_object().value("start_s", iv.start_s).value("duration_s", iv.duration_s).end_object();
  }
  j.end_array()
      .value("corrupt_lidar_packets", o.faults.corrupt_lidar_packets)
      .value("corrupt_imu_frames", o.faults.corrupt_imu_frames)
      .end_object();
  j.begin_array("lost_packets");
  for (const auto& r : f.lost_packets) {
    j.begin_object()
        .value("index", r.index)
        .value("time_ns", static_cast<std::int64_t>(r.time))
        .end_object();
  }
  j.end_array();
  write_ranges(j, "blackout_packets", f.blackout_packets, false);
  j.value("blackout_aux_packets", f.blackout_aux_packets);
  write_ranges(j, "imu_dropped", f.imu_dropped, true);
  j.value("imu_dropped_total", static_cast<std::uint64_t>(f.imu_dropped.size()));
  write_corruptions(j, "lidar_corruptions", f.lidar_corruptions, false);
  write_corruptions(j, "imu_corruptions", f.imu_corruptions, true);
  j.end_object();
}

std::vector<double> rows(const Eigen::Matrix3d& m) {
  return {m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)};
}

Eigen::Vector3d rpy_deg(const Eigen::Matrix3d& r) {
  // R = Rz(yaw) Ry(pitch) Rx(roll).
  return Eigen::Vector3d(std::atan2(r(2, 1), r(2, 2)), std::asin(-std::clamp(r(2, 0), -1.0, 1.0)),
                         std::atan2(r(1, 0), r(0, 0))) *
         kRadToDeg;
}

void write_triad_errors(JsonWriter& j, std::string_view key, const TriadErrors& e) {
  j.begin_object(key)
      .array("scale_error", vec(e.scale))
      .array("matrix_rows", rows(e.matrix()))
      .value("gauss_markov_sigma", e.gauss_markov_sigma)
      .value("gauss_markov_tau_s", e.gauss_markov_tau_s)
      .array("drift_amplitude", vec(e.drift_amplitude))
      .value("drift_tau_s", e.drift_tau_s)
      .end_object();
}

void write_imu_errors(JsonWriter& j, const SimOptions& o) {
  const ImuErrorSpec spec = o.imu_error_spec();
  const ImuErrorModel m = o.imu_error_model();
  j.begin_object("errors")
      .value("mode", imu_error_mode_name(o.imu_errors))
      .value("model",
             "measured = M * true + bias + white noise; bias = turn-on + random walk "
             "+ Gauss-Markov + drift(t) = amplitude (1 - exp(-t / drift_tau_s))")
      .value("scale_error_max", spec.scale_max)
      .value("misalignment_max_rad", spec.misalignment_max_rad);
  write_triad_errors(j, "accel", m.accel);
  write_triad_errors(j, "gyro", m.gyro);
  j.end_object();
}

void write_pose(JsonWriter& j, std::string_view key, const Eigen::Isometry3d& t) {
  j.begin_object(key)
      .array("translation", vec(t.translation()))
      .array("quaternion_xyzw", quat_xyzw(t))
      .array("rpy_deg", vec(rpy_deg(t.linear())))
      .end_object();
}

void write_extrinsic(JsonWriter& j, const SimOptions& o) {
  const Eigen::Isometry3d truth = o.lidar_in_imu();
  const Eigen::Isometry3d configured = o.configured_lidar_in_imu();
  const Eigen::AngleAxisd error_rotation(configured.linear() * truth.linear().transpose());
  j.begin_object("extrinsic")
      .begin_object("lidar_in_imu")
      .array("translation", vec(o.lidar_in_imu_translation))
      .array("quaternion_xyzw", quat_xyzw(truth))
      .array("rpy_deg", vec(o.lidar_in_imu_rpy_deg))
      .end_object()
      .begin_object("config_error")
      .value("definition",
             "configured rotation = R_error * R_true (R_error = Rz Ry Rx of "
             "rpy_deg, IMU frame); configured translation = true + translation_m")
      .array("rpy_deg", vec(o.config_extrinsic_error_rpy_deg))
      .array("translation_m", vec(o.config_extrinsic_error_m))
      .value("rotation_angle_deg",
             o.has_config_extrinsic_error() ? error_rotation.angle() * kRadToDeg : 0.0)
      .value("translation_norm_m", o.config_extrinsic_error_m.norm())
      .end_object();
  write_pose(j, "configured_lidar_in_imu", configured);
  j.end_object();
}

}  // namespace

std::string ipv4_string(std::uint32_t ip) {
  char buf[20];
  std::snprintf(buf, sizeof buf, "%u.%u.%u.%u", ip >> 24U, (ip >> 16U) & 0xFFU, (ip >> 8U) & 0xFFU,
                ip & 0xFFU);
  return buf;
}

namespace {

/// What differs between the replay configuration and the live one.
struct ConfigIo {
  const char* header;
  std::uint16_t data_port;
  std::uint16_t aux_port;
  std::string sensor_address;
  std::string imu_device;
  bool configure_device;
};

/// `v` at the 10 significant digits lins-sim has always written into config.yaml, so a drive's
/// replay configuration (and with it the replay) does not depend on how the file is written.
double config_value(double v) {
  return std::strtod(fmt(v).c_str(), nullptr);
}

/// The linsd configuration of the simulated sensors: the loader's defaults for the lidar model,
/// then the sensors' ports, ranges, rates, noise and the (configured) extrinsic.
Config sim_config(const SimOptions& o, const ConfigIo& io) {
  const LidarSensorSpec spec = o.lidar_spec();
  const ImuNoiseModel n = o.imu_noise_model();
  const Eigen::Isometry3d ext = o.configured_lidar_in_imu();
  const auto q = quat_xyzw(ext);
  const Eigen::Vector3d t = ext.translation();
  Config c = default_config({"lidar.model=" + std::string(to_string(spec.model))});
  c.lidar.port = io.data_port;
  c.lidar.aux_port = io.aux_port;
  c.lidar.sensor_address = io.sensor_address;
  c.lidar.min_range = config_value(spec.min_range_m);
  c.lidar.max_range = config_value(spec.max_range_m + 30.0);
  if (spec.model == LidarModel::kRs16) {
    c.lidar.rs16_distance_resolution = config_value(spec.distance_unit_m);
  }
  c.imu.device = io.imu_device;
  c.imu.baud = o.imu_baud();
  c.imu.rate_hz = config_value(o.imu_rate_hz);
  c.imu.configure_device = io.configure_device;
  c.imu.noise = {config_value(n.accel_density), config_value(n.gyro_density),
                 config_value(n.accel_bias_walk), config_value(n.gyro_bias_walk)};
  c.extrinsic.translation = {config_value(t.x()), config_value(t.y()), config_value(t.z())};
  c.extrinsic.quaternion = {config_value(q[0]), config_value(q[1]), config_value(q[2]),
                            config_value(q[3])};
  return c;
}

std::string config_yaml(const SimOptions& o, const ConfigIo& io) {
  std::string y = io.header;
  y += dump_config(sim_config(o, io));
  if (y.back() != '\n') y += '\n';
  return y;
}

}  // namespace

std::string make_config_yaml(const SimOptions& o) {
  const LidarSensorSpec spec = o.lidar_spec();
  return config_yaml(o, {"# linsd configuration written by lins-sim: the simulated sensors' true\n"
                         "# extrinsic and noise. Replay: linsd replay -c config.yaml --lidar"
                         " lidar.pcap --imu imu.xlog --out DIR\n",
                         spec.data_port, spec.aux_port, ipv4_string(spec.sensor_ip), "/dev/null",
                         false});
}

std::string make_live_config_yaml(const SimOptions& o, std::uint16_t data_port,
                                  std::uint16_t aux_port, const std::string& imu_device) {
  return config_yaml(o, {"# linsd configuration written by lins-sim --live: the simulated\n"
                         "# sensors on loopback UDP and a pseudo-terminal. Run: linsd run -c FILE\n",
                         data_port, aux_port, "127.0.0.1", imu_device, true});
}

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

std::string make_meta_json(const SimOptions& o, const SimSummary& s) {
  const LidarSensorSpec spec = o.lidar_spec();
  const ImuNoiseModel n = o.imu_noise_model();
  JsonWriter j;
  j.begin_object()
      .value("generator", "lins-sim")
      .value("format_version", 1)
      .value("command", o.command_line)
      .value("scene", scene_kind_name(o.scene))
      .value("seed", o.seed)
      .value("world_seed", o.scene_seed())
      .value("seconds", o.seconds)
      .value("start_time_ns", static_cast<std::int64_t>(o.start_time))
      .value("end_time_ns", static_cast<std::int64_t>(o.start_time + from_seconds(o.seconds)))
      .value("clock", "all sensor clocks GPS-locked to UTC; pcap/xlog stamps are receive times");
  j.begin_object("world")
      .value("frame", "gravity-aligned, z up, origin at the first IMU pose; yaw 0 = first heading")
      .array("first_pose_in_map", vec(s.first_position))
      .value("gravity_mps2", kGravity)
      .value("earth_rotation", false)
      .end_object();
  j.begin_object("trajectory")
      .value("distance_m", s.distance_m)
      .value("max_speed_mps", s.max_speed_mps)
      .value("rest_s", s.rest_s)
      .value("start_speed_mps", o.start_speed_mps)
      .value("drive_time_at_start_s", s.drive_start_time_s)
      .value("first_speed_mps", s.first_speed_mps)
      .value("loop_length_m", s.loop_length_m)
      .value("laps_planned", s.laps)
      .value("end_to_start_m", s.start_end_distance_m)
      .value("closest_return_to_start_m", s.closest_return_m)
      .end_object();
  j.begin_object("lidar")
      .value("model", to_string(spec.model))
      .value("return_mode", spec.dual ? "dual" : "strongest")
      .value("rpm", spec.rpm)
      .value("packet_period_ns", static_cast<std::int64_t>(spec.packet_period_ns()))
      .value("sensor_ip", ipv4_string(spec.sensor_ip))
      .value("host_ip", ipv4_string(spec.host_ip))
      .value("data_port", static_cast<unsigned>(spec.data_port))
      .value("aux_port", static_cast<unsigned>(spec.aux_port))
      .value("distance_unit_m", spec.distance_unit_m)
      .value("range_sigma_m", spec.range_sigma_m)
      .value("dropout_probability", spec.dropout_probability)
      .value("min_range_m", spec.min_range_m)
      .value("max_range_m", spec.max_range_m)
      .value("time_offset_s", to_seconds(o.lidar_time_offset))
      .value("time_offset_convention",
             "every lidar stamp (packet timestamp, receive time) = "
             "true time + time_offset_s; geometry at the true time")
      .value("data_packets_sent", s.lidar.data_packets_sent)
      .value("aux_packets_sent", s.lidar.aux_packets_sent)
      .value("rays_cast", s.rays)
      .value("returns_sent", s.lidar.returns)
      .end_object();
  j.begin_object("imu")
      .value("device", "MTi-G-710 class")
      .value("rate_hz", o.imu_rate_hz)
      .value("baud", static_cast<std::uint64_t>(o.imu_baud()))
      .value("first_packet_counter", static_cast<unsigned>(kFirstPacketCounter))
      .value("sample_time_fine_at_start",
             static_cast<std::uint64_t>(kDeviceUptimeAtStart / 100'000))
      .value("status_word", static_cast<std::uint64_t>(kStatusWord))
      .value("samples", s.imu_samples)
      .value("frames_sent", s.imu_frames_sent);
  j.begin_object("noise")
      .value("accel_density", n.accel_density)
      .value("gyro_density", n.gyro_density)
      .value("accel_bias_walk", n.accel_bias_walk)
      .value("gyro_bias_walk", n.gyro_bias_walk)
      .value("accel_bias_initial_sigma", n.accel_bias_initial)
      .value("gyro_bias_initial_sigma", n.gyro_bias_initial)
      .end_object();
  j.array("accel_bias_initial", vec(s.accel_bias0))
      .array("gyro_bias_initial", vec(s.gyro_bias0))
      .array("accel_bias_final", vec(s.accel_bias_end))
      .array("gyro_bias_final", vec(s.gyro_bias_end));
  write_imu_errors(j, o);
  j.end_object();
  write_extrinsic(j, o);
  j.begin_object("scene")
      .value("primitives", static_cast<std::uint64_t>(s.primitives))
      .end_object();
  write_faults(j, o, s.faults);
  j.begin_array("files");
  for (const char* f :
       {"lidar.pcap", "imu.mtb", "imu.xlog", "groundtruth.tum", "config.yaml", "meta.json"}) {
    j.value("", f);
  }
  j.end_array();
  j.end_object();
  return j.str();
}

void write_metadata(const std::filesystem::path& dir, const SimOptions& o, const SimSummary& s) {
  const std::pair<const char*, std::string> files[] = {{"config.yaml", make_config_yaml(o)},
                                                       {"meta.json", make_meta_json(o, s)}};
  for (const auto& [name, text] : files) write_text_file(dir / name, text);
}

}  // namespace lins::sim
