// The vehicle's path on the ground plane, parameterised by horizontal arc length s. It is a chain
// of straight legs and turns whose curvature rises and falls with a quintic smootherstep, so the
// heading theta(s) is C3 and position C4: the specific force and angular rate derived from it
// (exactly, not by finite differences) are continuous, as a real vehicle's are.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace lins::sim {

struct PathSegment {
  double s0 = 0.0;          ///< arc length at the segment start, m
  double length = 0.0;      ///< m
  double theta0 = 0.0;      ///< heading at the start, rad (counter-clockwise from +x)
  double kappa_peak = 0.0;  ///< signed peak curvature, 1/m (0 = straight)
  double ramp = 0.3;        ///< fraction of the turn spent ramping curvature up (and down)
  [[nodiscard]] bool is_turn() const noexcept { return kappa_peak != 0.0; }
};

struct PlanarState {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();  ///< m, map frame
  double theta = 0.0;                           ///< heading, rad
  double kappa = 0.0;                           ///< curvature d theta / ds, 1/m
};

class PlanarPath {
 public:
  /// Drives through `waypoints` (first leg from waypoints[0] to waypoints[1]) turning at each
  /// inner waypoint with radius `radius`. Collinear waypoints need no turn. Throws
  /// std::invalid_argument when a leg is too short for the turns at its ends.
  PlanarPath(const std::vector<Eigen::Vector2d>& waypoints, double radius, double ramp = 0.3);

  [[nodiscard]] double length() const noexcept { return length_; }
  /// State at arc length s; beyond the end the path continues straight.
  [[nodiscard]] PlanarState at(double s) const noexcept;
  [[nodiscard]] const std::vector<PathSegment>& segments() const noexcept { return segments_; }
  /// Points every `step` metres (for corridor tests when placing scene objects).
  [[nodiscard]] std::vector<Eigen::Vector2d> sample(double step) const;

 private:
  struct Node {
    double s;
    Eigen::Vector2d p;
    std::size_t segment;
  };
  void add_segment(double length, double kappa_peak, double ramp);
  void build_nodes();

  std::vector<PathSegment> segments_;
  std::vector<Node> nodes_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double length_ = 0.0;
};

/// Heading at arc length s inside a segment (closed form).
[[nodiscard]] double segment_theta(const PathSegment& seg, double s) noexcept;
/// Curvature at arc length s inside a segment.
[[nodiscard]] double segment_kappa(const PathSegment& seg, double s) noexcept;
/// Distance from the tangent intersection to where a symmetric turn of `angle` (rad) with peak
/// radius `radius` starts (equal to where it ends, by symmetry).
[[nodiscard]] double turn_setback(double angle, double radius, double ramp) noexcept;

}  // namespace lins::sim
