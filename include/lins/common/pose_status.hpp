// Tracking status carried by every published pose.
#pragma once

#include <cstdint>

namespace lins {

enum class PoseStatus : std::uint8_t {
  kInitializing = 0,  ///< no estimate yet (waiting for a stationary start or the first scans)
  kTracking = 1,      ///< lidar updates arriving and well constrained
  kDegraded = 2,      ///< lidar updates arriving but degenerate in some directions
  kImuOnly = 3,       ///< no lidar update for longer than the configured timeout
  kReset = 4,         ///< the filter was reset (divergence); pose jumped
};

}  // namespace lins
