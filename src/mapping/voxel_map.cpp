#include "lins/mapping/voxel_map.hpp"

#include <algorithm>
#include <cmath>

namespace lins::mapping {

namespace {
std::uint32_t next_pow2(std::uint32_t v) {
  std::uint32_t p = 1;
  while (p < v) p <<= 1U;
  return p;
}
}  // namespace

VoxelMap::VoxelMap(const VoxelMapParams& params)
    : params_(params),
      inv_size_(1.0F / params.voxel_size),
      voxels_(params.max_voxels),
      slots_(next_pow2(params.max_voxels * 2U), kEmpty),
      slot_mask_(next_pow2(params.max_voxels * 2U) - 1U) {
  free_list_.reserve(params.max_voxels);
  for (std::uint32_t i = params.max_voxels; i > 0; --i) free_list_.push_back(i - 1);
}

VoxelMap::Key VoxelMap::key_of(const Eigen::Vector3f& p) const noexcept {
  return {static_cast<std::int32_t>(std::floor(p.x() * inv_size_)),
          static_cast<std::int32_t>(std::floor(p.y() * inv_size_)),
          static_cast<std::int32_t>(std::floor(p.z() * inv_size_))};
}

std::uint32_t VoxelMap::slot_of(const Key& k) const noexcept {
  // Teschner et al. spatial hash (large primes), masked to the table size.
  const auto h = (static_cast<std::uint32_t>(k.x) * 73856093U) ^
                 (static_cast<std::uint32_t>(k.y) * 19349669U) ^
                 (static_cast<std::uint32_t>(k.z) * 83492791U);
  return h & slot_mask_;
}

std::uint32_t VoxelMap::find(const Key& k) const noexcept {
  for (std::uint32_t s = slot_of(k);; s = (s + 1U) & slot_mask_) {
    const std::uint32_t v = slots_[s];
    if (v == kEmpty) return kEmpty;
    if (voxels_[v].key == k) return v;
  }
}

bool VoxelMap::insert(const Eigen::Vector3f& p) {
  if (!p.allFinite()) return false;
  const Key k = key_of(p);
  std::uint32_t s = slot_of(k);
  for (;; s = (s + 1U) & slot_mask_) {
    const std::uint32_t v = slots_[s];
    if (v == kEmpty) break;
    if (voxels_[v].key == k) {
      Voxel& vox = voxels_[v];
      if (vox.count >= kPointsPerVoxel) return false;
      const float min_sq = params_.min_point_spacing * params_.min_point_spacing;
      for (int i = 0; i < vox.count; ++i) {
        if ((vox.pts[static_cast<std::size_t>(i)] - p).squaredNorm() < min_sq) return false;
      }
      vox.pts[static_cast<std::size_t>(vox.count++)] = p;
      ++points_;
      return true;
    }
  }
  if (free_list_.empty()) {
    ++rejected_full_;
    return false;
  }
  const std::uint32_t v = free_list_.back();
  free_list_.pop_back();
  Voxel& vox = voxels_[v];
  vox.key = k;
  vox.count = 1;
  vox.pts[0] = p;
  vox.used = true;
  slots_[s] = v;
  ++used_voxels_;
  ++points_;
  return true;
}

void VoxelMap::scan_voxel(std::uint32_t v, const Eigen::Vector3f& q, int k, float max_sq,
                          Neighbours& out) const {
  const Voxel& vox = voxels_[v];
  for (int i = 0; i < vox.count; ++i) {
    const Eigen::Vector3f& p = vox.pts[static_cast<std::size_t>(i)];
    const float d = (p - q).squaredNorm();
    if (d > max_sq || (out.count == k && d >= out.sq_dist[static_cast<std::size_t>(k - 1)])) {
      continue;
    }
    // Insertion into the sorted list (k is small).
    int j = out.count < k ? out.count++ : k - 1;
    while (j > 0 && out.sq_dist[static_cast<std::size_t>(j - 1)] > d) {
      out.sq_dist[static_cast<std::size_t>(j)] = out.sq_dist[static_cast<std::size_t>(j - 1)];
      out.points[static_cast<std::size_t>(j)] = out.points[static_cast<std::size_t>(j - 1)];
      --j;
    }
    out.sq_dist[static_cast<std::size_t>(j)] = d;
    out.points[static_cast<std::size_t>(j)] = p;
  }
}

void VoxelMap::nearest(const Eigen::Vector3f& q, int k, float max_dist, Neighbours& out) const {
  out.count = 0;
  if (k > Neighbours::kMax) k = Neighbours::kMax;
  const Eigen::Vector3f s = q * inv_size_;
  const Key base = key_of(q);
  // The neighbour voxel on the side nearest to q, per axis.
  const std::int32_t dx = (s.x() - static_cast<float>(base.x)) < 0.5F ? -1 : 1;
  const std::int32_t dy = (s.y() - static_cast<float>(base.y)) < 0.5F ? -1 : 1;
  const std::int32_t dz = (s.z() - static_cast<float>(base.z)) < 0.5F ? -1 : 1;
  const float max_sq = max_dist * max_dist;
  for (int i = 0; i < 8; ++i) {
    const Key kk{base.x + ((i & 1) != 0 ? dx : 0), base.y + ((i & 2) != 0 ? dy : 0),
                 base.z + ((i & 4) != 0 ? dz : 0)};
    const std::uint32_t v = find(kk);
    if (v != kEmpty) scan_voxel(v, q, k, max_sq, out);
  }
}

void VoxelMap::clear() {
  std::fill(slots_.begin(), slots_.end(), kEmpty);
  free_list_.clear();
  for (std::uint32_t i = static_cast<std::uint32_t>(voxels_.size()); i > 0; --i) {
    voxels_[i - 1].used = false;
    voxels_[i - 1].count = 0;
    free_list_.push_back(i - 1);
  }
  used_voxels_ = 0;
  points_ = 0;
}

void VoxelMap::erase_slot(std::uint32_t slot) {
  // Backward-shift deletion keeps every probe chain unbroken.
  std::uint32_t hole = slot;
  for (std::uint32_t s = (slot + 1U) & slot_mask_; slots_[s] != kEmpty; s = (s + 1U) & slot_mask_) {
    const std::uint32_t home = slot_of(voxels_[slots_[s]].key);
    // Move s into the hole if its home is not in the cyclic range (hole, s].
    const bool in_range = (hole <= s) ? (home > hole && home <= s) : (home > hole || home <= s);
    if (!in_range) {
      slots_[hole] = slots_[s];
      hole = s;
    }
  }
  slots_[hole] = kEmpty;
}

std::uint32_t VoxelMap::evict_outside(const Eigen::Vector3f& centre, float radius) {
  const float r_sq = radius * radius;
  std::uint32_t removed = 0;
  for (std::uint32_t v = 0; v < voxels_.size(); ++v) {
    Voxel& vox = voxels_[v];
    if (!vox.used) continue;
    const Eigen::Vector3f c((static_cast<float>(vox.key.x) + 0.5F) * params_.voxel_size,
                            (static_cast<float>(vox.key.y) + 0.5F) * params_.voxel_size,
                            (static_cast<float>(vox.key.z) + 0.5F) * params_.voxel_size);
    if ((c - centre).squaredNorm() <= r_sq) continue;
    for (std::uint32_t s = slot_of(vox.key);; s = (s + 1U) & slot_mask_) {
      if (slots_[s] == v) {
        erase_slot(s);
        break;
      }
    }
    points_ -= static_cast<std::uint64_t>(vox.count);
    vox.used = false;
    vox.count = 0;
    free_list_.push_back(v);
    --used_voxels_;
    ++removed;
  }
  return removed;
}

}  // namespace lins::mapping
