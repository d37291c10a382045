#include "lins/estimator/voxel_downsampler.hpp"

namespace lins::estimator {

void VoxelDownsampler::append_centroid(const Sums& s, std::uint8_t ring,
                                       FixedVector<FeaturePoint>& out) noexcept {
  const float inv_n = 1.F / static_cast<float>(s.n);
  FeaturePoint f;
  f.x = s.x * inv_n;
  f.y = s.y * inv_n;
  f.z = s.z * inv_n;
  f.intensity = s.intensity * inv_n;
  // The integer mean truncated toward zero, through double: exact while |sum| < 2^53 (runs of
  // fewer than 2^22 points), and a double division is several times faster than an int64 one.
  f.time_ns = static_cast<std::int32_t>(static_cast<double>(s.time_ns) / static_cast<double>(s.n));
  f.ring = ring;
  out.push_back(f);
}

void VoxelDownsampler::downsample(std::span<const FeaturePoint> in, float voxel,
                                  FixedVector<FeaturePoint>& out) {
  out.clear();
  // Runs never span two rings: downsample each stretch of one ring on its own.
  std::size_t begin = 0;
  while (begin < in.size()) {
    std::size_t end = begin + 1;
    while (end < in.size() && in[end].ring == in[begin].ring) ++end;
    const std::span<const FeaturePoint> ring = in.subspan(begin, end - begin);
    append_ring_runs(ring.size(), [ring](std::size_t i) -> const FeaturePoint& { return ring[i]; },
                     voxel, out);
    begin = end;
  }
}

}  // namespace lins::estimator
