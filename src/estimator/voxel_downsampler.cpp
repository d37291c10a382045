#include "lins/estimator/voxel_downsampler.hpp"

namespace lins::estimator {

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
