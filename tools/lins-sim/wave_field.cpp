#include "tools/lins-sim/wave_field.hpp"

#include <cmath>
#include <numbers>

#include "tools/lins-sim/random.hpp"

namespace lins::sim {

WaveField WaveField::random(SimRng& rng, int count, double amplitude, double min_wavelength,
                            double max_wavelength) {
  std::vector<Wave> waves;
  for (int i = 0; i < count; ++i) {
    const double dir = rng.uniform(0.0, 2.0 * std::numbers::pi);
    const double wavelength = rng.uniform(min_wavelength, max_wavelength);
    const double k = 2.0 * std::numbers::pi / wavelength;
    Wave w;
    w.k = Eigen::Vector2d(k * std::cos(dir), k * std::sin(dir));
    w.amplitude = amplitude / count;
    w.phase = rng.uniform(0.0, 2.0 * std::numbers::pi);
    waves.push_back(w);
  }
  return WaveField(std::move(waves));
}

double WaveField::value(const Eigen::Vector2d& p) const noexcept {
  double v = 0.0;
  for (const Wave& w : waves_) v += w.amplitude * std::sin(w.k.dot(p) + w.phase);
  return v;
}

FieldValue WaveField::eval(const Eigen::Vector2d& p) const noexcept {
  FieldValue out;
  for (const Wave& w : waves_) {
    const double arg = w.k.dot(p) + w.phase;
    const double s = std::sin(arg);
    const double c = std::cos(arg);
    out.value += w.amplitude * s;
    out.gradient += w.amplitude * c * w.k;
    out.hessian -= w.amplitude * s * (w.k * w.k.transpose());
  }
  return out;
}

}  // namespace lins::sim
