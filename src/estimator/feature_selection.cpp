// LOAM curvature per ring, rejection of occluded and beam-parallel points, and the per-sector
// selection of sharp / less-sharp edges and flat / less-flat planar points.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <utility>

#include "lins/estimator/feature_extractor.hpp"

namespace lins::estimator {

void FeatureExtractor::compute_curvature() {
  // Straight loops over the range array (vectorised); the sum runs in the same order for every
  // point, so the result does not depend on how the loop is vectorised.
  const std::size_t n = seg_size_;
  const float* const r = seg_range_.data();
  float* const curv = curvature_.data();
  std::fill(curv, curv + std::min<std::size_t>(n, 5), 0.F);
  for (std::size_t i = 5; i + 5 < n; ++i) {
    float diff = -10.F * r[i];
    diff += r[i - 5];
    diff += r[i - 4];
    diff += r[i - 3];
    diff += r[i - 2];
    diff += r[i - 1];
    diff += r[i + 1];
    diff += r[i + 2];
    diff += r[i + 3];
    diff += r[i + 4];
    diff += r[i + 5];
    curv[i] = diff * diff;
  }
  if (n > 5) std::fill(curv + std::max<std::size_t>(n - 5, 5), curv + n, 0.F);
  std::fill(kind_.begin(), kind_.begin() + static_cast<std::ptrdiff_t>(n), std::int8_t{0});
}

void FeatureExtractor::reject_unreliable() {
  const std::size_t n = seg_size_;
  const float* const r = seg_range_.data();
  const std::uint16_t* const col = seg_col_.data();
  std::uint8_t* const picked = picked_.data();
  const float gap = params_.occlusion_gap;
  const float ratio = params_.parallel_ratio;
  std::fill(picked, picked + n, std::uint8_t{0});
  if (n < 12) return;
  // Beam nearly parallel to the surface: both neighbours far in range (vectorised pass).
  for (std::size_t i = 5; i + 6 < n; ++i) {
    const float d1 = r[i];
    const bool far_prev = std::fabs(r[i - 1] - d1) > ratio * d1;
    const bool far_next = std::fabs(r[i + 1] - d1) > ratio * d1;
    picked[i] = static_cast<std::uint8_t>(far_prev & far_next);
  }
  // Occlusion: the farther side of a depth jump is hidden from the next scan's viewpoint.
  for (std::size_t i = 5; i + 6 < n; ++i) {
    const float jump = r[i] - r[i + 1];
    if (!(std::fabs(jump) > gap)) continue;
    if (std::abs(static_cast<int>(col[i + 1]) - static_cast<int>(col[i])) >= 10) continue;
    if (jump > 0.F) {
      std::fill(picked + i - 5, picked + i + 1, std::uint8_t{1});
    } else {
      std::fill(picked + i + 1, picked + i + 7, std::uint8_t{1});
    }
  }
}

void FeatureExtractor::suppress_neighbours(std::int32_t k) {
  const auto n = static_cast<std::int32_t>(seg_size_);
  const std::uint16_t* const col = seg_col_.data();
  std::uint8_t* const picked = picked_.data();
  picked[k] = 1;
  for (std::int32_t l = 1; l <= 5 && k + l < n; ++l) {
    const std::int32_t a = k + l;
    if (std::abs(static_cast<int>(col[a]) - static_cast<int>(col[a - 1])) > 10) break;
    picked[a] = 1;
  }
  for (std::int32_t l = 1; l <= 5 && k - l >= 0; ++l) {
    const std::int32_t a = k - l;
    if (std::abs(static_cast<int>(col[a]) - static_cast<int>(col[a + 1])) > 10) break;
    picked[a] = 1;
  }
}

void FeatureExtractor::select_ring(std::uint32_t ring, std::span<const LidarPoint> points,
                                   FeatureSet& out) {
  const std::int32_t start = ring_start_[ring];
  const std::int32_t end = ring_end_[ring];
  less_flat_size_ = 0;
  if (end - start < 6) return;
  const auto sectors = static_cast<std::int32_t>(std::max<std::uint32_t>(1, params_.sectors));
  for (std::int32_t s = 0; s < sectors; ++s) {
    const std::int32_t sp = (start * (sectors - s) + end * s) / sectors;
    const std::int32_t ep = (start * (sectors - 1 - s) + end * (s + 1)) / sectors - 1;
    if (sp >= ep) continue;
    select_sector(sp, ep, points, out);
  }
  const std::int32_t* const candidates = less_flat_.data();
  VoxelDownsampler::append_ring_runs(
      less_flat_size_,
      [points, candidates](std::size_t i) -> const LidarPoint& {
        return points[static_cast<std::size_t>(candidates[i])];
      },
      params_.less_flat_voxel, out.less_flat);
}

void FeatureExtractor::select_sector(std::int32_t sp, std::int32_t ep,
                                     std::span<const LidarPoint> points, FeatureSet& out) {
  // Keys: float bits (monotonic for c >= 0) << 32 | index, so that a larger key is a larger
  // curvature and, on a tie, a larger index. LOAM visits the candidates sorted by curvature and
  // skips the ones already picked (suppressed by an earlier pick); because picks only ever add
  // to `picked`, the next one it takes is always the extreme key among the candidates not yet
  // picked. Selecting that extreme again after each pick gives the same features without a
  // sort, whose data-dependent branches mispredict on every other comparison: the scans below
  // are straight compare-and-select loops over a few dozen keys, and there are at most
  // max_less_sharp (edges) and max_flat (planes) of them per sector.
  const float* const curv = curvature_.data();
  const std::uint8_t* const seg_ground = seg_ground_.data();
  const std::int32_t* const seg_point = seg_point_.data();
  const std::uint8_t* const picked = picked_.data();
  std::int8_t* const kind = kind_.data();
  const auto idx = [](std::uint64_t key) { return static_cast<std::int32_t>(key & 0xFFFFFFFFULL); };
  std::uint64_t* const edge_keys = candidate_keys_.data();
  std::uint64_t* const flat_keys = candidate_keys_.data() + candidate_keys_.size() / 2;
  const float edge_threshold = params_.edge_threshold;
  const float surf_threshold = params_.surf_threshold;
  std::size_t n_edge = 0, n_flat = 0;
  for (std::int32_t k = sp; k <= ep; ++k) {
    const float c = curv[k];
    const std::uint64_t key =
        (static_cast<std::uint64_t>(std::bit_cast<std::uint32_t>(c)) << 32) |
        static_cast<std::uint32_t>(k);
    // Branch-free appends, in index order: the key is written either way, the count moves only
    // when it counts.
    edge_keys[n_edge] = key;
    n_edge += static_cast<std::size_t>((c > edge_threshold) & (seg_ground[k] == 0));
    flat_keys[n_flat] = key;
    n_flat += static_cast<std::size_t>(c < surf_threshold);
  }
  // A candidate that is (or becomes) picked gets a key that never wins: 0 for the edges (their
  // curvature is > edge_threshold >= 0, so their keys are > 0; index 0 stays a valid cell), and
  // for the planes curvature bits of all ones (above any finite curvature) with the index kept,
  // so that re-testing a retired key reads a valid cell; as masks, so that no branch depends
  // on the data. After a pick, only the candidates within 5 positions of it can have been
  // suppressed: the keys are in index order and suppress_neighbours() reaches 5 indices either
  // side.
  const auto picked_mask = [picked, idx](std::uint64_t key) {
    return std::uint64_t{0} - static_cast<std::uint64_t>(picked[idx(key)] != 0);
  };
  const auto retire_edges = [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) edge_keys[i] &= ~picked_mask(edge_keys[i]);
  };
  const auto retire_flats = [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) flat_keys[i] |= picked_mask(flat_keys[i]) << 32;
  };
  const auto near = [](std::size_t j, std::size_t n) {
    return std::pair<std::size_t, std::size_t>{j >= 5 ? j - 5 : 0, std::min(n, j + 6)};
  };
  retire_edges(0, n_edge);
  for (std::uint32_t edges = 1; edges <= params_.max_less_sharp; ++edges) {
    std::uint64_t best = 0;
    std::size_t best_j = 0;
    for (std::size_t j = 0; j < n_edge; ++j) {
      const bool better = edge_keys[j] > best;
      best = better ? edge_keys[j] : best;
      best_j = better ? j : best_j;
    }
    if (best == 0) break;  // no candidate left
    const std::int32_t k = idx(best);
    const FeaturePoint f = to_feature(points[static_cast<std::size_t>(seg_point[k])]);
    if (edges <= params_.max_sharp) {
      kind[k] = 2;
      out.sharp.push_back(f);
    } else {
      kind[k] = 1;
    }
    out.less_sharp.push_back(f);
    suppress_neighbours(k);
    const auto [lo, hi] = near(best_j, n_edge);
    retire_edges(lo, hi);
  }
  constexpr std::uint64_t kRetired = 0xFFFFFFFFULL << 32;
  retire_flats(0, n_flat);
  for (std::uint32_t flats = 0; flats < params_.max_flat; ++flats) {
    std::uint64_t best = ~std::uint64_t{0};
    std::size_t best_j = 0;
    for (std::size_t j = 0; j < n_flat; ++j) {
      const bool better = flat_keys[j] < best;
      best = better ? flat_keys[j] : best;
      best_j = better ? j : best_j;
    }
    if ((best & kRetired) == kRetired) break;  // none left (or no candidate at all)
    const std::int32_t k = idx(best);
    kind[k] = -1;
    out.flat.push_back(to_feature(points[static_cast<std::size_t>(seg_point[k])]));
    suppress_neighbours(k);
    const auto [lo, hi] = near(best_j, n_flat);
    retire_flats(lo, hi);
  }
  // The rest of the sector (not sharp / less sharp) is less flat; downsampled per ring.
  std::int32_t* const less_flat = less_flat_.data();
  std::size_t m = less_flat_size_;
  for (std::int32_t k = sp; k <= ep; ++k) {
    less_flat[m] = seg_point[k];  // branch-free append
    m += kind[k] <= 0 ? 1 : 0;
  }
  less_flat_size_ = m;
}

}  // namespace lins::estimator
