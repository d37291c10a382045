// An MTi-G-710-class IMU: the exact specific force and angular rate of the trajectory plus
// white noise and a random-walk bias per axis (discrete form: white sigma = density * sqrt(rate),
// bias step sigma = walk * sqrt(dt)). Earth rotation is not simulated.
#pragma once

#include <Eigen/Core>

#include "tools/lins-sim/random.hpp"
#include "tools/lins-sim/trajectory.hpp"

namespace lins::sim {

struct ImuNoiseModel {
  double accel_density = 60e-6 * kGravity;  ///< m/s^2/sqrt(Hz) (MTi-G-710: 60 ug/sqrt(Hz))
  double gyro_density = 1.7453e-4;          ///< rad/s/sqrt(Hz) (0.01 deg/s/sqrt(Hz))
  double accel_bias_walk = 1.0e-4;          ///< m/s^3/sqrt(Hz)
  double gyro_bias_walk = 1.0e-5;           ///< rad/s^2/sqrt(Hz)
  double accel_bias_initial = 0.02;         ///< sigma of the turn-on bias, m/s^2
  double gyro_bias_initial = 1.5e-3;        ///< sigma of the turn-on bias, rad/s
};

struct ImuReading {
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();       ///< measured specific force, m/s^2
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();        ///< measured angular rate, rad/s
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();  ///< true bias at this sample
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();
};

class ImuModel {
 public:
  ImuModel(const ImuNoiseModel& noise, double rate_hz, std::uint64_t seed);

  /// Next sample for the given true state (call once per sample, in order).
  [[nodiscard]] ImuReading sample(const TrajectoryState& truth);
  [[nodiscard]] const Eigen::Vector3d& initial_accel_bias() const noexcept { return accel_bias0_; }
  [[nodiscard]] const Eigen::Vector3d& initial_gyro_bias() const noexcept { return gyro_bias0_; }

 private:
  Eigen::Vector3d gaussian3();

  ImuNoiseModel noise_;
  double dt_;
  SimRng rng_;
  Eigen::Vector3d accel_bias_;
  Eigen::Vector3d gyro_bias_;
  Eigen::Vector3d accel_bias0_;
  Eigen::Vector3d gyro_bias0_;
};

}  // namespace lins::sim
