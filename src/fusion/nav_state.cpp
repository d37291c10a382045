#include "lins/fusion/nav_state.hpp"

#include "lins/nav/strapdown.hpp"

namespace lins::fusion {

namespace {
nav::ImuReading reading(const ImuSample& s) {
  return {{s.accel[0], s.accel[1], s.accel[2]}, {s.gyro[0], s.gyro[1], s.gyro[2]}};
}
}  // namespace

void propagate(NavState& s, const ImuSample& a, const ImuSample& b) {
  const double dt = to_seconds(b.time - a.time);
  if (!(dt > 0.0) || dt > 1.0) {  // out of order or a long gap: keep the state, move the clock
    s.time = b.time;
    return;
  }
  nav::midpoint_step(s, reading(a), reading(b), dt);
  s.time = b.time;
}

}  // namespace lins::fusion
