#include "lins/estimator/voxel_downsampler.hpp"

#include <cmath>

namespace lins::estimator {
namespace {

std::uint64_t voxel_key(const FeaturePoint& p, float inv) {
  // 21 bits per axis (+/- 1e6 voxels) packed into one 64-bit key.
  const auto cell = [inv](float c) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(c * inv)) + (1 << 20)) &
           0x1FFFFFULL;
  };
  return cell(p.x) | (cell(p.y) << 21) | (cell(p.z) << 42);
}

std::size_t next_pow2(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

}  // namespace

VoxelDownsampler::VoxelDownsampler(std::size_t max_points)
    : table_(next_pow2(2 * max_points + 16)), accum_(max_points + 1) {
  mask_ = table_.size() - 1;
}

void VoxelDownsampler::downsample(std::span<const FeaturePoint> in, float voxel,
                                  FixedVector<FeaturePoint>& out) {
  out.clear();
  ++generation_;
  if (generation_ == 0) {  // wrapped: invalidate every slot once
    for (auto& s : table_) s.generation = 0;
    generation_ = 1;
  }
  const float inv = 1.F / voxel;
  std::size_t used = 0;
  const std::size_t limit = accum_.size() < out.capacity() ? accum_.size() : out.capacity();
  for (const FeaturePoint& p : in) {
    const std::uint64_t key = voxel_key(p, inv);
    std::uint64_t h = (key * 0x9E3779B97F4A7C15ULL) >> 20;
    Slot* slot = nullptr;
    for (std::size_t probe = 0; probe <= mask_; ++probe, ++h) {
      Slot& s = table_[h & mask_];
      if (s.generation != generation_ || s.key == key) {
        slot = &s;
        break;
      }
    }
    if (slot == nullptr) break;  // table full (cannot happen: sized 2x the input capacity)
    if (slot->generation != generation_) {
      if (used >= limit) continue;
      slot->generation = generation_;
      slot->key = key;
      slot->out = static_cast<std::int32_t>(used);
      accum_[used++] = Accum{p.x, p.y, p.z, p.intensity, p.time_ns, 1, p.ring};
      continue;
    }
    Accum& a = accum_[static_cast<std::size_t>(slot->out)];
    a.x += p.x;
    a.y += p.y;
    a.z += p.z;
    a.intensity += p.intensity;
    a.time_ns += p.time_ns;
    ++a.count;
  }
  for (std::size_t i = 0; i < used; ++i) {
    const Accum& a = accum_[i];
    const float inv_n = 1.F / static_cast<float>(a.count);
    FeaturePoint fp;
    fp.x = a.x * inv_n;
    fp.y = a.y * inv_n;
    fp.z = a.z * inv_n;
    fp.intensity = a.intensity * inv_n;
    fp.time_ns = static_cast<std::int32_t>(a.time_ns / static_cast<std::int64_t>(a.count));
    fp.ring = a.ring;
    out.push_back(fp);
  }
}

}  // namespace lins::estimator
