#include "tools/lins-sim/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "lins/common/angles.hpp"
#include "tools/lins-sim/lidar_scanner.hpp"
#include "tools/lins-sim/sim_world.hpp"

namespace lins::sim {
namespace {

void track_motion(const ImuFrame& f, double t, SimSummary& s, Eigen::Vector3d& prev) {
  if (f.index == 0) {
    s.first_position = f.truth.p;
    s.first_speed_mps = f.truth.v.norm();
    s.closest_return_m = 1e18;
  } else {
    s.distance_m += (f.truth.p - prev).norm();
  }
  prev = f.truth.p;
  s.max_speed_mps = std::max(s.max_speed_mps, f.truth.v.norm());
  s.start_end_distance_m = (f.truth.p - s.first_position).norm();
  if (t > 20.0) s.closest_return_m = std::min(s.closest_return_m, s.start_end_distance_m);
}

Eigen::Matrix3d rotation_from_rpy_deg(const Eigen::Vector3d& rpy_deg) {
  return (Eigen::AngleAxisd(rpy_deg.z() * kDegToRad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy_deg.y() * kDegToRad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy_deg.x() * kDegToRad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace

Eigen::Isometry3d SimOptions::lidar_in_imu() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rotation_from_rpy_deg(lidar_in_imu_rpy_deg);
  t.translation() = lidar_in_imu_translation;
  return t;
}

Eigen::Isometry3d SimOptions::configured_lidar_in_imu() const {
  Eigen::Isometry3d t = lidar_in_imu();
  if (!has_config_extrinsic_error()) return t;
  t.linear() = rotation_from_rpy_deg(config_extrinsic_error_rpy_deg) * t.linear();
  t.translation() += config_extrinsic_error_m;
  return t;
}

WorldOptions SimOptions::world_options() const {
  WorldOptions w;
  w.kind = scene;
  w.world_seed = scene_seed();
  w.drive_seed = seed;
  w.seconds = seconds;
  w.still_s = still_s;
  w.start_speed_mps = start_speed_mps;
  return w;
}

LidarSensorSpec SimOptions::lidar_spec() const {
  LidarSensorSpec s = lidar_sensor_spec(lidar, dual_return);
  if (!lidar_noise) {
    s.range_sigma_m = 0.0;
    s.dropout_probability = 0.0;
  }
  return s;
}

ImuNoiseModel SimOptions::imu_noise_model() const {
  ImuNoiseModel n;
  if (!imu_noise || imu_errors == ImuErrorMode::kNone) {
    n = ImuNoiseModel{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  }
  return n;
}

ImuErrorSpec SimOptions::imu_error_spec() const {
  ImuErrorSpec s = lins::sim::imu_error_spec(imu_errors);
  if (imu_scale_error_max) s.scale_max = *imu_scale_error_max;
  if (imu_misalignment_max_rad) s.misalignment_max_rad = *imu_misalignment_max_rad;
  return s;
}

ImuErrorModel SimOptions::imu_error_model() const {
  return draw_imu_errors(imu_error_spec(), seed);
}

std::uint32_t SimOptions::imu_baud() const {
  // A frame is 69 bytes (10 bits each on the wire); keep the link below 70 % load.
  for (const std::uint32_t baud : {115'200U, 230'400U, 460'800U, 921'600U}) {
    if (imu_rate_hz * 69.0 * 10.0 < 0.7 * baud) return baud;
  }
  return 2'000'000U;
}

SimSummary run_simulation(const SimOptions& o, SimSink& sink) {
  const auto wall0 = std::chrono::steady_clock::now();
  SimSummary summary;
  SimWorld world = make_world(o.world_options());
  summary.primitives = world.scene->primitive_count();
  summary.laps = world.laps;
  summary.rest_s = world.route.style.rest_s;
  summary.drive_start_time_s = world.start_time_s;
  summary.loop_length_m = loop_length(world.route);
  const TimeNs end = o.start_time + from_seconds(o.seconds);
  const LidarSensorSpec spec = o.lidar_spec();
  LidarScanner scanner(spec, *world.scene, *world.trajectory, o.lidar_in_imu(), o.start_time,
                       o.seed);
  ImuModel imu(o.imu_noise_model(), o.imu_rate_hz, o.seed, o.imu_error_model());
  summary.accel_bias0 = imu.initial_accel_bias();
  summary.gyro_bias0 = imu.initial_gyro_bias();

  const auto period = static_cast<TimeNs>(spec.packet_period_ns());
  const auto imu_period = static_cast<TimeNs>(std::llround(1e9 / o.imu_rate_hz));
  const FaultPlan plan(
      o.faults, o.seed, static_cast<std::uint64_t>((end - o.start_time) / period),
      static_cast<std::uint64_t>((end - o.start_time + imu_period - 1) / imu_period));
  LidarStreamOptions lidar_options;
  lidar_options.clock_offset = o.lidar_time_offset;
  LidarStream lidar(scanner, *world.trajectory, o.start_time, end, plan, summary.faults, o.seed,
                    lidar_options);
  ImuStream imu_stream(imu, *world.trajectory, o.imu_rate_hz, o.imu_baud(), o.start_time, end, plan,
                       summary.faults, o.seed);

  Datagram dgram;
  ImuFrame frame;
  bool have_d = lidar.next(dgram);
  bool have_i = imu_stream.next(frame);
  Eigen::Vector3d prev = Eigen::Vector3d::Zero();
  while (have_d || have_i) {
    const TimeNs ti = frame.dropped ? frame.sample_time : frame.receive_time;
    if (have_i && (!have_d || ti <= dgram.receive_time)) {
      track_motion(frame, to_seconds(frame.sample_time - o.start_time), summary, prev);
      summary.accel_bias_end = frame.reading.accel_bias;
      summary.gyro_bias_end = frame.reading.gyro_bias;
      ++summary.imu_samples;
      if (!frame.dropped) ++summary.imu_frames_sent;
      sink.on_imu(frame);
      have_i = imu_stream.next(frame);
    } else {
      sink.on_datagram(dgram);
      have_d = lidar.next(dgram);
    }
  }
  if (summary.closest_return_m > 1e17) summary.closest_return_m = summary.start_end_distance_m;
  summary.lidar = lidar.stats();
  summary.rays = scanner.rays_cast();
  summary.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return summary;
}

}  // namespace lins::sim
