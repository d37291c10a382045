// Deterministic IMU errors beyond white noise and the random-walk bias the estimator models:
// per-axis scale-factor errors, axis misalignment (non-orthogonality), a first-order
// Gauss-Markov bias (bias instability) and a slow temperature-like warm-up drift of the bias.
// The true values are drawn from the seed (their own random streams) and recorded in meta.json.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace lins::sim {

/// The errors of one triad (accelerometer or gyro). Measured = M * true + bias terms, with
/// M = diag(1 + scale) + misalignment.
struct TriadErrors {
  Eigen::Vector3d scale = Eigen::Vector3d::Zero();         ///< scale-factor error, 0.003 = +0.3 %
  Eigen::Matrix3d misalignment = Eigen::Matrix3d::Zero();  ///< off-diagonal coupling, rad
  double gauss_markov_sigma = 0.0;  ///< stationary 1-sigma of the Gauss-Markov bias (SI units)
  double gauss_markov_tau_s = 0.0;  ///< its correlation time, s (0 = none)
  Eigen::Vector3d drift_amplitude = Eigen::Vector3d::Zero();  ///< warm-up drift end value
  double drift_tau_s = 0.0;  ///< drift(t) = amplitude (1 - exp(-t / tau)), t since the start

  [[nodiscard]] Eigen::Matrix3d matrix() const;
  [[nodiscard]] bool has_matrix() const noexcept {
    return !scale.isZero(0.0) || !misalignment.isZero(0.0);
  }
  [[nodiscard]] bool has_bias_terms() const noexcept {
    return gauss_markov_tau_s > 0.0 || drift_tau_s > 0.0;
  }
  [[nodiscard]] Eigen::Vector3d drift(double t) const;
};

struct ImuErrorModel {
  TriadErrors accel;
  TriadErrors gyro;
  [[nodiscard]] bool any() const noexcept {
    return accel.has_matrix() || gyro.has_matrix() || accel.has_bias_terms() ||
           gyro.has_bias_terms();
  }
};

/// --imu-errors: none (ideal sensor), ideal-bias (white noise, turn-on bias and random walk:
/// what the estimator models), realistic (ideal-bias plus everything in ImuErrorModel).
enum class ImuErrorMode : std::uint8_t { kNone, kIdealBias, kRealistic };

/// Parses "none" | "ideal-bias" | "realistic"; throws std::invalid_argument.
[[nodiscard]] ImuErrorMode parse_imu_error_mode(const std::string& name);
[[nodiscard]] std::string imu_error_mode_name(ImuErrorMode mode);

/// What to draw: maxima of the uniform scale / misalignment draws and whether the
/// Gauss-Markov and drift terms are on.
struct ImuErrorSpec {
  double scale_max = 0.0;             ///< fraction, per axis
  double misalignment_max_rad = 0.0;  ///< per off-diagonal element
  bool gauss_markov = false;
  bool drift = false;
};

/// The spec of a mode (realistic: 0.3 % scale, 0.1 deg misalignment, Gauss-Markov, drift).
[[nodiscard]] ImuErrorSpec imu_error_spec(ImuErrorMode mode);

/// Draws the true errors from `seed` (the same seed and spec give the same errors).
[[nodiscard]] ImuErrorModel draw_imu_errors(const ImuErrorSpec& spec, std::uint64_t seed);

}  // namespace lins::sim
