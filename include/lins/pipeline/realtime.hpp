// Real-time settings for the daemon's threads: CPU affinity, SCHED_FIFO priority, mlockall.
// Each one degrades to a logged warning when the process is not permitted (no CAP_SYS_NICE,
// RLIMIT_MEMLOCK too small, CPU absent), never to a failure.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lins/common/realtime_settings.hpp"

namespace lins::pipeline {

using lins::RealtimeConfig;  // the settings (include/lins/common/realtime_settings.hpp)
using lins::ThreadRealtime;

/// Outcome of applying a setting: empty when fine, else a warning text for the log.
struct RealtimeResult {
  std::vector<std::string> warnings;
};

/// Pins / prioritizes the calling thread; appends warnings on failure.
void apply_thread_realtime(const char* thread_name, const ThreadRealtime& rt, RealtimeResult& out);
/// mlockall(MCL_CURRENT | MCL_FUTURE) when requested.
void apply_memory_lock(bool lock, RealtimeResult& out);

/// Parses "name=cpu[:prio],..." (names: lidar_rx imu_rx estimator mapping output), the
/// command-line form of the settings; throws std::invalid_argument.
void parse_thread_settings(const std::string& text, RealtimeConfig& config);

/// The effective settings: the config file's `realtime.*`, with every thread setting and
/// mlockall given on the command line (`--threads`, `--mlockall`; non-default) winning.
[[nodiscard]] RealtimeConfig merge_realtime(const RealtimeConfig& file,
                                            const RealtimeConfig& command_line);

}  // namespace lins::pipeline
