#include "lins/fusion/nav_state.hpp"

namespace lins::fusion {

namespace {
Eigen::Vector3d vec(const std::array<double, 3>& a) {
  return {a[0], a[1], a[2]};
}

Eigen::Quaterniond quat_exp(const Eigen::Vector3d& w) {
  const double th = w.norm();
  if (th < 1e-12)
    return Eigen::Quaterniond(1.0, 0.5 * w.x(), 0.5 * w.y(), 0.5 * w.z()).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(th, w / th));
}
}  // namespace

void propagate(NavState& s, const ImuSample& a, const ImuSample& b) {
  const double dt = to_seconds(b.time - a.time);
  if (!(dt > 0.0) || dt > 1.0) {  // out of order or a long gap: keep the state, move the clock
    s.time = b.time;
    return;
  }
  const Eigen::Vector3d w = 0.5 * (vec(a.gyro) + vec(b.gyro)) - s.bg;
  const Eigen::Matrix3d r0 = s.q.toRotationMatrix();
  const Eigen::Quaterniond q1 = (s.q * quat_exp(w * dt)).normalized();
  const Eigen::Vector3d acc =
      0.5 * (r0 * (vec(a.accel) - s.ba) + q1.toRotationMatrix() * (vec(b.accel) - s.ba)) + s.g;
  s.p += s.v * dt + 0.5 * acc * dt * dt;
  s.v += acc * dt;
  s.q = q1;
  s.time = b.time;
}

}  // namespace lins::fusion
