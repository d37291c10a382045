// Feature points (Sect. III-B): edge set F_e and planar set F_p of one scan, in fixed-capacity
// buffers. Coordinates are float (lidar frame); time is the offset from the scan start.
#pragma once

#include <cstdint>

#include "lins/estimator/fixed_vector.hpp"

namespace lins::estimator {

struct FeaturePoint {
  float x = 0.F;
  float y = 0.F;
  float z = 0.F;
  float intensity = 0.F;
  std::int32_t time_ns = 0;  ///< offset from Scan::start_time (0 once deskewed to the scan end)
  std::uint8_t ring = 0;
  std::uint8_t reserved[3] = {0, 0, 0};
};

/// Features of one scan. sharp is a subset of less_sharp; flat were picked before less_flat
/// was voxel-downsampled (LOAM: current scan uses sharp/flat, the previous one less_*).
struct FeatureSet {
  FixedVector<FeaturePoint> sharp;
  FixedVector<FeaturePoint> less_sharp;
  FixedVector<FeaturePoint> flat;
  FixedVector<FeaturePoint> less_flat;

  void reserve(std::size_t edges, std::size_t planes) {
    sharp.reset_capacity(edges);
    less_sharp.reset_capacity(edges);
    flat.reset_capacity(planes);
    less_flat.reset_capacity(planes);
  }
  void clear() noexcept {
    sharp.clear();
    less_sharp.clear();
    flat.clear();
    less_flat.clear();
  }
};

}  // namespace lins::estimator
