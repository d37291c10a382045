#include "lins/estimator/feature_voxel_map.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace lins::estimator {
namespace {

std::size_t next_pow2(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

constexpr float kInf = std::numeric_limits<float>::infinity();

}  // namespace

FeatureVoxelMap::FeatureVoxelMap(std::size_t capacity)
    : sorted_(capacity), bucket_of_(capacity), start_(next_pow2(2 * capacity + 16) + 1) {
  mask_ = static_cast<std::uint32_t>(start_.size() - 2);
}

std::uint32_t FeatureVoxelMap::bucket(std::int32_t ix, std::int32_t iy, std::int32_t iz) const {
  const auto h = static_cast<std::uint32_t>(ix) * 73856093U ^
                 static_cast<std::uint32_t>(iy) * 19349669U ^
                 static_cast<std::uint32_t>(iz) * 83492791U;
  return h & mask_;
}

void FeatureVoxelMap::build(std::span<const FeaturePoint> points, float voxel) {
  size_ = std::min(points.size(), sorted_.size());
  inv_voxel_ = 1.F / voxel;
  // The table in use is sized by this scan's point count (at least 2 buckets per point), not
  // by the capacity, so that clearing and the prefix sums cost O(n).
  const std::size_t table = std::min(next_pow2(2 * size_ + 16), start_.size() - 1);
  mask_ = static_cast<std::uint32_t>(table - 1);
  const auto used = static_cast<std::ptrdiff_t>(table + 1);
  std::fill(start_.begin(), start_.begin() + used, 0U);
  std::uint32_t max_ring = 0;
  for (std::size_t i = 0; i < size_; ++i) {
    const FeaturePoint& p = points[i];
    const std::uint32_t b = bucket(static_cast<std::int32_t>(std::floor(p.x * inv_voxel_)),
                                   static_cast<std::int32_t>(std::floor(p.y * inv_voxel_)),
                                   static_cast<std::int32_t>(std::floor(p.z * inv_voxel_)));
    bucket_of_[i] = b;
    ++start_[b + 1];
    max_ring = std::max<std::uint32_t>(max_ring, p.ring);
  }
  rings_ = std::min<std::size_t>(max_ring + 1U, LidarGeometry::kMaxRings);
  for (std::size_t b = 1; b <= table; ++b) start_[b] += start_[b - 1];
  // Scatter in input order (stable): start_[b] is used as the running cursor, then restored.
  for (std::size_t i = 0; i < size_; ++i) {
    sorted_[start_[bucket_of_[i]]++] = points[i];
  }
  for (std::size_t b = table; b > 0; --b) start_[b] = start_[b - 1];
  start_[0] = 0;
}

void FeatureVoxelMap::gather(float x, float y, float z, float max_d2, RingBest& out) const {
  std::fill_n(out.first.begin(), rings_, Best{kInf, -1});
  std::fill_n(out.second.begin(), rings_, Best{kInf, -1});
  const float sx = x * inv_voxel_;
  const float sy = y * inv_voxel_;
  const float sz = z * inv_voxel_;
  const auto cx = static_cast<std::int32_t>(std::floor(sx));
  const auto cy = static_cast<std::int32_t>(std::floor(sy));
  const auto cz = static_cast<std::int32_t>(std::floor(sz));
  // Squared distance from the query to the near face of the neighbour at offset -1 / 0 / +1
  // along each axis: a voxel whose nearest point is beyond max_d2 holds no candidate and is
  // not visited (the visiting order of the others is unchanged). The bound has a margin far
  // above the rounding of the gaps, so no voxel holding a point within max_d2 is ever skipped:
  // the result is the same as visiting all 27.
  const float voxel = 1.F / inv_voxel_;
  const float skip_beyond = max_d2 * 1.001F + 1e-6F;
  const auto gaps = [voxel](float s, std::int32_t c) {
    const float f = s - static_cast<float>(c);
    const float lo = f * voxel;
    const float hi = (1.F - f) * voxel;
    return std::array<float, 3>{lo * lo, 0.F, hi * hi};
  };
  const std::array<float, 3> gx = gaps(sx, cx);
  const std::array<float, 3> gy = gaps(sy, cy);
  const std::array<float, 3> gz = gaps(sz, cz);
  std::array<std::uint32_t, 27> visited{};
  std::size_t n_visited = 0;
  std::uint64_t seen = 0;  // buckets visited, by their low 6 bits (exact check on a hit)
  for (std::int32_t dx = -1; dx <= 1; ++dx) {
    const float ex2 = gx[static_cast<std::size_t>(dx + 1)];
    if (ex2 > skip_beyond) continue;
    for (std::int32_t dy = -1; dy <= 1; ++dy) {
      const float exy2 = ex2 + gy[static_cast<std::size_t>(dy + 1)];
      if (exy2 > skip_beyond) continue;
      for (std::int32_t dz = -1; dz <= 1; ++dz) {
        if (exy2 + gz[static_cast<std::size_t>(dz + 1)] > skip_beyond) continue;
        const std::uint32_t b = bucket(cx + dx, cy + dy, cz + dz);
        if (start_[b] == start_[b + 1]) continue;  // empty
        const std::uint64_t bit = std::uint64_t{1} << (b & 63U);
        if ((seen & bit) != 0 &&
            std::find(visited.begin(), visited.begin() + static_cast<std::ptrdiff_t>(n_visited),
                      b) != visited.begin() + static_cast<std::ptrdiff_t>(n_visited)) {
          continue;  // two voxels hashed to one bucket: visit it once
        }
        seen |= bit;
        visited[n_visited++] = b;
        for (std::uint32_t i = start_[b]; i < start_[b + 1]; ++i) {
          const FeaturePoint& p = sorted_[i];
          const float ex = p.x - x, ey = p.y - y, ez = p.z - z;
          const float d2 = ex * ex + ey * ey + ez * ez;
          if (d2 > max_d2 || p.ring >= rings_) continue;
          Best& f = out.first[p.ring];
          Best& s = out.second[p.ring];
          if (d2 < f.d2) {
            s = f;
            f = Best{d2, static_cast<std::int32_t>(i)};
          } else if (d2 < s.d2) {
            s = Best{d2, static_cast<std::int32_t>(i)};
          }
        }
      }
    }
  }
}

bool FeatureVoxelMap::find_neighbours(float x, float y, float z, float max_distance,
                                      Neighbours& out) const {
  RingBest rb;
  gather(x, y, z, max_distance * max_distance, rb);
  std::int32_t ring = -1;
  float best = kInf;
  for (std::size_t r = 0; r < rings_; ++r) {
    if (rb.first[r].d2 < best) {
      best = rb.first[r].d2;
      ring = static_cast<std::int32_t>(r);
    }
  }
  out.count = 0;
  out.rings = 0;
  if (ring < 0) return false;
  // Candidates: first / second per ring in [ring - 2, ring + 2], insertion-sorted by distance.
  std::array<Best, kMaxNeighbours> sel{};
  std::array<std::uint8_t, kMaxNeighbours> sel_ring{};
  std::uint32_t n = 0;
  const auto consider = [&](const Best& b, std::uint8_t r) {
    if (b.idx < 0) return;
    std::uint32_t pos = 0;
    if (n < kMaxNeighbours) {
      pos = n++;
    } else if (b.d2 < sel[kMaxNeighbours - 1].d2) {
      pos = kMaxNeighbours - 1;
    } else {
      return;
    }
    while (pos > 0 && sel[pos - 1].d2 > b.d2) {
      sel[pos] = sel[pos - 1];
      sel_ring[pos] = sel_ring[pos - 1];
      --pos;
    }
    sel[pos] = b;
    sel_ring[pos] = r;
  };
  const std::int32_t lo = std::max(0, ring - 2);
  const std::int32_t hi = std::min(static_cast<std::int32_t>(rings_) - 1, ring + 2);
  for (std::int32_t r = lo; r <= hi; ++r) {
    const auto ur = static_cast<std::size_t>(r);
    consider(rb.first[ur], static_cast<std::uint8_t>(r));
    consider(rb.second[ur], static_cast<std::uint8_t>(r));
  }
  std::uint32_t ring_mask = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    out.idx[i] = sel[i].idx;
    ring_mask |= 1U << sel_ring[i];
  }
  out.count = n;
  out.rings = static_cast<std::uint32_t>(std::popcount(ring_mask));
  return n >= 2 && out.rings >= 2;
}

}  // namespace lins::estimator
