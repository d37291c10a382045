// A bounded voxel hash of feature points for scan-to-map matching.
// Capacity (voxels, points per voxel, hash slots) is fixed at construction: no allocation after it.
// Open addressing with linear probing and backward-shift deletion; voxels come from a free list.
#pragma once

#include <Eigen/Core>
#include <array>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace lins::mapping {

struct VoxelMapParams {
  float voxel_size = 1.0F;         ///< m, edge of a cubic voxel
  float min_point_spacing = 0.2F;  ///< m, a new point closer than this to a stored one is not added
  std::uint32_t max_voxels = 200'000;  ///< voxels the pool holds
  /// true: the whole pool is written at construction, so it is resident from the start (flat
  /// RSS, no page faults later); false: pool pages become resident as voxels are first used
  /// (for a pool sized for the worst case and used once, as the map export's).
  bool resident = true;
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

  /// Inserts every body-frame point of `pts` transformed by `pose` (world from body), in order,
  /// prefetching the hash slot and voxel of points a few ahead. Returns the points added.
  std::uint32_t insert_transformed(const Eigen::Isometry3f& pose,
                                   std::span<const Eigen::Vector3f> pts);

  /// Finds up to `k` (<= Neighbours::kMax) nearest stored points within `max_dist` of `q`,
  /// searching the 2x2x2 voxels nearest to q (covers at least half a voxel in every direction).
  /// q's own voxel first; a neighbour voxel is skipped when its nearest face is already farther
  /// than the k-th neighbour found or than max_dist (the same result, fewer lookups).
  /// A query that is not finite finds nothing.
  void nearest(const Eigen::Vector3f& q, int k, float max_dist, Neighbours& out) const;

  /// nearest() for every query in turn, calling f(i, neighbours) after query i; the results are
  /// those of nearest(). The lookups are software-pipelined: the map is larger than the cache,
  /// so the hash slots of the query kSlotsAhead ahead and the voxels of the one kVoxelsAhead
  /// ahead are fetched while this one is searched.
  template <typename F>
  void nearest_each(std::span<const Eigen::Vector3f> queries, int k, float max_dist,
                    Neighbours& out, F&& f) const {
    const std::size_t n = queries.size();
    const float max_sq = max_dist * max_dist;
    std::array<Block, kSlotsAhead + 1> ring{};
    for (std::size_t j = 0; j < n && j < kSlotsAhead; ++j) locate(queries[j], max_sq, ring[j % ring.size()]);
    for (std::size_t j = 0; j < n && j < kVoxelsAhead; ++j) resolve(ring[j % ring.size()]);
    for (std::size_t i = 0; i < n; ++i) {
      if (i + kSlotsAhead < n) {
        locate(queries[i + kSlotsAhead], max_sq, ring[(i + kSlotsAhead) % ring.size()]);
      }
      if (i + kVoxelsAhead < n) resolve(ring[(i + kVoxelsAhead) % ring.size()]);
      search(queries[i], ring[i % ring.size()], k, max_sq, out);
      f(i, static_cast<const Neighbours&>(out));
    }
  }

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
    for (std::uint32_t v = 0; v < counts_.size(); ++v) {
      if (counts_[v] == 0) continue;
      const VoxelPoints& pts = pts_[v];
      for (int i = 0; i < counts_[v]; ++i) {
        const auto j = static_cast<std::size_t>(i);
        f(Eigen::Vector3f(pts.x[j], pts.y[j], pts.z[j]));
      }
    }
  }

 private:
  static constexpr std::uint32_t kEmpty = 0xFFFFFFFFU;
  struct Key {
    std::int32_t x, y, z;
    bool operator==(const Key& o) const noexcept { return x == o.x && y == o.y && z == o.z; }
  };
  /// A hash slot holds the key next to the voxel index, so probing never touches the voxel
  /// pool: a lookup costs one cache line of the slot table, a miss too.
  /// A voxel's points as coordinate arrays (structure of arrays, 64-byte aligned), so that the
  /// distances to all of them are computed in one vectorised loop. Unused entries hold a far
  /// sentinel coordinate: their distance is never a candidate.
  struct alignas(64) VoxelPoints {
    std::array<float, kPointsPerVoxel> x, y, z;
  };
  static constexpr float kFar = 1.0e15F;
  struct Slot {
    Key key{};
    std::uint32_t voxel = kEmpty;
  };
  /// The 2x2x2 block of voxels nearest() searches for one query: q's voxel and its neighbours
  /// on the sides nearest to q, the squared distance from q to each, their home slots, and
  /// (once resolved) the voxels found.
  struct Block {
    std::array<Key, 8> keys{};
    std::array<std::uint32_t, 8> slot{};
    std::array<std::uint32_t, 8> voxel{};  ///< kEmpty: absent, or beyond max_dist
    std::array<float, 8> box_sq{};
    bool valid = false;  ///< false: the query is not finite
  };
  static constexpr std::size_t kSlotsAhead = 8;
  static constexpr std::size_t kVoxelsAhead = 4;

  [[nodiscard]] Key key_of(const Eigen::Vector3f& p) const noexcept;
  /// Fills the block's keys, slots and distances and prefetches the slots.
  void locate(const Eigen::Vector3f& q, float max_sq, Block& b) const noexcept;
  /// Looks the block's voxels up (their slots should be cached by now) and prefetches them.
  void resolve(Block& b) const noexcept;
  /// The k nearest within sqrt(max_sq) among the block's voxels (nearest()'s search).
  void search(const Eigen::Vector3f& q, const Block& b, int k, float max_sq,
              Neighbours& out) const;
  [[nodiscard]] std::uint32_t slot_of(const Key& k) const noexcept;
  [[nodiscard]] std::uint32_t find(const Key& k) const noexcept;  ///< voxel index or kEmpty
  void erase_slot(std::uint32_t slot);
  static bool any_closer(const VoxelPoints& pts, const Eigen::Vector3f& q, float min_sq) noexcept;
  void scan_voxel(std::uint32_t v, const Eigen::Vector3f& q, int k, float max_sq,
                  Neighbours& out) const;

  VoxelMapParams params_;
  float inv_size_;
  // The voxel pool, structure of arrays: eviction sweeps keys and counts only. Keys and points
  // are written when a voxel is taken and read only while its count is > 0, so they need no
  // initial value: with `resident` false they are left untouched, and pages of voxels never
  // used are never resident.
  std::unique_ptr<Key[]> keys_;
  std::vector<std::int32_t> counts_;  ///< 0: the voxel is free
  std::unique_ptr<VoxelPoints[]> pts_;
  std::vector<std::uint32_t> free_list_;
  std::vector<Slot> slots_;
  std::uint32_t slot_mask_;
  std::uint32_t used_voxels_ = 0;
  std::uint64_t points_ = 0;
  std::uint64_t rejected_full_ = 0;
};

}  // namespace lins::mapping
