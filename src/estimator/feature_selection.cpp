// LOAM curvature per ring, rejection of occluded and beam-parallel points, and the per-sector
// selection of sharp / less-sharp edges and flat / less-flat planar points.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>

#include "lins/estimator/feature_extractor.hpp"

namespace lins::estimator {

void FeatureExtractor::compute_curvature() {
  const auto n = static_cast<std::int32_t>(seg_size_);
  for (std::int32_t i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    picked_[ui] = 0;
    kind_[ui] = 0;
    curvature_[ui] = 0.F;
    if (i < 5 || i + 5 >= n) continue;
    float diff = -10.F * seg_[ui].range;
    for (std::int32_t k = -5; k <= 5; ++k) {
      if (k != 0) diff += seg_[static_cast<std::size_t>(i + k)].range;
    }
    curvature_[ui] = diff * diff;
  }
}

void FeatureExtractor::reject_unreliable() {
  const auto n = static_cast<std::int32_t>(seg_size_);
  const float gap = params_.occlusion_gap;
  const float ratio = params_.parallel_ratio;
  for (std::int32_t i = 5; i + 6 < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const float d1 = seg_[ui].range;
    const float d2 = seg_[ui + 1].range;
    const int col_diff =
        std::abs(static_cast<int>(seg_[ui + 1].col) - static_cast<int>(seg_[ui].col));
    if (col_diff < 10) {
      // Occlusion: the farther side of a depth jump is hidden from the next scan's viewpoint.
      if (d1 - d2 > gap) {
        for (std::int32_t k = 0; k <= 5; ++k) picked_[static_cast<std::size_t>(i - k)] = 1;
      } else if (d2 - d1 > gap) {
        for (std::int32_t k = 1; k <= 6; ++k) picked_[static_cast<std::size_t>(i + k)] = 1;
      }
    }
    // Beam nearly parallel to the surface: both neighbours far in range.
    const float dprev = std::fabs(seg_[ui - 1].range - d1);
    const float dnext = std::fabs(d2 - d1);
    if (dprev > ratio * d1 && dnext > ratio * d1) picked_[ui] = 1;
  }
}

void FeatureExtractor::suppress_neighbours(std::int32_t k) {
  const auto n = static_cast<std::int32_t>(seg_size_);
  picked_[static_cast<std::size_t>(k)] = 1;
  for (std::int32_t l = 1; l <= 5 && k + l < n; ++l) {
    const auto a = static_cast<std::size_t>(k + l);
    if (std::abs(static_cast<int>(seg_[a].col) - static_cast<int>(seg_[a - 1].col)) > 10) break;
    picked_[a] = 1;
  }
  for (std::int32_t l = 1; l <= 5 && k - l >= 0; ++l) {
    const auto a = static_cast<std::size_t>(k - l);
    if (std::abs(static_cast<int>(seg_[a].col) - static_cast<int>(seg_[a + 1].col)) > 10) break;
    picked_[a] = 1;
  }
}

void FeatureExtractor::select_ring(std::uint32_t ring, std::span<const LidarPoint> points,
                                   FeatureSet& out) {
  const std::int32_t start = ring_start_[ring];
  const std::int32_t end = ring_end_[ring];
  if (end - start < 6) return;
  const auto sectors = static_cast<std::int32_t>(std::max<std::uint32_t>(1, params_.sectors));
  for (std::int32_t s = 0; s < sectors; ++s) {
    const std::int32_t sp = (start * (sectors - s) + end * s) / sectors;
    const std::int32_t ep = (start * (sectors - 1 - s) + end * (s + 1)) / sectors - 1;
    if (sp >= ep) continue;
    select_sector(sp, ep, points, out);
  }
}

void FeatureExtractor::select_sector(std::int32_t sp, std::int32_t ep,
                                     std::span<const LidarPoint> points, FeatureSet& out) {
  // Keys: float bits (monotonic for c >= 0) << 32 | index. Only edge candidates
  // (c > edge_threshold, not ground) are sorted in full; for the flat ones a partial sort of
  // the few lowest is enough (each pick suppresses at most 10 neighbours).
  const auto key_of = [this](std::size_t k) {
    return (static_cast<std::uint64_t>(std::bit_cast<std::uint32_t>(curvature_[k])) << 32) |
           static_cast<std::uint64_t>(k);
  };
  const auto idx = [](std::uint64_t key) { return static_cast<std::int32_t>(key & 0xFFFFFFFFULL); };
  std::uint64_t* edge_keys = sort_keys_.data();
  std::uint64_t* flat_keys = sort_keys_.data() + sort_keys_.size() / 2;
  std::size_t n_edge = 0, n_flat = 0;
  for (std::int32_t k = sp; k <= ep; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    const float c = curvature_[uk];
    if (c > params_.edge_threshold && seg_[uk].ground == 0) edge_keys[n_edge++] = key_of(uk);
    if (c < params_.surf_threshold) flat_keys[n_flat++] = key_of(uk);
  }
  std::sort(edge_keys, edge_keys + n_edge);
  std::uint32_t edges = 0;
  for (std::size_t j = n_edge; j-- > 0;) {
    const std::int32_t k = idx(edge_keys[j]);
    const auto uk = static_cast<std::size_t>(k);
    if (picked_[uk] != 0) continue;
    ++edges;
    const FeaturePoint f = to_feature(points[static_cast<std::size_t>(seg_[uk].point)]);
    if (edges <= params_.max_sharp) {
      kind_[uk] = 2;
      out.sharp.push_back(f);
      out.less_sharp.push_back(f);
    } else if (edges <= params_.max_less_sharp) {
      kind_[uk] = 1;
      out.less_sharp.push_back(f);
    } else {
      break;
    }
    suppress_neighbours(k);
  }
  std::size_t sorted = std::min<std::size_t>(n_flat, 11 * params_.max_flat + 16);
  if (sorted < n_flat) std::nth_element(flat_keys, flat_keys + sorted, flat_keys + n_flat);
  std::sort(flat_keys, flat_keys + sorted);
  std::uint32_t flats = 0;
  for (std::size_t j = 0; j < n_flat && flats < params_.max_flat; ++j) {
    if (j == sorted) {  // rare: many picked points, sort the rest too
      std::sort(flat_keys + sorted, flat_keys + n_flat);
      sorted = n_flat;
    }
    const std::int32_t k = idx(flat_keys[j]);
    const auto uk = static_cast<std::size_t>(k);
    if (picked_[uk] != 0) continue;
    ++flats;
    kind_[uk] = -1;
    out.flat.push_back(to_feature(points[static_cast<std::size_t>(seg_[uk].point)]));
    suppress_neighbours(k);
  }
  for (std::int32_t k = sp; k <= ep; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    if (kind_[uk] <= 0) {
      less_flat_candidates_.push_back(to_feature(points[static_cast<std::size_t>(seg_[uk].point)]));
    }
  }
}

}  // namespace lins::estimator
