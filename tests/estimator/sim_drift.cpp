// estimator_sim_drift: pure-odometry drift of the LIO on the project simulator's scenes
// (lins-sim world, lidar scanner and IMU model used in-process, without packet encoding).
// Usage: estimator_sim_drift [scene=city] [seconds=60] [seed=1]. Prints the end-point drift in
// percent of the distance travelled since initialization.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "lins/estimator/lidar_inertial_odometry.hpp"
#include "lins/nav/so3.hpp"
#include "tests/estimator/lio_harness.hpp"
#include "tools/lins-sim/imu_model.hpp"
#include "tools/lins-sim/lidar_scanner.hpp"
#include "tools/lins-sim/sim_world.hpp"
#include "tools/lins-sim/simulator.hpp"

using namespace lins;

int main(int argc, char** argv) {
  sim::SimOptions o;
  o.scene = sim::parse_scene_kind(argc > 1 ? argv[1] : "city");
  o.seconds = argc > 2 ? std::atof(argv[2]) : 60.0;
  o.seed = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1;
  const sim::SimWorld world = sim::make_world(o.scene, o.seed, o.seconds);
  const sim::LidarSensorSpec spec = o.lidar_spec();
  sim::LidarScanner scanner(spec, *world.scene, *world.trajectory, o.lidar_in_imu(), o.start_time,
                            o.seed);
  sim::ImuModel imu(o.imu_noise_model(), o.imu_rate_hz, o.seed);

  LidarGeometry geometry;
  geometry.rings = 16;
  std::array<std::size_t, 16> order{};
  for (std::size_t i = 0; i < 16; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return spec.elevation_rad[a] < spec.elevation_rad[b];
  });
  std::array<std::uint8_t, 16> ring_of{};
  for (std::size_t r = 0; r < 16; ++r) {
    ring_of[order[r]] = static_cast<std::uint8_t>(r);
    geometry.ring_elevation_rad[r] = static_cast<float>(spec.elevation_rad[order[r]]);
  }
  geometry.firing_period_s = static_cast<float>(spec.sequence_ns * 1e-9);
  geometry.nominal_rpm = static_cast<float>(spec.rpm);

  ImuNoise noise;
  const sim::ImuNoiseModel nm = o.imu_noise_model();
  noise.accel_density = std::max(nm.accel_density, 1e-4);
  noise.gyro_density = std::max(nm.gyro_density, 1e-5);
  noise.accel_bias_walk = std::max(nm.accel_bias_walk, 1e-5);
  noise.gyro_bias_walk = std::max(nm.gyro_bias_walk, 1e-6);
  estimator::EstimatorParams params;
  params.init.gravity = sim::kGravity;
  params.filter.init_accel_bias_std = 0.05;
  estimator::LidarInertialOdometry lio(estimator::test::to_config(o.lidar_in_imu()), noise,
                                       geometry, params);

  const TimeNs end = o.start_time + from_seconds(o.seconds);
  const auto imu_period = static_cast<TimeNs>(std::llround(1e9 / o.imu_rate_hz));
  TimeNs t_imu = o.start_time;
  const auto feed_imu_until = [&](TimeNs t) {
    while (t_imu <= t + imu_period) {
      const sim::TrajectoryState s = world.trajectory->at(to_seconds(t_imu - o.start_time));
      const sim::ImuReading r = imu.sample(s);
      ImuSample smp;
      smp.time = t_imu;
      for (int k = 0; k < 3; ++k) {
        smp.accel[static_cast<std::size_t>(k)] = r.accel(k);
        smp.gyro[static_cast<std::size_t>(k)] = r.gyro(k);
      }
      lio.process_imu(smp);
      t_imu += imu_period;
    }
  };

  std::vector<LidarPoint> points;
  points.reserve(40000);
  Scan scan;
  double prev_az = -1.0;
  TimeNs scan_start = 0;
  bool have_origin = false;
  Eigen::Isometry3d world_lio = Eigen::Isometry3d::Identity();
  Eigen::Vector3d last_gt = Eigen::Vector3d::Zero();
  double distance = 0.0, final_err = 0.0, final_rot = 0.0;
  std::uint32_t scans = 0, tracking = 0, degenerate = 0, resets = 0;
  std::vector<double> lio_ms;
  const auto finish_scan = [&]() {
    if (points.empty()) return;
    TimeNs last = scan_start;
    for (auto& p : points) last = std::max<TimeNs>(last, scan_start + p.time_ns);
    scan.sequence = scans++;
    scan.start_time = scan_start;
    scan.end_time = last;
    scan.points = std::span<LidarPoint>(points.data(), points.size());
    feed_imu_until(scan.end_time);
    const estimator::OdometryResult r = lio.process_scan(scan);
    points.clear();
    if (!r.pose_valid) return;
    if (r.status == estimator::OdometryStatus::kTracking) ++tracking;
    if (r.status == estimator::OdometryStatus::kDegraded) ++degenerate;
    if (r.status == estimator::OdometryStatus::kReset) ++resets;
    if (r.status != estimator::OdometryStatus::kInitializing)
      lio_ms.push_back(r.timings.lio_ns() * 1e-6);
    const sim::TrajectoryState gt = world.trajectory->at(to_seconds(r.time - o.start_time));
    if (!have_origin) {
      world_lio.linear() =
          Eigen::AngleAxisd(std::atan2(gt.R(1, 0), gt.R(0, 0)), Eigen::Vector3d::UnitZ())
              .toRotationMatrix();
      world_lio.translation() = gt.p;
      last_gt = gt.p;
      have_origin = true;
    }
    distance += (gt.p - last_gt).norm();
    last_gt = gt.p;
    const Eigen::Vector3d p_gt = world_lio.inverse() * gt.p;
    const Eigen::Matrix3d r_gt = world_lio.linear().transpose() * gt.R;
    final_err = (p_gt - r.pose.translation()).norm();
    final_rot = nav::log_so3(r_gt.transpose() * r.pose.linear()).norm();
  };

  for (TimeNs t = o.start_time; t < end; t += spec.sequence_ns) {
    const sim::FiringSequence seq = scanner.fire(t);
    if (seq.azimuth_deg < prev_az) finish_scan();
    if (points.empty()) scan_start = t;
    prev_az = seq.azimuth_deg;
    for (std::size_t i = 0; i < 16; ++i) {
      const sim::LaserReturn& ret = seq.strongest(i);
      if (ret.range <= 0.0) continue;
      const double az = scanner.azimuth_deg(t + static_cast<TimeNs>(i) * spec.firing_ns);
      const Eigen::Vector3d p =
          scanner.beam_origin(i, az) + ret.range * scanner.beam_direction(i, az);
      LidarPoint lp;
      lp.x = static_cast<float>(p.x());
      lp.y = static_cast<float>(p.y());
      lp.z = static_cast<float>(p.z());
      lp.range = static_cast<float>(ret.range);
      lp.intensity = static_cast<float>(ret.intensity);
      lp.time_ns =
          static_cast<std::int32_t>(t - scan_start) + static_cast<std::int32_t>(i) * spec.firing_ns;
      lp.azimuth_cdeg = static_cast<std::uint16_t>(static_cast<int>(az * 100.0) % 36000);
      lp.ring = ring_of[i];
      points.push_back(lp);
    }
  }
  std::sort(lio_ms.begin(), lio_ms.end());
  std::printf(
      "scene %s %.0f s: %u scans (tracking %u, degenerate %u, reset %u), distance %.1f m, "
      "end-point drift %.3f m = %.2f %%, rotation %.3f deg, LIO median %.2f ms\n",
      sim::scene_kind_name(o.scene).c_str(), o.seconds, scans, tracking, degenerate, resets,
      distance, final_err, distance > 0 ? 100.0 * final_err / distance : 0.0, final_rot * 57.29578,
      lio_ms.empty() ? 0.0 : lio_ms[lio_ms.size() / 2]);
  return 0;
}
