#include "tools/lins-sim/speed_profile.hpp"

#include <algorithm>
#include <cmath>

#include "tools/lins-sim/random.hpp"

namespace lins::sim {
namespace {

double smootherstep(double x) noexcept {
  return x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
}
double smootherstep_rate(double x) noexcept {
  return 30.0 * x * x * (1.0 - x) * (1.0 - x);
}
double smootherstep_integral(double x) noexcept {
  return x * x * x * x * (2.5 + x * (-3.0 + x));
}

// Smootherstep peak rate is 1.875: a blend from v0 to v1 with peak acceleration `accel` lasts
// 1.875 |v1 - v0| / accel and covers duration (v0 + v1) / 2.
double blend_duration(double v0, double v1, double accel) noexcept {
  return 1.875 * std::abs(v1 - v0) / accel;
}
double blend_distance(double v0, double v1, double accel) noexcept {
  return blend_duration(v0, v1, accel) * 0.5 * (v0 + v1);
}

}  // namespace

SpeedProfile::SpeedProfile(const PlanarPath& path, const DrivingStyle& style, SimRng& rng) {
  if (style.rest_s > 0.0) push(style.rest_s, 0.0, 0.0);
  const auto& segs = path.segments();
  double v = 0.0;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const PathSegment& seg = segs[i];
    if (seg.is_turn()) {
      push(seg.length / v, v, v);
      continue;
    }
    double v_out = style.cruise_max;
    if (i + 1 < segs.size()) {
      const double radius = 1.0 / std::abs(segs[i + 1].kappa_peak);
      v_out = std::min(style.turn_speed_max, std::sqrt(style.lateral_accel_max * radius));
    }
    const double cruise = rng.uniform(style.cruise_min, style.cruise_max);
    plan_straight(seg.length, v, v_out, std::max({cruise, v_out}), style.longitudinal_accel);
    v = pieces_.back().v1;
  }
}

void SpeedProfile::push(double duration, double v0, double v1) {
  SpeedPiece p;
  if (!pieces_.empty()) {
    const SpeedPiece& prev = pieces_.back();
    p.t0 = prev.t0 + prev.duration;
    p.s0 = prev.s0 + prev.duration * 0.5 * (prev.v0 + prev.v1);
  }
  p.duration = duration;
  p.v0 = v0;
  p.v1 = v1;
  pieces_.push_back(p);
}

void SpeedProfile::plan_straight(double length, double v_in, double v_out, double v_cruise,
                                 double accel) {
  // Lower the cruise speed until speeding up and braking fit into the leg.
  double lo = std::max(v_in, v_out);
  double hi = std::max(v_cruise, lo);
  auto needed = [&](double vc) {
    return blend_distance(v_in, vc, accel) + blend_distance(vc, v_out, accel);
  };
  if (needed(lo) > length) {
    // Not even a direct blend fits at this acceleration: blend over the whole leg.
    push(2.0 * length / (v_in + v_out), v_in, v_out);
    return;
  }
  if (needed(hi) > length) {
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (needed(mid) > length ? hi : lo) = mid;
    }
    hi = lo;
  }
  const double vc = hi;
  if (vc != v_in) push(blend_duration(v_in, vc, accel), v_in, vc);
  const double cruise = length - needed(vc);
  if (cruise > 0.0 && vc > 0.0) push(cruise / vc, vc, vc);
  if (vc != v_out) push(blend_duration(vc, v_out, accel), vc, v_out);
}

double SpeedProfile::duration() const noexcept {
  return pieces_.back().t0 + pieces_.back().duration;
}

double SpeedProfile::first_time_at_speed(double v) const noexcept {
  for (const SpeedPiece& p : pieces_) {
    if (p.v0 >= v) return p.t0;
    if (p.v1 < v) continue;
    // The blend rises monotonically from v0 to v1: bisect smootherstep(u) = (v - v0) / dv.
    const double target = (v - p.v0) / (p.v1 - p.v0);
    double lo = 0.0;
    double hi = 1.0;
    for (int it = 0; it < 64 && (hi - lo) * p.duration > 1e-9; ++it) {
      const double mid = 0.5 * (lo + hi);
      (smootherstep(mid) < target ? lo : hi) = mid;
    }
    return p.t0 + hi * p.duration;
  }
  return -1.0;
}

ArcState SpeedProfile::at(double t_recording) const noexcept {
  const double t = t_recording + start_time_;
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                             [](double v, const SpeedPiece& p) { return v < p.t0; });
  const SpeedPiece& p = *(it == pieces_.begin() ? it : it - 1);
  ArcState out;
  const double dt = std::max(t - p.t0, 0.0);
  if (dt >= p.duration) {
    out.v = p.v1;
    out.s = p.s0 + p.duration * 0.5 * (p.v0 + p.v1) + (dt - p.duration) * p.v1;
    return out;
  }
  const double u = dt / p.duration;
  const double dv = p.v1 - p.v0;
  out.s = p.s0 + p.v0 * dt + dv * p.duration * smootherstep_integral(u);
  out.v = p.v0 + dv * smootherstep(u);
  out.a = dv * smootherstep_rate(u) / p.duration;
  return out;
}

}  // namespace lins::sim
