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
  static constexpr std::int32_t kUnlabelled = 0;
  static constexpr std::int32_t kNoSegment = -1;  ///< empty cell or ground
  static constexpr std::int32_t kOutlier = 0x7FFFFFFF;

  struct SegPoint {
    float range;
    std::int32_t point;  ///< index into the scan
    std::uint16_t col;
    std::uint8_t ring;
    std::uint8_t ground;
  };

  void project(std::span<const LidarPoint> points);
  void mark_ground(std::span<const LidarPoint> points);
  void segment();
  void grow_cluster(std::int32_t seed, std::int32_t label);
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
  std::uint32_t ground_rings_ = 0;
  float max_ground_slope_rad_ = 0.F;
  float tan_ground_slope_ = 0.F;
  float mount_rad_ = 0.F;
  // Segmentation thresholds: pair connected if (d1 - d2 cos a) < d2 sin a cot(theta).
  float h_cos_ = 0.F, h_sin_cot_ = 0.F;
  std::vector<float> v_cos_, v_sin_cot_;  ///< per ring pair (i, i+1)

  // Range image, row-major (ring * cols + col).
  std::vector<float> range_;
  std::vector<std::int32_t> index_;
  std::vector<std::int32_t> label_;
  std::vector<std::uint8_t> ground_;
  std::vector<std::int32_t> queue_;
  std::vector<std::uint8_t> ring_hit_;

  // Segmented cloud and per-point feature bookkeeping.
  std::vector<SegPoint> seg_;
  std::size_t seg_size_ = 0;
  std::vector<std::int32_t> ring_start_, ring_end_;
  std::vector<float> curvature_;
  std::vector<std::uint8_t> picked_;
  std::vector<std::int8_t> kind_;  ///< 2 sharp, 1 less sharp, -1 flat, 0 other
  std::vector<std::uint64_t> sort_keys_;

  FixedVector<FeaturePoint> less_flat_candidates_;
  VoxelDownsampler downsampler_;
  FeatureStats stats_;
};

}  // namespace lins::estimator
