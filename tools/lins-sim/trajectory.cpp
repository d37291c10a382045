#include "tools/lins-sim/trajectory.hpp"

#include <cmath>
#include <utility>

namespace lins::sim {
namespace {

// Value, first and second time derivative of a sum of sines.
Eigen::Vector3d oscillate(const std::vector<Oscillation>& terms, double t) noexcept {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (const Oscillation& o : terms) {
    const double arg = o.omega * t + o.phase;
    const double s = std::sin(arg);
    out += o.amplitude * Eigen::Vector3d(s, o.omega * std::cos(arg), -o.omega * o.omega * s);
  }
  return out;
}

// Adds the vibration at time t to position / velocity / acceleration and to the Euler angles
// and their rates (exact derivatives, so the IMU still measures the ground truth).
void add_vibration(const BodyVibration& vib, double t, TrajectoryState& out, Eigen::Vector3d& euler,
                   Eigen::Vector3d& euler_rate) noexcept {
  for (int axis = 0; axis < 3; ++axis) {
    const auto i = static_cast<std::size_t>(axis);
    const Eigen::Vector3d lin = oscillate(vib.linear[i], t);
    out.p[axis] += lin[0];
    out.v[axis] += lin[1];
    out.a[axis] += lin[2];
    const Eigen::Vector3d ang = oscillate(vib.angular[i], t);
    euler[axis] += ang[0];
    euler_rate[axis] += ang[1];
  }
}

}  // namespace

bool BodyVibration::empty() const noexcept {
  for (std::size_t i = 0; i < 3; ++i) {
    if (!linear[i].empty() || !angular[i].empty()) return false;
  }
  return true;
}

Eigen::Matrix3d rotation_from_euler(double roll, double pitch, double yaw) noexcept {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d body_rate_from_euler(const Eigen::Vector3d& e, const Eigen::Vector3d& de) noexcept {
  const double sr = std::sin(e.x());
  const double cr = std::cos(e.x());
  const double sp = std::sin(e.y());
  const double cp = std::cos(e.y());
  return {de.x() - de.z() * sp, de.y() * cr + de.z() * sr * cp, -de.y() * sr + de.z() * cr * cp};
}

Trajectory::Trajectory(PlanarPath path, SpeedProfile speed, const WaveField* road, VehicleBody body)
    : path_(std::move(path)), speed_(std::move(speed)), road_(road), body_(std::move(body)) {}

TrajectoryState Trajectory::at(double t) const noexcept {
  const ArcState arc = speed_.at(t);
  const PlanarState ps = path_.at(arc.s);
  const Eigen::Vector2d tan(std::cos(ps.theta), std::sin(ps.theta));
  const Eigen::Vector2d nrm(-tan.y(), tan.x());
  const double k = ps.kappa;

  // Height: road elevation + heave, as a function of arc length (d/ds t = k n, d/ds n = -k t).
  FieldValue road;
  if (road_ != nullptr) road = road_->eval(ps.p);
  const FieldValue heave = body_.bump_z.eval(ps.p);
  const Eigen::Vector2d gz = road.gradient + heave.gradient;
  const Eigen::Matrix2d hz = road.hessian + heave.hessian;
  const double z = body_.imu_height + road.value + heave.value;
  const double dz = gz.dot(tan);
  const double ddz = tan.dot(hz * tan) + k * gz.dot(nrm);

  // Attitude: pitch follows the slope along the heading, roll the slope across it, plus bumps.
  const double slope_t = road.gradient.dot(tan);
  const double slope_n = road.gradient.dot(nrm);
  const double dslope_t = tan.dot(road.hessian * tan) + k * road.gradient.dot(nrm);
  const double dslope_n = tan.dot(road.hessian * nrm) - k * road.gradient.dot(tan);
  const FieldValue br = body_.bump_roll.eval(ps.p);
  const FieldValue bp = body_.bump_pitch.eval(ps.p);
  Eigen::Vector3d euler(std::atan(slope_n) + br.value, -std::atan(slope_t) + bp.value, ps.theta);
  const Eigen::Vector3d deuler_ds(dslope_n / (1.0 + slope_n * slope_n) + br.gradient.dot(tan),
                                  -dslope_t / (1.0 + slope_t * slope_t) + bp.gradient.dot(tan), k);

  TrajectoryState out;
  out.s = arc.s;
  out.p = Eigen::Vector3d(ps.p.x(), ps.p.y(), z);
  out.v = Eigen::Vector3d(tan.x(), tan.y(), dz) * arc.v;
  const Eigen::Vector2d axy = k * nrm * arc.v * arc.v + tan * arc.a;
  out.a = Eigen::Vector3d(axy.x(), axy.y(), ddz * arc.v * arc.v + dz * arc.a);
  Eigen::Vector3d euler_rate = deuler_ds * arc.v;
  if (!body_.vibration.empty()) add_vibration(body_.vibration, t, out, euler, euler_rate);
  out.euler = euler;
  out.R = rotation_from_euler(euler.x(), euler.y(), euler.z());
  out.omega_body = body_rate_from_euler(euler, euler_rate);
  return out;
}

}  // namespace lins::sim
