// A bounded voxel hash of feature points for scan-to-map matching.
// Capacity (voxels, points per voxel, hash slots) is fixed at construction: no allocation after it.
// Open addressing with linear probing and backward-shift deletion; voxels come from a free list.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace lins::mapping {

struct VoxelMapParams {
  float voxel_size = 1.0F;         ///< m, edge of a cubic voxel
  float min_point_spacing = 0.2F;  ///< m, a new point closer than this to a stored one is not added
  std::uint32_t max_voxels = 200'000;  ///< voxels the pool holds
};

/// Up to K nearest neighbours of a query (sorted by distance, nearest first).
struct Neighbours {
  static constexpr int kMax = 8;
  std::array<Eigen::Vector3f, kMax> points{};
  std::array<float, kMax> sq_dist{};
  int count = 0;
};

class VoxelMap {
 public:
  static constexpr int kPointsPerVoxel = 20;

  explicit VoxelMap(const VoxelMapParams& params);

  /// Inserts a world-frame point; returns false when it was redundant or the map is full
  /// (full is counted in `rejected_full()`).
  bool insert(const Eigen::Vector3f& p);

  /// Finds up to `k` (<= Neighbours::kMax) nearest stored points within `max_dist` of `q`,
  /// searching the 2x2x2 voxels nearest to q (covers at least half a voxel in every direction).
  void nearest(const Eigen::Vector3f& q, int k, float max_dist, Neighbours& out) const;

  /// Removes every point (keeps the allocated capacity).
  void clear();

  /// Removes every voxel whose centre is farther than `radius` from `centre` (horizontal +
  /// vertical).
  std::uint32_t evict_outside(const Eigen::Vector3f& centre, float radius);

  [[nodiscard]] std::uint32_t voxel_count() const noexcept { return used_voxels_; }
  [[nodiscard]] std::uint64_t point_count() const noexcept { return points_; }
  [[nodiscard]] std::uint64_t rejected_full() const noexcept { return rejected_full_; }
  [[nodiscard]] float voxel_size() const noexcept { return params_.voxel_size; }

  /// Calls f(point) for every stored point, in pool order (deterministic).
  template <typename F>
  void for_each_point(F&& f) const {
    for (std::uint32_t v = 0; v < voxels_.size(); ++v) {
      if (!voxels_[v].used) continue;
      for (int i = 0; i < voxels_[v].count; ++i) f(voxels_[v].pts[static_cast<std::size_t>(i)]);
    }
  }

 private:
  struct Key {
    std::int32_t x, y, z;
    bool operator==(const Key& o) const noexcept { return x == o.x && y == o.y && z == o.z; }
  };
  struct Voxel {
    Key key{};
    std::array<Eigen::Vector3f, kPointsPerVoxel> pts{};
    std::int32_t count = 0;
    bool used = false;
  };
  static constexpr std::uint32_t kEmpty = 0xFFFFFFFFU;

  [[nodiscard]] Key key_of(const Eigen::Vector3f& p) const noexcept;
  [[nodiscard]] std::uint32_t slot_of(const Key& k) const noexcept;
  [[nodiscard]] std::uint32_t find(const Key& k) const noexcept;  ///< voxel index or kEmpty
  void erase_slot(std::uint32_t slot);
  void scan_voxel(std::uint32_t v, const Eigen::Vector3f& q, int k, float max_sq,
                  Neighbours& out) const;

  VoxelMapParams params_;
  float inv_size_;
  std::vector<Voxel> voxels_;
  std::vector<std::uint32_t> free_list_;
  std::vector<std::uint32_t> slots_;  ///< hash slot -> voxel index
  std::uint32_t slot_mask_;
  std::uint32_t used_voxels_ = 0;
  std::uint64_t points_ = 0;
  std::uint64_t rejected_full_ = 0;
};

}  // namespace lins::mapping
