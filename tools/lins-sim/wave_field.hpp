// A smooth scalar field on the ground plane: a sum of plane waves a sin(k . p + phi), with its
// exact gradient and Hessian. Used for road elevation (the ground the lidar sees and the vehicle
// drives on) and for suspension bumps in height, roll and pitch.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace lins::sim {

class SimRng;

struct Wave {
  Eigen::Vector2d k = Eigen::Vector2d::Zero();  ///< wave vector, rad/m
  double amplitude = 0.0;
  double phase = 0.0;
};

struct FieldValue {
  double value = 0.0;
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
  Eigen::Matrix2d hessian = Eigen::Matrix2d::Zero();
};

class WaveField {
 public:
  WaveField() = default;
  explicit WaveField(std::vector<Wave> waves) : waves_(std::move(waves)) {}

  /// `count` waves with random directions, wavelengths in [min_wavelength, max_wavelength] and
  /// amplitudes summing to `amplitude`.
  static WaveField random(SimRng& rng, int count, double amplitude, double min_wavelength,
                          double max_wavelength);

  [[nodiscard]] double value(const Eigen::Vector2d& p) const noexcept;
  [[nodiscard]] FieldValue eval(const Eigen::Vector2d& p) const noexcept;
  [[nodiscard]] bool empty() const noexcept { return waves_.empty(); }

 private:
  std::vector<Wave> waves_;
};

}  // namespace lins::sim
