#include "tools/lins-sim/planar_path.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace lins::sim {
namespace {

// Quintic smootherstep S(x) = 10x^3 - 15x^4 + 6x^5 and its integral from 0.
double smootherstep(double x) noexcept {
  return x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
}
double smootherstep_integral(double x) noexcept {
  return x * x * x * x * (2.5 + x * (-3.0 + x));
}

// Normalised curvature shape w(u) on [0, 1] and its integral W(u) (W(1) = 1 - ramp).
double shape(double u, double r) noexcept {
  if (u < r) return smootherstep(u / r);
  if (u > 1.0 - r) return smootherstep((1.0 - u) / r);
  return 1.0;
}
double shape_integral(double u, double r) noexcept {
  if (u < r) return r * smootherstep_integral(u / r);
  if (u <= 1.0 - r) return 0.5 * r + (u - r);
  return (1.0 - 1.5 * r) + r * (0.5 - smootherstep_integral((1.0 - u) / r));
}

// 6-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr std::array<double, 6> kGlX{-0.9324695142031521, -0.6612093864662645, -0.2386191860831969,
                                     0.2386191860831969,  0.6612093864662645,  0.9324695142031521};
constexpr std::array<double, 6> kGlW{0.1713244923791704, 0.3607615730481386, 0.4679139345726910,
                                     0.4679139345726910, 0.3607615730481386, 0.1713244923791704};

// Integral of (cos theta, sin theta) over [a, b] inside one segment.
Eigen::Vector2d integrate_heading(const PathSegment& seg, double a, double b) noexcept {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  const double half = 0.5 * (b - a);
  const double mid = 0.5 * (a + b);
  for (std::size_t i = 0; i < kGlX.size(); ++i) {
    const double th = segment_theta(seg, mid + half * kGlX[i]);
    sum += kGlW[i] * Eigen::Vector2d(std::cos(th), std::sin(th));
  }
  return sum * half;
}

double wrap_angle(double a) noexcept {
  while (a > std::numbers::pi) a -= 2.0 * std::numbers::pi;
  while (a < -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

}  // namespace

double segment_theta(const PathSegment& seg, double s) noexcept {
  if (!seg.is_turn()) return seg.theta0;
  const double u = std::clamp((s - seg.s0) / seg.length, 0.0, 1.0);
  return seg.theta0 + seg.kappa_peak * seg.length * shape_integral(u, seg.ramp);
}

double segment_kappa(const PathSegment& seg, double s) noexcept {
  if (!seg.is_turn()) return 0.0;
  const double u = std::clamp((s - seg.s0) / seg.length, 0.0, 1.0);
  return seg.kappa_peak * shape(u, seg.ramp);
}

double turn_setback(double angle, double radius, double ramp) noexcept {
  PathSegment seg;
  seg.length = std::abs(angle) * radius / (1.0 - ramp);
  seg.kappa_peak = (angle > 0 ? 1.0 : -1.0) / radius;
  seg.ramp = ramp;
  Eigen::Vector2d end = Eigen::Vector2d::Zero();
  constexpr int kPieces = 64;
  for (int i = 0; i < kPieces; ++i) {
    end += integrate_heading(seg, seg.length * i / kPieces, seg.length * (i + 1) / kPieces);
  }
  // Incoming line y = 0; outgoing line through `end` with heading `angle`.
  return end.x() - end.y() / std::tan(angle);
}

PlanarPath::PlanarPath(const std::vector<Eigen::Vector2d>& waypoints, double radius, double ramp) {
  if (waypoints.size() < 2) throw std::invalid_argument("PlanarPath: need two waypoints");
  origin_ = waypoints.front();
  const std::size_t legs = waypoints.size() - 1;
  std::vector<double> heading(legs);
  std::vector<double> leg_length(legs);
  for (std::size_t i = 0; i < legs; ++i) {
    const Eigen::Vector2d d = waypoints[i + 1] - waypoints[i];
    heading[i] = std::atan2(d.y(), d.x());
    leg_length[i] = d.norm();
  }
  std::vector<double> turn(legs, 0.0);  // turn at the end of leg i
  std::vector<double> setback(legs, 0.0);
  for (std::size_t i = 0; i + 1 < legs; ++i) {
    turn[i] = wrap_angle(heading[i + 1] - heading[i]);
    if (std::abs(turn[i]) > 1e-9) setback[i] = turn_setback(turn[i], radius, ramp);
  }
  double theta = heading[0];
  for (std::size_t i = 0; i < legs; ++i) {
    const double straight = leg_length[i] - setback[i] - (i > 0 ? setback[i - 1] : 0.0);
    if (straight < 0.0) throw std::invalid_argument("PlanarPath: leg too short for its turns");
    if (straight > 0.0) add_segment(straight, 0.0, ramp);
    if (std::abs(turn[i]) > 1e-9) {
      add_segment(std::abs(turn[i]) * radius / (1.0 - ramp), (turn[i] > 0 ? 1.0 : -1.0) / radius,
                  ramp);
    }
  }
  segments_.front().theta0 = theta;
  for (std::size_t i = 1; i < segments_.size(); ++i) {
    const PathSegment& prev = segments_[i - 1];
    segments_[i].theta0 = segment_theta(prev, prev.s0 + prev.length);
  }
  build_nodes();
}

void PlanarPath::add_segment(double length, double kappa_peak, double ramp) {
  PathSegment seg;
  seg.s0 = length_;
  seg.length = length;
  seg.kappa_peak = kappa_peak;
  seg.ramp = ramp;
  segments_.push_back(seg);
  length_ += length;
}

void PlanarPath::build_nodes() {
  constexpr double kStep = 0.5;
  Eigen::Vector2d p = origin_;
  for (std::size_t k = 0; k < segments_.size(); ++k) {
    const PathSegment& seg = segments_[k];
    const int pieces = std::max(1, static_cast<int>(std::ceil(seg.length / kStep)));
    for (int i = 0; i < pieces; ++i) {
      const double a = seg.s0 + seg.length * i / pieces;
      const double b = seg.s0 + seg.length * (i + 1) / pieces;
      nodes_.push_back({a, p, k});
      p += integrate_heading(seg, a, b);
    }
  }
  nodes_.push_back({length_, p, segments_.size() - 1});
}

PlanarState PlanarPath::at(double s) const noexcept {
  PlanarState out;
  if (s >= length_) {
    const PathSegment& last = segments_.back();
    out.theta = segment_theta(last, length_);
    out.p =
        nodes_.back().p + (s - length_) * Eigen::Vector2d(std::cos(out.theta), std::sin(out.theta));
    return out;
  }
  s = std::max(s, 0.0);
  auto it = std::upper_bound(nodes_.begin(), nodes_.end(), s,
                             [](double v, const Node& n) { return v < n.s; });
  const Node& node = *(it == nodes_.begin() ? it : it - 1);
  const PathSegment& seg = segments_[node.segment];
  out.p = node.p + integrate_heading(seg, node.s, s);
  out.theta = segment_theta(seg, s);
  out.kappa = segment_kappa(seg, s);
  return out;
}

std::vector<Eigen::Vector2d> PlanarPath::sample(double step) const {
  std::vector<Eigen::Vector2d> out;
  for (double s = 0.0; s <= length_; s += step) out.push_back(at(s).p);
  out.push_back(at(length_).p);
  return out;
}

}  // namespace lins::sim
