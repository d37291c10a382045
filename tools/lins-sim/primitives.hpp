// Scene primitives and their exact ray intersections: yaw-rotated boxes (buildings, cars,
// containers, walls, pillars), vertical cylinders (poles, trunks, round pillars) and spheres
// (tree crowns). Rays are unit-direction, the result is the entry distance or +inf.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>

namespace lins::sim {

inline constexpr double kNoHit = std::numeric_limits<double>::infinity();

/// Surface appearance: calibrated reflectivity (0..100 diffuse, 101..255 retro-reflective) and
/// the chance that a ray passes through (foliage); 0 = opaque.
struct Material {
  float reflectivity = 50.F;
  float transmission = 0.F;
};

enum class PrimitiveKind : std::uint8_t { kBox, kCylinder, kSphere };

struct Primitive {
  PrimitiveKind kind = PrimitiveKind::kBox;
  std::uint16_t material = 0;
  double cx = 0.0, cy = 0.0, cz = 0.0;  ///< centre (sphere: centre; box/cylinder: axis at cx, cy)
  double hx = 0.0, hy = 0.0;            ///< box half extents; cylinder/sphere radius in hx
  double zmin = 0.0, zmax = 0.0;        ///< vertical extent (box, cylinder)
  double cos_yaw = 1.0, sin_yaw = 0.0;  ///< box orientation about z
};

[[nodiscard]] Primitive make_box(double cx, double cy, double hx, double hy, double zmin,
                                 double zmax, double yaw, std::uint16_t material);
[[nodiscard]] Primitive make_cylinder(double cx, double cy, double radius, double zmin, double zmax,
                                      std::uint16_t material);
[[nodiscard]] Primitive make_sphere(double cx, double cy, double cz, double radius,
                                    std::uint16_t material);

/// Entry distance of the ray o + t d (|d| = 1) into `p`, or kNoHit (also when o is inside).
[[nodiscard]] double intersect(const Primitive& p, const Eigen::Vector3d& o,
                               const Eigen::Vector3d& d) noexcept;

/// Axis-aligned footprint [xmin, ymin, xmax, ymax] for the grid.
[[nodiscard]] Eigen::Vector4d footprint(const Primitive& p) noexcept;

}  // namespace lins::sim
