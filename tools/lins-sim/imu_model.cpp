#include "tools/lins-sim/imu_model.hpp"

#include <cmath>

namespace lins::sim {

ImuModel::ImuModel(const ImuNoiseModel& noise, double rate_hz, std::uint64_t seed)
    : noise_(noise), dt_(1.0 / rate_hz), rng_(seed, RngStream::kImuNoise) {
  accel_bias_ = gaussian3() * noise_.accel_bias_initial;
  gyro_bias_ = gaussian3() * noise_.gyro_bias_initial;
  accel_bias0_ = accel_bias_;
  gyro_bias0_ = gyro_bias_;
}

Eigen::Vector3d ImuModel::gaussian3() {
  const double x = rng_.normal();
  const double y = rng_.normal();
  const double z = rng_.normal();
  return {x, y, z};
}

ImuReading ImuModel::sample(const TrajectoryState& truth) {
  const double white_scale = 1.0 / std::sqrt(dt_);
  const Eigen::Vector3d na = gaussian3() * (noise_.accel_density * white_scale);
  const Eigen::Vector3d ng = gaussian3() * (noise_.gyro_density * white_scale);
  ImuReading r;
  r.accel_bias = accel_bias_;
  r.gyro_bias = gyro_bias_;
  r.accel = truth.specific_force() + accel_bias_ + na;
  r.gyro = truth.omega_body + gyro_bias_ + ng;
  accel_bias_ += gaussian3() * (noise_.accel_bias_walk * std::sqrt(dt_));
  gyro_bias_ += gaussian3() * (noise_.gyro_bias_walk * std::sqrt(dt_));
  return r;
}

}  // namespace lins::sim
