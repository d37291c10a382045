// Point-cloud segmentation on the range image (LeGO-LOAM): breadth-first growth with the angle
// criterion, small clusters dropped, then the segmented cloud ordered ring by ring.
#include <algorithm>

#include "lins/estimator/feature_extractor.hpp"

namespace lins::estimator {

void FeatureExtractor::segment() {
  std::int32_t next_label = 1;
  const std::size_t cells = label_.size();
  for (std::size_t cell = 0; cell < cells; ++cell) {
    if (label_[cell] == kUnlabelled) {
      grow_cluster(static_cast<std::int32_t>(cell), next_label);
      if (label_[cell] != kOutlier) {
        ++next_label;
        ++stats_.clusters;
      }
    }
  }
}

void FeatureExtractor::grow_cluster(std::int32_t seed, std::int32_t label) {
  const auto cols = static_cast<std::int32_t>(cols_);
  const auto rows = static_cast<std::int32_t>(rows_);
  std::fill(ring_hit_.begin(), ring_hit_.end(), std::uint8_t{0});
  std::size_t head = 0;
  std::size_t tail = 0;
  queue_[tail++] = seed;
  label_[static_cast<std::size_t>(seed)] = label;
  while (head < tail) {
    const std::int32_t cell = queue_[head++];
    const std::int32_t r = cell / cols;
    const std::int32_t c = cell % cols;
    ring_hit_[static_cast<std::size_t>(r)] = 1;
    const float d_here = range_[static_cast<std::size_t>(cell)];
    for (int n = 0; n < 4; ++n) {
      std::int32_t nr = r, nc = c;
      if (n == 0) nr = r - 1;
      if (n == 1) nr = r + 1;
      if (n == 2) nc = c == 0 ? cols - 1 : c - 1;
      if (n == 3) nc = c == cols - 1 ? 0 : c + 1;
      if (nr < 0 || nr >= rows) continue;
      const std::int32_t ncell = nr * cols + nc;
      const auto un = static_cast<std::size_t>(ncell);
      if (label_[un] != kUnlabelled) continue;
      const float d_there = range_[un];
      const float d1 = std::max(d_here, d_there);
      const float d2 = std::min(d_here, d_there);
      const bool vertical = n < 2;
      const std::size_t pair = static_cast<std::size_t>(std::min(r, nr));
      const float cos_a = vertical ? v_cos_[pair] : h_cos_;
      const float sin_cot = vertical ? v_sin_cot_[pair] : h_sin_cot_;
      // beta = atan2(d2 sin a, d1 - d2 cos a) > theta, without trigonometry per pair.
      if (d1 - d2 * cos_a < d2 * sin_cot) {
        label_[un] = label;
        queue_[tail++] = ncell;
      }
    }
  }
  std::uint32_t rings = 0;
  for (const std::uint8_t hit : ring_hit_) rings += hit;
  const bool feasible =
      tail >= params_.segment_min_points ||
      (tail >= params_.segment_valid_points && rings >= params_.segment_valid_rings);
  if (!feasible) {
    for (std::size_t i = 0; i < tail; ++i) label_[static_cast<std::size_t>(queue_[i])] = kOutlier;
    stats_.outliers += static_cast<std::uint32_t>(tail);
  }
}

void FeatureExtractor::build_segmented_cloud() {
  seg_size_ = 0;
  const std::uint32_t stride = std::max<std::uint32_t>(1, params_.ground_column_stride);
  for (std::uint32_t r = 0; r < rows_; ++r) {
    ring_start_[r] = static_cast<std::int32_t>(seg_size_) + 5;
    for (std::uint32_t c = 0; c < cols_; ++c) {
      const std::size_t cell = static_cast<std::size_t>(r) * cols_ + c;
      const bool ground = ground_[cell] != 0;
      const std::int32_t lab = label_[cell];
      if (!ground && (lab <= 0 || lab == kOutlier)) continue;
      if (ground && c % stride != 0 && c > 5 && c + 5 < cols_) continue;
      seg_[seg_size_++] = SegPoint{range_[cell], index_[cell], static_cast<std::uint16_t>(c),
                                   static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(ground)};
    }
    ring_end_[r] = static_cast<std::int32_t>(seg_size_) - 1 - 5;
  }
  stats_.segmented = static_cast<std::uint32_t>(seg_size_);
}

}  // namespace lins::estimator
