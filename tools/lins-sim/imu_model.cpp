#include "tools/lins-sim/imu_model.hpp"

#include <cmath>

namespace lins::sim {
namespace {

constexpr std::uint64_t kGaussMarkovNoise = 0x494D552D474D4EULL;  // "IMU-GMN": own stream

}  // namespace

ImuModel::ImuModel(const ImuNoiseModel& noise, double rate_hz, std::uint64_t seed,
                   const ImuErrorModel& errors)
    : noise_(noise),
      dt_(1.0 / rate_hz),
      rng_(seed, RngStream::kImuNoise),
      errors_(errors),
      has_errors_(errors.any()),
      accel_matrix_(errors.accel.matrix()),
      gyro_matrix_(errors.gyro.matrix()),
      error_rng_(mix_seed(seed, kGaussMarkovNoise), RngStream::kImuNoise) {
  accel_bias_ = gaussian3() * noise_.accel_bias_initial;
  gyro_bias_ = gaussian3() * noise_.gyro_bias_initial;
  accel_bias0_ = accel_bias_;
  gyro_bias0_ = gyro_bias_;
  if (!has_errors_) return;
  // The Gauss-Markov bias starts in its stationary distribution.
  accel_gm_ = error_gaussian3() * errors_.accel.gauss_markov_sigma;
  gyro_gm_ = error_gaussian3() * errors_.gyro.gauss_markov_sigma;
  accel_bias0_ += accel_gm_;
  gyro_bias0_ += gyro_gm_;
}

Eigen::Vector3d ImuModel::gaussian3() {
  const double x = rng_.normal();
  const double y = rng_.normal();
  const double z = rng_.normal();
  return {x, y, z};
}

Eigen::Vector3d ImuModel::error_gaussian3() {
  const double x = error_rng_.normal();
  const double y = error_rng_.normal();
  const double z = error_rng_.normal();
  return {x, y, z};
}

void ImuModel::step_gauss_markov() {
  // Exact discretisation of db = -b / tau dt + q dW with stationary sigma.
  auto step = [&](const TriadErrors& e, Eigen::Vector3d& b) {
    if (e.gauss_markov_tau_s <= 0.0) return;
    const double phi = std::exp(-dt_ / e.gauss_markov_tau_s);
    b = phi * b + error_gaussian3() * (e.gauss_markov_sigma * std::sqrt(1.0 - phi * phi));
  };
  step(errors_.accel, accel_gm_);
  step(errors_.gyro, gyro_gm_);
}

void ImuModel::apply_errors(const TrajectoryState& truth, const Eigen::Vector3d& na,
                            const Eigen::Vector3d& ng, ImuReading& r) {
  const double t = static_cast<double>(samples_) * dt_;
  r.accel_bias = accel_bias_ + accel_gm_ + errors_.accel.drift(t);
  r.gyro_bias = gyro_bias_ + gyro_gm_ + errors_.gyro.drift(t);
  r.accel = accel_matrix_ * truth.specific_force() + r.accel_bias + na;
  r.gyro = gyro_matrix_ * truth.omega_body + r.gyro_bias + ng;
  step_gauss_markov();
}

ImuReading ImuModel::sample(const TrajectoryState& truth) {
  const double white_scale = 1.0 / std::sqrt(dt_);
  const Eigen::Vector3d na = gaussian3() * (noise_.accel_density * white_scale);
  const Eigen::Vector3d ng = gaussian3() * (noise_.gyro_density * white_scale);
  ImuReading r;
  if (has_errors_) {
    apply_errors(truth, na, ng, r);
  } else {
    r.accel_bias = accel_bias_;
    r.gyro_bias = gyro_bias_;
    r.accel = truth.specific_force() + accel_bias_ + na;
    r.gyro = truth.omega_body + gyro_bias_ + ng;
  }
  accel_bias_ += gaussian3() * (noise_.accel_bias_walk * std::sqrt(dt_));
  gyro_bias_ += gaussian3() * (noise_.gyro_bias_walk * std::sqrt(dt_));
  ++samples_;
  return r;
}

}  // namespace lins::sim
