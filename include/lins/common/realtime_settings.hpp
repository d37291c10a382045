// Real-time settings of the daemon's threads (config `realtime.*`, applied by lins_pipeline):
// CPU affinity and SCHED_FIFO priority per thread, and mlockall.
#pragma once

namespace lins {

struct ThreadRealtime {
  int cpu = -1;      ///< pin to this CPU; -1 = no pinning
  int priority = 0;  ///< SCHED_FIFO priority 1..99; 0 = normal scheduling

  bool operator==(const ThreadRealtime&) const = default;
};

struct RealtimeConfig {
  bool mlockall = false;  ///< realtime.mlockall
  ThreadRealtime lidar_rx;   ///< realtime.lidar_rx.*
  ThreadRealtime imu_rx;     ///< realtime.imu_rx.*
  ThreadRealtime estimator;  ///< realtime.estimator.*
  ThreadRealtime mapping;    ///< realtime.mapping.*
  ThreadRealtime output;     ///< realtime.output.*

  bool operator==(const RealtimeConfig&) const = default;
};

}  // namespace lins
