// A smooth scalar field on the ground plane: a sum of plane waves a sin(k . p + phi) and of
// smooth steps (height h rising with a quintic smootherstep across a band, e.g. a car-park ramp
// between two levels), with its exact gradient and Hessian. Used for road elevation (the ground
// the lidar sees and the vehicle drives on) and for suspension bumps in height, roll and pitch.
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

/// height * S((n . p - offset) / width), S the smootherstep clamped to [0, 1] (C2: slope and
/// curvature are zero where the step starts and ends).
struct SmoothStep {
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();  ///< unit direction of the rise
  double offset = 0.0;                                ///< m along normal where the rise starts
  double width = 1.0;                                 ///< m
  double height = 0.0;                                ///< m
};

struct FieldValue {
  double value = 0.0;
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
  Eigen::Matrix2d hessian = Eigen::Matrix2d::Zero();
};

class WaveField {
 public:
  WaveField() = default;
  explicit WaveField(std::vector<Wave> waves, std::vector<SmoothStep> steps = {})
      : waves_(std::move(waves)), steps_(std::move(steps)) {}

  /// `count` waves with random directions, wavelengths in [min_wavelength, max_wavelength] and
  /// amplitudes summing to `amplitude`.
  static WaveField random(SimRng& rng, int count, double amplitude, double min_wavelength,
                          double max_wavelength);

  [[nodiscard]] double value(const Eigen::Vector2d& p) const noexcept;
  [[nodiscard]] FieldValue eval(const Eigen::Vector2d& p) const noexcept;
  [[nodiscard]] bool empty() const noexcept { return waves_.empty() && steps_.empty(); }
  [[nodiscard]] const std::vector<Wave>& waves() const noexcept { return waves_; }
  /// Upper bound of the gradient norm anywhere (sum of |a k| and the steps' peak slopes).
  [[nodiscard]] double max_slope() const noexcept;

 private:
  std::vector<Wave> waves_;
  std::vector<SmoothStep> steps_;
};

}  // namespace lins::sim
