#include "lins/estimator/voxel_downsampler.hpp"

#include <cmath>
#include <cstdint>

namespace lins::estimator {
namespace {

struct VoxelKey {
  std::int32_t x, y, z;
  std::uint8_t ring;
  bool operator==(const VoxelKey&) const = default;
};

VoxelKey key_of(const FeaturePoint& p, float inv) {
  return VoxelKey{static_cast<std::int32_t>(std::floor(p.x * inv)),
                  static_cast<std::int32_t>(std::floor(p.y * inv)),
                  static_cast<std::int32_t>(std::floor(p.z * inv)), p.ring};
}

}  // namespace

void VoxelDownsampler::downsample(std::span<const FeaturePoint> in, float voxel,
                                  FixedVector<FeaturePoint>& out) {
  out.clear();
  if (in.empty()) return;
  const float inv = 1.F / voxel;
  float sx = 0.F, sy = 0.F, sz = 0.F, si = 0.F;
  std::int64_t st = 0;
  std::uint32_t n = 0;
  VoxelKey current = key_of(in[0], inv);
  std::uint8_t ring = in[0].ring;
  const auto flush = [&] {
    const float inv_n = 1.F / static_cast<float>(n);
    FeaturePoint f;
    f.x = sx * inv_n;
    f.y = sy * inv_n;
    f.z = sz * inv_n;
    f.intensity = si * inv_n;
    f.time_ns = static_cast<std::int32_t>(st / static_cast<std::int64_t>(n));
    f.ring = ring;
    out.push_back(f);
  };
  for (const FeaturePoint& p : in) {
    const VoxelKey k = key_of(p, inv);
    if (!(k == current) && n > 0) {
      flush();
      sx = sy = sz = si = 0.F;
      st = 0;
      n = 0;
    }
    current = k;
    ring = p.ring;
    sx += p.x;
    sy += p.y;
    sz += p.z;
    si += p.intensity;
    st += p.time_ns;
    ++n;
  }
  if (n > 0) flush();
}

}  // namespace lins::estimator
