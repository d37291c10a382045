// One assembled lidar revolution. Points live in a buffer from a pool allocated at start-up;
// a Scan is a view handed over by pool index, never copied.
#pragma once

#include <cstdint>
#include <span>

#include "lins/common/lidar_types.hpp"
#include "lins/common/time.hpp"

namespace lins {

struct Scan {
  std::uint64_t sequence = 0;      ///< increments per assembled scan
  TimeNs start_time = 0;           ///< run-clock time of the earliest firing
  TimeNs end_time = 0;             ///< run-clock time of the latest firing
  std::uint32_t packets = 0;       ///< packets that contributed
  std::uint32_t missing_packets = 0;  ///< estimated from azimuth / time gaps
  std::uint16_t pool_index = 0;    ///< which pool buffer holds the points
  /// The front end rejected packets during this scan or within lidar.integrity_hold_s before
  /// its end (forged / interleaved stream): its estimate is published degraded, not tracking.
  bool suspect = false;
  std::span<LidarPoint> points;    ///< time_ns relative to start_time
};

}  // namespace lins
