#include "tools/lins-sim/wave_field.hpp"

#include <cmath>
#include <numbers>

#include "tools/lins-sim/random.hpp"

namespace lins::sim {
namespace {

// Smootherstep 10u^3 - 15u^4 + 6u^5 on [0, 1] with its first and second derivative in u.
struct StepShape {
  double s, ds, dds;
};
StepShape step_shape(double u) noexcept {
  if (u <= 0.0) return {0.0, 0.0, 0.0};
  if (u >= 1.0) return {1.0, 0.0, 0.0};
  return {u * u * u * (10.0 + u * (-15.0 + 6.0 * u)), 30.0 * u * u * (1.0 - u) * (1.0 - u),
          60.0 * u * (1.0 - u) * (1.0 - 2.0 * u)};
}

}  // namespace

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
  for (const SmoothStep& st : steps_) {
    v += st.height * step_shape((st.normal.dot(p) - st.offset) / st.width).s;
  }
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
  for (const SmoothStep& st : steps_) {
    const StepShape sh = step_shape((st.normal.dot(p) - st.offset) / st.width);
    out.value += st.height * sh.s;
    out.gradient += (st.height * sh.ds / st.width) * st.normal;
    out.hessian +=
        (st.height * sh.dds / (st.width * st.width)) * (st.normal * st.normal.transpose());
  }
  return out;
}

double WaveField::max_slope() const noexcept {
  double bound = 0.0;
  for (const Wave& w : waves_) bound += std::abs(w.amplitude) * w.k.norm();
  for (const SmoothStep& st : steps_) bound += 1.875 * std::abs(st.height) / st.width;
  return bound;
}

}  // namespace lins::sim
