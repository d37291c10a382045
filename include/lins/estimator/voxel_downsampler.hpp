// Voxel-grid downsampling of the less-flat set without a hash table: the candidates arrive ring
// by ring in azimuth order (as LOAM downsamples per scan line), so the points of one ring that
// fall into one voxel are consecutive; each run is replaced by its centroid. O(n), sequential,
// deterministic, no allocation.
#pragma once

#include <cstddef>
#include <cstdint>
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
    const float inv = 1.F / voxel;
    const std::uint8_t ring = point_at(std::size_t{0}).ring;
    Key current = key_of(point_at(std::size_t{0}), inv);
    Sums sums;
    for (std::size_t i = 0; i < n; ++i) {
      const auto& p = point_at(i);
      const Key k = key_of(p, inv);
      if (k.differs(current)) {
        append_centroid(sums, ring, out);
        sums = Sums{};
        current = k;
      }
      sums.x += p.x;
      sums.y += p.y;
      sums.z += p.z;
      sums.intensity += p.intensity;
      sums.time_ns += p.time_ns;
      ++sums.n;
    }
    append_centroid(sums, ring, out);
  }

 private:
  struct Key {
    std::int32_t x, y, z;
    /// One test instead of three (a run boundary is data-dependent: one mispredict, not three).
    [[nodiscard]] bool differs(const Key& o) const noexcept {
      return ((x ^ o.x) | (y ^ o.y) | (z ^ o.z)) != 0;
    }
  };
  struct Sums {
    float x = 0.F, y = 0.F, z = 0.F, intensity = 0.F;
    std::int64_t time_ns = 0;
    std::uint32_t n = 0;
  };

  /// floor(v) as an integer without the libm call (exact for |v| < 2^31: the truncation is
  /// moved down by one when it rounded a negative non-integer up).
  static std::int32_t floor_to_int(float v) noexcept {
    const auto t = static_cast<std::int32_t>(v);
    return v < static_cast<float>(t) ? t - 1 : t;
  }
  template <typename Point>
  static Key key_of(const Point& p, float inv) noexcept {
    return Key{floor_to_int(p.x * inv), floor_to_int(p.y * inv), floor_to_int(p.z * inv)};
  }
  static void append_centroid(const Sums& s, std::uint8_t ring,
                              FixedVector<FeaturePoint>& out) noexcept {
    const float inv_n = 1.F / static_cast<float>(s.n);
    FeaturePoint f;
    f.x = s.x * inv_n;
    f.y = s.y * inv_n;
    f.z = s.z * inv_n;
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
