// An MTi-G-710-class IMU: the exact specific force and angular rate of the trajectory plus
// white noise and a random-walk bias per axis (discrete form: white sigma = density * sqrt(rate),
// bias step sigma = walk * sqrt(dt)); optionally (ImuErrorModel) scale-factor errors,
// misalignment, a Gauss-Markov bias and a warm-up drift. Earth rotation is not simulated.
#pragma once

#include <Eigen/Core>

#include "tools/lins-sim/imu_errors.hpp"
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
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();  ///< true total bias at this sample
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();
};

class ImuModel {
 public:
  /// `errors` beyond white noise and random walk draw from their own random stream, so the
  /// noise and walk of a seed are the same with and without them.
  ImuModel(const ImuNoiseModel& noise, double rate_hz, std::uint64_t seed,
           const ImuErrorModel& errors = {});

  /// Next sample for the given true state (call once per sample, in order).
  [[nodiscard]] ImuReading sample(const TrajectoryState& truth);
  /// Bias of the first sample (turn-on bias plus the Gauss-Markov state).
  [[nodiscard]] const Eigen::Vector3d& initial_accel_bias() const noexcept { return accel_bias0_; }
  [[nodiscard]] const Eigen::Vector3d& initial_gyro_bias() const noexcept { return gyro_bias0_; }

 private:
  Eigen::Vector3d gaussian3();
  Eigen::Vector3d error_gaussian3();
  void apply_errors(const TrajectoryState& truth, const Eigen::Vector3d& na,
                    const Eigen::Vector3d& ng, ImuReading& r);
  void step_gauss_markov();

  ImuNoiseModel noise_;
  double dt_;
  SimRng rng_;
  Eigen::Vector3d accel_bias_;  ///< turn-on bias + random walk
  Eigen::Vector3d gyro_bias_;
  Eigen::Vector3d accel_bias0_;
  Eigen::Vector3d gyro_bias0_;
  ImuErrorModel errors_;
  bool has_errors_;
  Eigen::Matrix3d accel_matrix_;
  Eigen::Matrix3d gyro_matrix_;
  SimRng error_rng_;  ///< Gauss-Markov driving noise
  Eigen::Vector3d accel_gm_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_gm_ = Eigen::Vector3d::Zero();
  std::uint64_t samples_ = 0;
};

}  // namespace lins::sim
