// Nearest-neighbour search over the previous scan's features for the LOAM correspondences of
// Eq. (13): a voxel hash built in O(n) by counting sort into buffers sized at construction.
// A query visits the 27 voxels around the point and keeps, per ring, the nearest and second
// nearest point. As in LOAM, the neighbourhood is the nearest point a plus the nearest points
// on a's ring and the rings within +-2 of it (so that a neighbourhood spans several rings).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "lins/common/lidar_types.hpp"
#include "lins/estimator/feature_types.hpp"

namespace lins::estimator {

class FeatureVoxelMap {
 public:
  explicit FeatureVoxelMap(std::size_t capacity);

  /// Rebuilds the map over `points` (at most capacity() are used) with voxel edge `voxel`.
  void build(std::span<const FeaturePoint> points, float voxel);

  static constexpr std::size_t kMaxNeighbours = 5;
  struct Neighbours {
    std::array<std::int32_t, kMaxNeighbours> idx{};  ///< indices into point(), nearest first
    std::uint32_t count = 0;
    std::uint32_t rings = 0;  ///< distinct rings among them
  };
  /// Up to kMaxNeighbours points within max_distance around (x, y, z): the nearest point and
  /// the nearest ones on rings within +-2 of its ring. False when fewer than 2 or one ring only.
  bool find_neighbours(float x, float y, float z, float max_distance, Neighbours& out) const;

  [[nodiscard]] const FeaturePoint& point(std::int32_t i) const {
    return sorted_[static_cast<std::size_t>(i)];
  }
  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] std::size_t capacity() const noexcept { return sorted_.size(); }

 private:
  struct Best {
    float d2;
    std::int32_t idx;
  };
  struct RingBest {
    std::array<Best, LidarGeometry::kMaxRings> first;
    std::array<Best, LidarGeometry::kMaxRings> second;
  };
  void gather(float x, float y, float z, float max_d2, RingBest& out) const;
  [[nodiscard]] std::uint32_t bucket(std::int32_t ix, std::int32_t iy, std::int32_t iz) const;

  std::vector<FeaturePoint> sorted_;
  std::vector<std::uint32_t> bucket_of_;
  std::vector<std::uint32_t> start_;  ///< table + 1 prefix sums
  std::uint32_t mask_ = 0;  ///< of the table in use (sized by the last build's point count)
  std::size_t size_ = 0;
  std::size_t rings_ = 0;  ///< 1 + the highest ring among the points (ring-best arrays in use)
  float inv_voxel_ = 1.F;
};

}  // namespace lins::estimator
