// Feature extraction (Sect. III-B, after LeGO-LOAM / LOAM): range image -> ground extraction ->
// point-cloud segmentation (small clusters dropped) -> curvature per ring with occluded and
// beam-parallel points rejected -> per-sector sharp / less-sharp edges and flat / less-flat
// planar points -> voxel downsampling of the less-flat set. All buffers are sized at
// construction from LidarGeometry and the params; extract() does not allocate.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "lins/common/lidar_types.hpp"
#include "lins/estimator/estimator_params.hpp"
#include "lins/estimator/feature_types.hpp"
#include "lins/estimator/voxel_downsampler.hpp"

namespace lins::estimator {

struct FeatureStats {
  std::uint32_t input_points = 0;
  std::uint32_t projected = 0;  ///< points that landed in a range-image cell
  std::uint32_t ground = 0;
  std::uint32_t clusters = 0;   ///< accepted segments
  std::uint32_t outliers = 0;   ///< points of dropped small clusters
  std::uint32_t segmented = 0;  ///< points in the segmented cloud (ground subsampled)
};

class FeatureExtractor {
 public:
  FeatureExtractor(const LidarGeometry& geometry, const FeatureParams& params,
                   std::size_t max_scan_points);

  /// Extracts the features of one scan into `out` (cleared first).
  void extract(std::span<const LidarPoint> points, FeatureSet& out);

  [[nodiscard]] const FeatureStats& stats() const noexcept { return stats_; }
  [[nodiscard]] std::uint32_t rows() const noexcept { return rows_; }
  [[nodiscard]] std::uint32_t columns() const noexcept { return cols_; }
  /// Maximum features per scan of each kind (FeatureSet capacities).
  [[nodiscard]] std::size_t max_edges() const noexcept;
  [[nodiscard]] std::size_t max_planes() const noexcept;

 private:
  // Cell labels, one byte a cell so that the whole label image stays in L1 during the BFS
  // (16 x 1808 cells: 29 KiB). Clusters are not numbered: nothing downstream asks which
  // cluster a point is in, only whether it is in an accepted one. The guard cells around the
  // image are never kUnlabelled, so the BFS needs no bounds tests.
  using Label = std::int8_t;
  static constexpr Label kUnlabelled = 0;
  static constexpr Label kSegment = 1;  ///< in an accepted cluster (or in the one being grown)
  static constexpr Label kOutlier = 2;  ///< in a dropped (small) cluster
  static constexpr Label kNoSegment = -1;  ///< empty cell (and the guard rows)
  static constexpr Label kGround = -2;
  static constexpr Label kWrap = -3;  ///< guard columns: the neighbour is across the seam
  /// BFS queue entries: padded cell index | ring << kRingShift.
  static constexpr std::uint32_t kRingShift = 27;
  static constexpr std::uint32_t kCellMask = (1U << kRingShift) - 1;

  /// Index of image cell (ring, col) in the padded arrays.
  [[nodiscard]] std::size_t cell_of(std::uint32_t ring, std::uint32_t col) const noexcept {
    return static_cast<std::size_t>(ring + 1) * stride_ + col + 1;
  }
  void project(std::span<const LidarPoint> points);
  void mark_ground(std::span<const LidarPoint> points);
  void segment();
  void grow_cluster(std::uint32_t seed_cell, std::uint32_t seed_ring);
  void build_segmented_cloud();
  void compute_curvature();
  void reject_unreliable();
  void select_ring(std::uint32_t ring, std::span<const LidarPoint> points, FeatureSet& out);
  void select_sector(std::int32_t sp, std::int32_t ep, std::span<const LidarPoint> points,
                     FeatureSet& out);
  void suppress_neighbours(std::int32_t k);
  [[nodiscard]] FeaturePoint to_feature(const LidarPoint& p) const;

  FeatureParams params_;
  std::size_t max_points_ = 0;  ///< points of a scan beyond this are ignored
  std::uint32_t rows_ = 0;
  std::uint32_t cols_ = 0;
  std::uint32_t stride_ = 0;  ///< cols + 2 (guard column on each side)
  std::uint32_t ground_rings_ = 0;
  float max_ground_slope_rad_ = 0.F;
  float tan_ground_slope_ = 0.F;
  float mount_rad_ = 0.F;
  // Segmentation thresholds: pair connected if (d1 - d2 cos a) < d2 sin a cot(theta).
  float h_cos_ = 0.F, h_sin_cot_ = 0.F;
  /// [r]: ring pair (r - 1, r); [0] and [rings] are never used (guard rows).
  std::vector<float> v_cos_, v_sin_cot_;
  std::vector<std::uint8_t> ground_kept_;  ///< per column: ground kept in the segmented cloud

  // Range image with a guard row above and below and a guard column on each side: cell
  // (r, c) is at cell_of(r, c). range_ / index_ are valid where label_ is not kNoSegment.
  std::vector<float> range_;
  std::vector<std::int32_t> index_;
  std::vector<Label> label_;
  std::vector<std::uint32_t> queue_;

  // Segmented cloud (structure of arrays, ring by ring) and per-point feature bookkeeping.
  std::size_t seg_size_ = 0;
  std::vector<float> seg_range_;
  std::vector<std::int32_t> seg_point_;  ///< index into the scan
  std::vector<std::uint16_t> seg_col_;
  std::vector<std::uint8_t> seg_ground_;
  std::vector<std::int32_t> ring_start_, ring_end_;
  std::vector<float> curvature_;
  std::vector<std::uint8_t> picked_;
  std::vector<std::int8_t> kind_;  ///< 2 sharp, 1 less sharp, -1 flat, 0 other
  std::vector<std::uint64_t> candidate_keys_;  ///< one sector's edge / plane keys (two halves)
  std::vector<std::int32_t> less_flat_;  ///< one ring's less-flat candidates (scan indices)
  std::size_t less_flat_size_ = 0;

  FeatureStats stats_;
};

}  // namespace lins::estimator
