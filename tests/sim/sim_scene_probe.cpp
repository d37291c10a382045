#include "tests/sim/sim_scene_probe.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "lins/common/angles.hpp"

namespace lins::sim::test {

std::vector<ProbeReturn> probe_ring(const Scene& scene, const Eigen::Vector3d& origin) {
  std::vector<ProbeReturn> out;
  for (int e = 0; e < 16; ++e) {
    const double el = (-15.0 + 2.0 * e) * kDegToRad;
    for (int a = 0; a < 360; ++a) {
      const double az = a * kDegToRad;
      const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                              std::sin(el));
      const RayHit h = scene.raycast(origin, d, 100.0);
      if (!h.hit()) continue;
      ProbeReturn r;
      r.point = origin + h.t * d;
      r.range = h.t;
      r.ground = h.id == kGroundId;
      if (h.id == kGroundId) {
        const double e1 = 0.05;
        const double gx = (scene.ground_height(r.point.x() + e1, r.point.y()) -
                           scene.ground_height(r.point.x() - e1, r.point.y())) /
                          (2 * e1);
        const double gy = (scene.ground_height(r.point.x(), r.point.y() + e1) -
                           scene.ground_height(r.point.x(), r.point.y() - e1)) /
                          (2 * e1);
        r.normal = Eigen::Vector3d(-gx, -gy, 1.0).normalized();
      } else if (h.id == kCeilingId) {
        r.normal = -Eigen::Vector3d::UnitZ();
      } else {
        r.normal = surface_normal(scene.primitives()[h.id], r.point);
      }
      out.push_back(r);
    }
  }
  return out;
}

Eigen::Vector3d surface_normal(const Primitive& p, const Eigen::Vector3d& x) {
  const double ox = x.x() - p.cx;
  const double oy = x.y() - p.cy;
  if (p.kind == PrimitiveKind::kSphere) {
    return (x - Eigen::Vector3d(p.cx, p.cy, p.cz)).normalized();
  }
  if (p.kind == PrimitiveKind::kCylinder) {
    if (std::abs(x.z() - p.zmax) < 1e-6) return Eigen::Vector3d::UnitZ();
    if (std::abs(x.z() - p.zmin) < 1e-6) return -Eigen::Vector3d::UnitZ();
    return Eigen::Vector3d(ox, oy, 0.0).normalized();
  }
  // Box: the face the point lies on (smallest distance to a face plane, in the box frame).
  const double lx = p.cos_yaw * ox + p.sin_yaw * oy;
  const double ly = -p.sin_yaw * ox + p.cos_yaw * oy;
  const double dx = std::abs(std::abs(lx) - p.hx);
  const double dy = std::abs(std::abs(ly) - p.hy);
  const double dz = std::min(std::abs(x.z() - p.zmin), std::abs(x.z() - p.zmax));
  if (dz <= dx && dz <= dy) {
    const double up = std::abs(x.z() - p.zmax) < std::abs(x.z() - p.zmin) ? 1.0 : -1.0;
    return {0.0, 0.0, up};
  }
  const Eigen::Vector2d u(p.cos_yaw, p.sin_yaw);
  const Eigen::Vector2d v(-p.sin_yaw, p.cos_yaw);
  const Eigen::Vector2d n = dx < dy ? (lx > 0 ? u : -u) : (ly > 0 ? v : -v);
  return {n.x(), n.y(), 0.0};
}

double horizontal_distance(const Primitive& p, const Eigen::Vector2d& x) {
  const double ox = x.x() - p.cx;
  const double oy = x.y() - p.cy;
  if (p.kind != PrimitiveKind::kBox) return std::max(0.0, std::hypot(ox, oy) - p.hx);
  const double lx = p.cos_yaw * ox + p.sin_yaw * oy;
  const double ly = -p.sin_yaw * ox + p.cos_yaw * oy;
  return std::hypot(std::max(0.0, std::abs(lx) - p.hx), std::max(0.0, std::abs(ly) - p.hy));
}

StepChange max_step_change(const Trajectory& trajectory, double seconds, double dt) {
  StepChange out;
  TrajectoryState prev = trajectory.at(0.0);
  for (double t = dt; t < seconds; t += dt) {
    const TrajectoryState s = trajectory.at(t);
    out.accel = std::max(out.accel, (s.a - prev.a).norm());
    out.rate = std::max(out.rate, (s.omega_body - prev.omega_body).norm());
    prev = s;
  }
  return out;
}

}  // namespace lins::sim::test
