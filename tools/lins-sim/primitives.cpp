#include "tools/lins-sim/primitives.hpp"

#include <algorithm>
#include <cmath>

namespace lins::sim {
namespace {

// Slab test on one axis; narrows [t0, t1]. Returns false when the interval becomes empty.
bool slab(double o, double d, double lo, double hi, double& t0, double& t1) noexcept {
  if (std::abs(d) < 1e-12) return o >= lo && o <= hi;
  const double inv = 1.0 / d;
  double a = (lo - o) * inv;
  double b = (hi - o) * inv;
  if (a > b) std::swap(a, b);
  t0 = std::max(t0, a);
  t1 = std::min(t1, b);
  return t0 <= t1;
}

double intersect_box(const Primitive& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const double ox = o.x() - p.cx;
  const double oy = o.y() - p.cy;
  const double lx = p.cos_yaw * ox + p.sin_yaw * oy;
  const double ly = -p.sin_yaw * ox + p.cos_yaw * oy;
  const double dx = p.cos_yaw * d.x() + p.sin_yaw * d.y();
  const double dy = -p.sin_yaw * d.x() + p.cos_yaw * d.y();
  double t0 = 0.0;
  double t1 = kNoHit;
  if (!slab(lx, dx, -p.hx, p.hx, t0, t1) || !slab(ly, dy, -p.hy, p.hy, t0, t1) ||
      !slab(o.z(), d.z(), p.zmin, p.zmax, t0, t1)) {
    return kNoHit;
  }
  return t0 > 0.0 ? t0 : kNoHit;
}

double intersect_cylinder(const Primitive& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const double ox = o.x() - p.cx;
  const double oy = o.y() - p.cy;
  const double r2 = p.hx * p.hx;
  double best = kNoHit;
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 1e-12) {
    const double b = ox * d.x() + oy * d.y();
    const double c = ox * ox + oy * oy - r2;
    const double disc = b * b - a * c;
    if (disc >= 0.0 && c > 0.0) {
      const double t = (-b - std::sqrt(disc)) / a;
      const double z = o.z() + t * d.z();
      if (t > 0.0 && z >= p.zmin && z <= p.zmax) best = t;
    }
  }
  // Caps (seen from above or below).
  if (std::abs(d.z()) > 1e-12) {
    for (const double zc : {p.zmin, p.zmax}) {
      const double t = (zc - o.z()) / d.z();
      if (t > 0.0 && t < best) {
        const double x = ox + t * d.x();
        const double y = oy + t * d.y();
        if (x * x + y * y <= r2) best = t;
      }
    }
  }
  return best;
}

double intersect_sphere(const Primitive& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const Eigen::Vector3d oc = o - Eigen::Vector3d(p.cx, p.cy, p.cz);
  const double b = oc.dot(d);
  const double c = oc.squaredNorm() - p.hx * p.hx;
  if (c <= 0.0) return kNoHit;
  const double disc = b * b - c;
  if (disc < 0.0) return kNoHit;
  const double t = -b - std::sqrt(disc);
  return t > 0.0 ? t : kNoHit;
}

}  // namespace

Primitive make_box(double cx, double cy, double hx, double hy, double zmin, double zmax, double yaw,
                   std::uint16_t material) {
  Primitive p;
  p.kind = PrimitiveKind::kBox;
  p.material = material;
  p.cx = cx;
  p.cy = cy;
  p.hx = hx;
  p.hy = hy;
  p.zmin = zmin;
  p.zmax = zmax;
  p.cz = 0.5 * (zmin + zmax);
  p.cos_yaw = std::cos(yaw);
  p.sin_yaw = std::sin(yaw);
  return p;
}

Primitive make_cylinder(double cx, double cy, double radius, double zmin, double zmax,
                        std::uint16_t material) {
  Primitive p;
  p.kind = PrimitiveKind::kCylinder;
  p.material = material;
  p.cx = cx;
  p.cy = cy;
  p.hx = radius;
  p.hy = radius;
  p.zmin = zmin;
  p.zmax = zmax;
  p.cz = 0.5 * (zmin + zmax);
  return p;
}

Primitive make_sphere(double cx, double cy, double cz, double radius, std::uint16_t material) {
  Primitive p;
  p.kind = PrimitiveKind::kSphere;
  p.material = material;
  p.cx = cx;
  p.cy = cy;
  p.cz = cz;
  p.hx = radius;
  p.hy = radius;
  p.zmin = cz - radius;
  p.zmax = cz + radius;
  return p;
}

double intersect(const Primitive& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d) noexcept {
  switch (p.kind) {
    case PrimitiveKind::kBox:
      return intersect_box(p, o, d);
    case PrimitiveKind::kCylinder:
      return intersect_cylinder(p, o, d);
    case PrimitiveKind::kSphere:
      return intersect_sphere(p, o, d);
  }
  return kNoHit;
}

Eigen::Vector4d footprint(const Primitive& p) noexcept {
  if (p.kind != PrimitiveKind::kBox) {
    return {p.cx - p.hx, p.cy - p.hx, p.cx + p.hx, p.cy + p.hx};
  }
  const double ex = std::abs(p.cos_yaw) * p.hx + std::abs(p.sin_yaw) * p.hy;
  const double ey = std::abs(p.sin_yaw) * p.hx + std::abs(p.cos_yaw) * p.hy;
  return {p.cx - ex, p.cy - ey, p.cx + ex, p.cy + ey};
}

}  // namespace lins::sim
