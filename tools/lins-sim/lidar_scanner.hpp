// Fires the simulated lidar: each laser of a firing sequence is ray-cast at its own firing time
// from the lidar pose at that instant (IMU pose x lidar-in-IMU extrinsic), so a revolution is
// motion-distorted exactly as a real one. Returns carry range noise, dropouts and intensity;
// foliage can give a partial first return and a last return behind it.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "lins/common/time.hpp"
#include "tools/lins-sim/lidar_spec.hpp"
#include "tools/lins-sim/random.hpp"
#include "tools/lins-sim/scene.hpp"
#include "tools/lins-sim/trajectory.hpp"

namespace lins::sim {

struct LaserReturn {
  double range = 0.0;  ///< measured (noisy, not yet quantised) range, m; 0 = no return
  std::uint8_t intensity = 0;
};

struct FiringSequence {
  TimeNs time = 0;                      ///< first laser's firing time
  double azimuth_deg = 0.0;             ///< azimuth of the first firing, [0, 360)
  std::array<LaserReturn, 16> first{};  ///< nearest return (a partial foliage hit, or = last)
  std::array<LaserReturn, 16> last{};   ///< farthest return

  /// The return with the higher intensity (the nearer one on a tie).
  [[nodiscard]] const LaserReturn& strongest(std::size_t laser) const noexcept {
    return last[laser].intensity > first[laser].intensity ? last[laser] : first[laser];
  }
  /// Strongest, or the other return when the strongest is also the last (VLP-16 dual rule).
  [[nodiscard]] const LaserReturn& second_return(std::size_t laser) const noexcept {
    const LaserReturn& s = strongest(laser);
    return (&s == &last[laser]) ? first[laser] : s;
  }
};

class LidarScanner {
 public:
  LidarScanner(const LidarSensorSpec& spec, const Scene& scene, const Trajectory& trajectory,
               const Eigen::Isometry3d& lidar_in_imu, TimeNs start_time, std::uint64_t seed);

  /// Restarts the noise stream for one data packet, so dropping a packet (fault injection)
  /// never changes the noise of the others.
  void reseed(std::uint64_t packet_index);
  /// Fires one sequence starting at `t`.
  [[nodiscard]] FiringSequence fire(TimeNs t);
  /// Rotor azimuth in degrees [0, 360) at time t.
  [[nodiscard]] double azimuth_deg(TimeNs t) const noexcept;
  /// Beam direction and origin in the lidar frame for a laser at azimuth `az_deg`.
  [[nodiscard]] Eigen::Vector3d beam_direction(std::size_t laser, double az_deg) const noexcept;
  [[nodiscard]] Eigen::Vector3d beam_origin(std::size_t laser, double az_deg) const noexcept;
  [[nodiscard]] std::uint64_t rays_cast() const noexcept { return rays_; }
  [[nodiscard]] const LidarSensorSpec& spec() const noexcept { return spec_; }

 private:
  void cast_laser(const Eigen::Vector3d& o, const Eigen::Vector3d& d, LaserReturn& first,
                  LaserReturn& last);
  [[nodiscard]] LaserReturn measure(double range, float reflectivity, double energy);

  LidarSensorSpec spec_;
  const Scene& scene_;
  const Trajectory& trajectory_;
  Eigen::Isometry3d lidar_in_imu_;
  TimeNs start_time_;
  double azimuth0_deg_;
  SimRng rng_;
  std::uint64_t seed_;
  std::uint64_t rays_ = 0;
};

}  // namespace lins::sim
