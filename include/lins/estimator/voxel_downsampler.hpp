// Voxel-grid downsampling of the less-flat set without a hash table: the candidates arrive ring
// by ring in azimuth order (as LOAM downsamples per scan line), so the points of one ring that
// fall into one voxel are consecutive; each run is replaced by its centroid. O(n), sequential,
// deterministic, no allocation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>

#include "lins/estimator/feature_types.hpp"

namespace lins::estimator {

class VoxelDownsampler {
 public:
  /// Replaces `out` with one centroid per run of same-ring points in one voxel of edge `voxel`.
  static void downsample(std::span<const FeaturePoint> in, float voxel,
                         FixedVector<FeaturePoint>& out);

  /// Appends to `out` one centroid per run of consecutive points in one voxel of edge `voxel`,
  /// for the points point_at(0 .. n-1) of ONE ring (any type with x, y, z, intensity, time_ns
  /// and ring; the ring is taken from the first point).
  template <typename PointAt>
  static void append_ring_runs(std::size_t n, PointAt&& point_at, float voxel,
                               FixedVector<FeaturePoint>& out) noexcept {
    if (n == 0) return;
    // x, y, z (and a fourth float, ignored) in one 4-lane register: one multiply, one floor and
    // one comparison per point for the three voxel indices. Lane-wise float arithmetic, so the
    // indices and sums are the scalar ones, bit for bit.
    const float inv = 1.F / voxel;
    const Float4 scale = {inv, inv, inv, 0.F};
    const std::uint8_t ring = point_at(std::size_t{0}).ring;
    Int4 current = key_of(load_xyz(point_at(std::size_t{0})), scale);
    Sums sums;
    for (std::size_t i = 0; i < n; ++i) {
      const auto& p = point_at(i);
      const Float4 xyz = load_xyz(p);
      const Int4 k = key_of(xyz, scale);
      if (differs(k, current)) {
        append_centroid(sums, ring, out);
        sums = Sums{};
        current = k;
      }
      sums.xyz += xyz;
      sums.intensity += p.intensity;
      sums.time_ns += p.time_ns;
      ++sums.n;
    }
    append_centroid(sums, ring, out);
  }

 private:
  using Float4 = float __attribute__((vector_size(16)));
  using Int4 = std::int32_t __attribute__((vector_size(16)));
  using Word2 = std::uint64_t __attribute__((vector_size(16)));

  struct Sums {
    Float4 xyz = {0.F, 0.F, 0.F, 0.F};  ///< lane 3 unused
    float intensity = 0.F;
    std::int64_t time_ns = 0;
    std::uint32_t n = 0;
  };

  /// The point's first four floats (x, y, z and the next member, which `scale` zeroes).
  template <typename Point>
  static Float4 load_xyz(const Point& p) noexcept {
    static_assert(offsetof(Point, x) == 0 && offsetof(Point, y) == 4 && offsetof(Point, z) == 8 &&
                  sizeof(Point) >= 16);
    Float4 v;
    std::memcpy(&v, &p, sizeof v);
    return v;
  }
  /// floor(xyz * scale) per lane as integers, without the libm call (exact for |v| < 2^31: the
  /// truncation is moved down by one where it rounded a negative non-integer up).
  static Int4 key_of(Float4 xyz, Float4 scale) noexcept {
    const Float4 v = xyz * scale;
    const Int4 t = __builtin_convertvector(v, Int4);
    return t + (v < __builtin_convertvector(t, Float4));  // a true lane is -1
  }
  static bool differs(Int4 a, Int4 b) noexcept {
    const auto d = reinterpret_cast<Word2>(a ^ b);
    return (d[0] | d[1]) != 0;
  }
  static void append_centroid(const Sums& s, std::uint8_t ring,
                              FixedVector<FeaturePoint>& out) noexcept {
    const float inv_n = 1.F / static_cast<float>(s.n);
    FeaturePoint f;
    f.x = s.xyz[0] * inv_n;
    f.y = s.xyz[1] * inv_n;
    f.z = s.xyz[2] * inv_n;
    f.intensity = s.intensity * inv_n;
    // The integer mean truncated toward zero, through double: exact while |sum| < 2^53 (runs
    // of fewer than 2^22 points), and a double division is several times faster than an int64
    // one.
    f.time_ns =
        static_cast<std::int32_t>(static_cast<double>(s.time_ns) / static_cast<double>(s.n));
    f.ring = ring;
    out.push_back(f);
  }
};

}  // namespace lins::estimator
