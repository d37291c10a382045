// Point-cloud segmentation on the range image (LeGO-LOAM): breadth-first growth with the angle
// criterion, small clusters dropped, then the segmented cloud ordered ring by ring.
#include <algorithm>
#include <bit>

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
  // Queue entries are (ring << 16 | column): no division per visited cell.
  const auto cols = static_cast<std::int32_t>(cols_);
  const auto rows = static_cast<std::int32_t>(rows_);
  std::uint32_t ring_bits = 0;  // rings <= LidarGeometry::kMaxRings = 32
  std::size_t head = 0;
  std::size_t tail = 0;
  queue_[tail++] = ((seed / cols) << 16) | (seed % cols);
  label_[static_cast<std::size_t>(seed)] = label;
  // beta = atan2(d2 sin a, d1 - d2 cos a) > theta, without trigonometry per pair.
  const auto visit = [&](std::int32_t nr, std::int32_t nc, float d_here, float cos_a,
                         float sin_cot) {
    const auto un = static_cast<std::size_t>(nr * cols + nc);
    if (label_[un] != kUnlabelled) return;
    const float d_there = range_[un];
    const float d1 = std::max(d_here, d_there);
    const float d2 = std::min(d_here, d_there);
    if (d1 - d2 * cos_a < d2 * sin_cot) {
      label_[un] = label;
      queue_[tail++] = (nr << 16) | nc;
    }
  };
  while (head < tail) {
    const std::int32_t rc = queue_[head++];
    const std::int32_t r = rc >> 16;
    const std::int32_t c = rc & 0xFFFF;
    ring_bits |= 1U << static_cast<std::uint32_t>(r);
    const float d_here = range_[static_cast<std::size_t>(r * cols + c)];
    if (r > 0) {
      const auto pair = static_cast<std::size_t>(r - 1);
      visit(r - 1, c, d_here, v_cos_[pair], v_sin_cot_[pair]);
    }
    if (r + 1 < rows) {
      const auto pair = static_cast<std::size_t>(r);
      visit(r + 1, c, d_here, v_cos_[pair], v_sin_cot_[pair]);
    }
    visit(r, c == 0 ? cols - 1 : c - 1, d_here, h_cos_, h_sin_cot_);
    visit(r, c == cols - 1 ? 0 : c + 1, d_here, h_cos_, h_sin_cot_);
  }
  const auto rings = static_cast<std::uint32_t>(std::popcount(ring_bits));
  const bool feasible =
      tail >= params_.segment_min_points ||
      (tail >= params_.segment_valid_points && rings >= params_.segment_valid_rings);
  if (!feasible) {
    for (std::size_t i = 0; i < tail; ++i) {
      const std::int32_t rc = queue_[i];
      label_[static_cast<std::size_t>((rc >> 16) * cols + (rc & 0xFFFF))] = kOutlier;
    }
    stats_.outliers += static_cast<std::uint32_t>(tail);
  }
}

void FeatureExtractor::build_segmented_cloud() {
  seg_size_ = 0;
  const std::uint32_t stride = std::max<std::uint32_t>(1, params_.ground_column_stride);
  for (std::uint32_t r = 0; r < rows_; ++r) {
    ring_start_[r] = static_cast<std::int32_t>(seg_size_) + 5;
    std::uint32_t phase = 0;  // c % stride without a division per cell
    for (std::uint32_t c = 0; c < cols_; ++c, phase = phase + 1 == stride ? 0 : phase + 1) {
      const std::size_t cell = static_cast<std::size_t>(r) * cols_ + c;
      const bool ground = ground_[cell] != 0;
      const std::int32_t lab = label_[cell];
      if (!ground && (lab <= 0 || lab == kOutlier)) continue;
      if (ground && phase != 0 && c > 5 && c + 5 < cols_) continue;
      seg_[seg_size_++] = SegPoint{range_[cell], index_[cell], static_cast<std::uint16_t>(c),
                                   static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(ground)};
    }
    ring_end_[r] = static_cast<std::int32_t>(seg_size_) - 1 - 5;
  }
  stats_.segmented = static_cast<std::uint32_t>(seg_size_);
}

}  // namespace lins::estimator
