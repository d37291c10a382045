// The monotonic clock in nanoseconds, for latencies, pacing and watchdogs (never the run clock,
// which is lins::TimeNs since the UNIX epoch).
#pragma once

#include <chrono>
#include <cstdint>

namespace lins {

/// std::chrono::steady_clock now, ns since its (arbitrary) epoch.
[[nodiscard]] inline std::int64_t steady_ns() noexcept {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace lins
