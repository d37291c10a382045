// Speed along the path as a function of time: pieces that blend between two speeds with a quintic
// smootherstep (acceleration and jerk continuous), so s(t), ds/dt and d2s/dt2 are closed form.
#pragma once

#include <vector>

#include "tools/lins-sim/planar_path.hpp"

namespace lins::sim {

class SimRng;

struct SpeedPiece {
  double t0 = 0.0;        ///< s
  double duration = 0.0;  ///< s
  double s0 = 0.0;        ///< arc length at t0, m
  double v0 = 0.0;        ///< m/s at t0
  double v1 = 0.0;        ///< m/s at t0 + duration
};

struct ArcState {
  double s = 0.0;  ///< m
  double v = 0.0;  ///< ds/dt, m/s
  double a = 0.0;  ///< d2s/dt2, m/s^2
};

/// How a scene drives: cruise speeds, cornering and acceleration limits.
struct DrivingStyle {
  double rest_s = 3.0;              ///< at rest before moving
  double cruise_min = 5.0;          ///< m/s
  double cruise_max = 10.0;         ///< m/s
  double turn_speed_max = 6.0;      ///< m/s
  double lateral_accel_max = 2.5;   ///< m/s^2 in turns
  double longitudinal_accel = 1.5;  ///< peak m/s^2 when speeding up or braking
};

class SpeedProfile {
 public:
  /// Plans speeds over every segment of `path`: rest (none when rest_s is 0: the vehicle
  /// drives off at once), then per straight a random cruise speed, braking to each turn's
  /// speed, constant speed through turns.
  SpeedProfile(const PlanarPath& path, const DrivingStyle& style, SimRng& rng);

  /// State at `t` seconds after the recording start (plan time t + start_time()).
  [[nodiscard]] ArcState at(double t) const noexcept;
  /// Time at which the plan ends (the vehicle then keeps its last speed), plan time.
  [[nodiscard]] double duration() const noexcept;
  /// First plan time at which the speed reaches `v` m/s (to within 1e-9 s), or a negative
  /// value when it never does.
  [[nodiscard]] double first_time_at_speed(double v) const noexcept;
  /// Starts the recording at plan time `t` (mid-drive, as after a restart); 0 by default.
  void start_at(double t) noexcept { start_time_ = t; }
  [[nodiscard]] double start_time() const noexcept { return start_time_; }
  [[nodiscard]] const std::vector<SpeedPiece>& pieces() const noexcept { return pieces_; }

 private:
  void push(double duration, double v0, double v1);
  void plan_straight(double length, double v_in, double v_out, double v_cruise, double accel);

  std::vector<SpeedPiece> pieces_;
  double start_time_ = 0.0;
};

}  // namespace lins::sim
