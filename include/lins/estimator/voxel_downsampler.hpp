// Voxel-grid downsampling into a fixed-size open-addressing hash (no allocation after
// construction). Output points are voxel centroids in first-seen order (deterministic).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "lins/estimator/feature_types.hpp"

namespace lins::estimator {

class VoxelDownsampler {
 public:
  explicit VoxelDownsampler(std::size_t max_points);

  /// Replaces `out` with one centroid per occupied voxel of edge `voxel` metres.
  void downsample(std::span<const FeaturePoint> in, float voxel, FixedVector<FeaturePoint>& out);

 private:
  struct Slot {
    std::uint64_t key = 0;
    std::uint32_t generation = 0;
    std::int32_t out = -1;
  };
  struct Accum {
    float x, y, z, intensity;
    std::int64_t time_ns;
    std::uint32_t count;
    std::uint8_t ring;
  };
  std::vector<Slot> table_;
  std::vector<Accum> accum_;
  std::uint64_t mask_ = 0;
  std::uint32_t generation_ = 0;
};

}  // namespace lins::estimator
