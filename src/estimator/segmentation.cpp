// Point-cloud segmentation on the range image (LeGO-LOAM): breadth-first growth with the angle
// criterion, small clusters dropped, then the segmented cloud ordered ring by ring.
#include <algorithm>
#include <bit>
#include <cstring>

#include "lins/estimator/feature_extractor.hpp"

namespace lins::estimator {

void FeatureExtractor::segment() {
  // Seeds in row-major order: the next unlabelled cell, found by memchr (labels are bytes and
  // kUnlabelled is 0; most cells are labelled by the time the scan reaches them).
  static_assert(sizeof(Label) == 1 && kUnlabelled == 0);
  const Label* const label = label_.data();
  for (std::uint32_t r = 0; r < rows_; ++r) {
    const Label* p = label + cell_of(r, 0);
    const Label* const end = p + cols_;
    while (p < end) {
      p = static_cast<const Label*>(std::memchr(p, 0, static_cast<std::size_t>(end - p)));
      if (p == nullptr) break;
      const auto cell = static_cast<std::uint32_t>(p - label);
      grow_cluster(cell, r);
      stats_.clusters += *p == kSegment ? 1U : 0U;
      ++p;
    }
  }
}

void FeatureExtractor::grow_cluster(std::uint32_t seed_cell, std::uint32_t seed_ring) {
  const std::uint32_t cols = cols_;
  const std::uint32_t stride = stride_;
  const float* const range = range_.data();
  Label* const lab = label_.data();
  std::uint32_t* const queue = queue_.data();
  const float h_cos = h_cos_, h_sin_cot = h_sin_cot_;
  const float* const v_cos = v_cos_.data();
  const float* const v_sin_cot = v_sin_cot_.data();
  // Queue entries carry the ring, so a vertical step is one addition to the entry.
  const std::uint32_t vertical_step = stride + (1U << kRingShift);
  std::uint32_t head = 0;
  std::uint32_t tail = 0;
  std::uint32_t ring_mask = 0;  // rows <= LidarGeometry::kMaxRings = 32
  queue[tail++] = seed_cell | seed_ring << kRingShift;
  lab[seed_cell] = kSegment;
  // beta = atan2(d2 sin a, d1 - d2 cos a) > theta, without trigonometry per pair. The guard
  // rows and columns are never kUnlabelled, so an out-of-image entry is never queued.
  const auto visit = [&](std::uint32_t entry, float d_here, float cos_a, float sin_cot) {
    const std::uint32_t ncell = entry & kCellMask;
    if (lab[ncell] != kUnlabelled) return;
    const float d_there = range[ncell];
    const float d1 = std::max(d_here, d_there);
    const float d2 = std::min(d_here, d_there);
    if (d1 - d2 * cos_a < d2 * sin_cot) {
      lab[ncell] = kSegment;
      queue[tail++] = entry;
    }
  };
  while (head < tail) {
    const std::uint32_t entry = queue[head++];
    const std::uint32_t cell = entry & kCellMask;
    const std::uint32_t r = entry >> kRingShift;
    ring_mask |= 1U << r;
    const float d_here = range[cell];
    // Ring pairs (r - 1, r) and (r, r + 1).
    visit(entry - vertical_step, d_here, v_cos[r], v_sin_cot[r]);
    visit(entry + vertical_step, d_here, v_cos[r + 1], v_sin_cot[r + 1]);
    // Column neighbours; across the 0 / 360 deg seam through the guard columns.
    visit(lab[cell - 1] == kWrap ? entry + cols - 1 : entry - 1, d_here, h_cos, h_sin_cot);
    visit(lab[cell + 1] == kWrap ? entry + 1 - cols : entry + 1, d_here, h_cos, h_sin_cot);
  }
  const auto rings = static_cast<std::uint32_t>(std::popcount(ring_mask));
  const bool feasible =
      tail >= params_.segment_min_points ||
      (tail >= params_.segment_valid_points && rings >= params_.segment_valid_rings);
  if (!feasible) {
    for (std::uint32_t i = 0; i < tail; ++i) lab[queue[i] & kCellMask] = kOutlier;
    stats_.outliers += tail;
  }
}

void FeatureExtractor::build_segmented_cloud() {
  const std::uint32_t cols = cols_;
  const float* const range = range_.data();
  const std::int32_t* const index = index_.data();
  const Label* const label = label_.data();
  const std::uint8_t* const ground_kept = ground_kept_.data();
  float* const seg_range = seg_range_.data();
  std::int32_t* const seg_point = seg_point_.data();
  std::uint16_t* const seg_col = seg_col_.data();
  std::uint8_t* const seg_ground = seg_ground_.data();
  std::size_t n = 0;
  for (std::uint32_t r = 0; r < rows_; ++r) {
    ring_start_[r] = static_cast<std::int32_t>(n) + 5;
    const std::size_t first = cell_of(r, 0);
    for (std::uint32_t c = 0; c < cols; ++c) {
      const std::size_t cell = first + c;
      const Label lab = label[cell];
      const bool is_ground = lab == kGround;
      // Accepted segments, and the ground subsampled by column (ground_kept_).
      const bool keep = is_ground ? ground_kept[c] != 0 : lab == kSegment;
      // Branch-free append: the slot is written either way, the count moves only when kept.
      seg_range[n] = range[cell];
      seg_point[n] = index[cell];
      seg_col[n] = static_cast<std::uint16_t>(c);
      seg_ground[n] = static_cast<std::uint8_t>(is_ground);
      n += keep ? 1 : 0;
    }
    ring_end_[r] = static_cast<std::int32_t>(n) - 1 - 5;
  }
  seg_size_ = n;
  stats_.segmented = static_cast<std::uint32_t>(n);
}

}  // namespace lins::estimator
