#include "tools/lins-sim/imu_errors.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "lins/common/angles.hpp"
#include "tools/lins-sim/random.hpp"

namespace lins::sim {
namespace {

constexpr std::uint64_t kImuErrorDraws = 0x494D552D455252ULL;  // "IMU-ERR": own stream

// MTi-G-710 class magnitudes (1-sigma bias instability ~40 ug and ~10 deg/h; warm-up drift up
// to 1 mg and 0.017 deg/s over minutes), each drawn between half and 1.5 times these.
constexpr double kAccelGaussMarkovSigma = 4.0e-4;  // m/s^2
constexpr double kGyroGaussMarkovSigma = 5.0e-5;   // rad/s
constexpr double kAccelDriftMax = 0.01;            // m/s^2
constexpr double kGyroDriftMax = 3.0e-4;           // rad/s

Eigen::Vector3d uniform3(SimRng& rng, double max_abs) {
  const double x = rng.uniform(-max_abs, max_abs);
  const double y = rng.uniform(-max_abs, max_abs);
  const double z = rng.uniform(-max_abs, max_abs);
  return {x, y, z};
}

TriadErrors draw_triad(const ImuErrorSpec& spec, double gm_sigma, double drift_max, SimRng& rng) {
  TriadErrors e;
  // Every value is drawn whatever the spec, so enabling one term never changes another.
  const Eigen::Vector3d scale = uniform3(rng, 1.0);
  Eigen::Matrix3d mis = Eigen::Matrix3d::Zero();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      const double u = rng.uniform(-1.0, 1.0);
      if (r != c) mis(r, c) = u;
    }
  }
  const double gm_factor = rng.uniform(0.5, 1.5);
  const double gm_tau = rng.uniform(60.0, 300.0);
  const Eigen::Vector3d drift = uniform3(rng, 1.0);
  const double drift_tau = rng.uniform(120.0, 600.0);
  if (spec.scale_max > 0.0) e.scale = scale * spec.scale_max;
  if (spec.misalignment_max_rad > 0.0) e.misalignment = mis * spec.misalignment_max_rad;
  if (spec.gauss_markov) {
    e.gauss_markov_sigma = gm_sigma * gm_factor;
    e.gauss_markov_tau_s = gm_tau;
  }
  if (spec.drift) {
    e.drift_amplitude = drift * drift_max;
    e.drift_tau_s = drift_tau;
  }
  return e;
}

}  // namespace

Eigen::Matrix3d TriadErrors::matrix() const {
  Eigen::Matrix3d m = misalignment;
  m.diagonal() = Eigen::Vector3d::Ones() + scale;
  return m;
}

Eigen::Vector3d TriadErrors::drift(double t) const {
  if (drift_tau_s <= 0.0) return Eigen::Vector3d::Zero();
  return drift_amplitude * (1.0 - std::exp(-t / drift_tau_s));
}

ImuErrorMode parse_imu_error_mode(const std::string& name) {
  if (name == "none") return ImuErrorMode::kNone;
  if (name == "ideal-bias") return ImuErrorMode::kIdealBias;
  if (name == "realistic") return ImuErrorMode::kRealistic;
  throw std::invalid_argument("--imu-errors none|ideal-bias|realistic, not '" + name + "'");
}

std::string imu_error_mode_name(ImuErrorMode mode) {
  switch (mode) {
    case ImuErrorMode::kNone:
      return "none";
    case ImuErrorMode::kIdealBias:
      return "ideal-bias";
    case ImuErrorMode::kRealistic:
      return "realistic";
  }
  return "?";
}

ImuErrorSpec imu_error_spec(ImuErrorMode mode) {
  ImuErrorSpec s;
  if (mode == ImuErrorMode::kRealistic) {
    s.scale_max = 0.003;
    s.misalignment_max_rad = 0.1 * kDegToRad;
    s.gauss_markov = true;
    s.drift = true;
  }
  return s;
}

ImuErrorModel draw_imu_errors(const ImuErrorSpec& spec, std::uint64_t seed) {
  SimRng rng(mix_seed(seed, kImuErrorDraws), RngStream::kImuNoise);
  ImuErrorModel m;
  m.accel = draw_triad(spec, kAccelGaussMarkovSigma, kAccelDriftMax, rng);
  m.gyro = draw_triad(spec, kGyroGaussMarkovSigma, kGyroDriftMax, rng);
  return m;
}

}  // namespace lins::sim
