#include "tools/lins-sim/lidar_scanner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "lins/common/angles.hpp"

namespace lins::sim {
namespace {}

LidarScanner::LidarScanner(const LidarSensorSpec& spec, const Scene& scene,
                           const Trajectory& trajectory, const Eigen::Isometry3d& lidar_in_imu,
                           TimeNs start_time, std::uint64_t seed)
    : spec_(spec),
      scene_(scene),
      trajectory_(trajectory),
      lidar_in_imu_(lidar_in_imu),
      start_time_(start_time),
      rng_(seed, RngStream::kLidarNoise),
      seed_(seed) {
  azimuth0_deg_ = rng_.uniform(0.0, 360.0);
}

void LidarScanner::reseed(std::uint64_t packet_index) {
  rng_ = SimRng(mix_seed(seed_, packet_index), RngStream::kLidarNoise);
}

double LidarScanner::azimuth_deg(TimeNs t) const noexcept {
  // Integer nanoseconds modulo one revolution keep the phase exact over long runs.
  const auto rev_ns = static_cast<std::int64_t>(std::llround(60.0e9 / spec_.rpm));
  const std::int64_t dt = ((t - start_time_) % rev_ns + rev_ns) % rev_ns;
  double az = azimuth0_deg_ + 360.0 * static_cast<double>(dt) / static_cast<double>(rev_ns);
  if (az >= 360.0) az -= 360.0;
  return az;
}

Eigen::Vector3d LidarScanner::beam_direction(std::size_t laser, double az_deg) const noexcept {
  const double w = spec_.elevation_rad[laser];
  const double a = az_deg * kDegToRad;
  return {std::cos(w) * std::cos(a), -std::cos(w) * std::sin(a), std::sin(w)};
}

Eigen::Vector3d LidarScanner::beam_origin(std::size_t laser, double az_deg) const noexcept {
  const double a = az_deg * kDegToRad;
  return {spec_.horizontal_offset_m * std::cos(a), -spec_.horizontal_offset_m * std::sin(a),
          spec_.vertical_offset_m[laser]};
}

FiringSequence LidarScanner::fire(TimeNs t) {
  FiringSequence seq;
  seq.time = t;
  seq.azimuth_deg = azimuth_deg(t);
  const TrajectoryState s = trajectory_.at(to_seconds(t - start_time_));
  const double w = s.omega_body.norm();
  for (std::size_t i = 0; i < 16; ++i) {
    // Pose at this laser's own firing time (second-order in position, exact rotation step).
    const TimeNs tf = t + static_cast<TimeNs>(i) * spec_.firing_ns;
    const double dt = to_seconds(tf - t);
    const Eigen::Vector3d p = s.p + s.v * dt + 0.5 * s.a * dt * dt;
    Eigen::Matrix3d r = s.R;
    if (w > 1e-12) r = s.R * Eigen::AngleAxisd(w * dt, s.omega_body / w).toRotationMatrix();
    const Eigen::Matrix3d r_wl = r * lidar_in_imu_.linear();
    const Eigen::Vector3d p_wl = p + r * lidar_in_imu_.translation();
    const double az = azimuth_deg(tf);
    const Eigen::Vector3d o = p_wl + r_wl * beam_origin(i, az);
    const Eigen::Vector3d d = r_wl * beam_direction(i, az);
    cast_laser(o, d, seq.first[i], seq.last[i]);
  }
  return seq;
}

void LidarScanner::cast_laser(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                              LaserReturn& first, LaserReturn& last) {
  ++rays_;
  const RayHit hit = scene_.raycast(o, d, spec_.max_range_m);
  if (!hit.hit()) return;
  if (hit.material.transmission > 0.F &&
      rng_.uniform() < static_cast<double>(hit.material.transmission)) {
    // Foliage: a partial return from the leaves, the rest of the beam travels on.
    const LaserReturn near = measure(hit.t, hit.material.reflectivity, rng_.uniform(0.3, 0.6));
    const std::array<std::uint32_t, 1> ignore{hit.id};
    const RayHit behind = scene_.raycast(o, d, spec_.max_range_m, ignore);
    LaserReturn far;
    if (behind.hit()) far = measure(behind.t, behind.material.reflectivity, 0.6);
    if (near.range <= 0.0 || far.range <= 0.0) {
      first = near.range > 0.0 ? near : far;
      last = first;
      return;
    }
    first = near;
    last = far;
    return;
  }
  first = measure(hit.t, hit.material.reflectivity, 1.0);
  last = first;
}

LaserReturn LidarScanner::measure(double range, float reflectivity, double energy) {
  LaserReturn r;
  double p_drop = spec_.dropout_probability;
  const double far = 0.7 * spec_.max_range_m;
  if (range > far) {
    const double x = (range - far) / (spec_.max_range_m - far);
    p_drop += x * x * (1.0 - std::min(static_cast<double>(reflectivity), 100.0) / 110.0);
  }
  const double noise = rng_.normal() * spec_.range_sigma_m;
  const double jitter = rng_.normal() * 2.0;
  if (rng_.uniform() < p_drop) return r;
  const double measured = range + noise;
  if (measured < spec_.min_range_m || measured > spec_.max_range_m) return r;
  r.range = measured;
  r.intensity = static_cast<std::uint8_t>(
      std::clamp(std::round(static_cast<double>(reflectivity) * energy + jitter), 0.0, 255.0));
  return r;
}

}  // namespace lins::sim
