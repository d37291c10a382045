// Voxel-grid downsampling of the less-flat set without a hash table: the candidates arrive ring
// by ring in azimuth order (as LOAM downsamples per scan line), so the points of one ring that
// fall into one voxel are consecutive; each run is replaced by its centroid. O(n), sequential,
// deterministic, no allocation.
#pragma once

#include <span>

#include "lins/estimator/feature_types.hpp"

namespace lins::estimator {

class VoxelDownsampler {
 public:
  explicit VoxelDownsampler(std::size_t /*max_points*/) {}

  /// Replaces `out` with one centroid per run of same-ring points in one voxel of edge `voxel`.
  static void downsample(std::span<const FeaturePoint> in, float voxel,
                         FixedVector<FeaturePoint>& out);
};

}  // namespace lins::estimator
