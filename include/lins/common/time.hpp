// One clock per run, in nanoseconds (ARCHITECTURE.md "Time").
#pragma once

#include <cstdint>

namespace lins {

/// Nanoseconds since the UNIX epoch on the run clock (UTC when sensors are GPS-locked).
using TimeNs = std::int64_t;

inline constexpr TimeNs kNsPerUs = 1'000;
inline constexpr TimeNs kNsPerMs = 1'000'000;
inline constexpr TimeNs kNsPerSec = 1'000'000'000;
inline constexpr TimeNs kNsPerHour = 3'600 * kNsPerSec;

[[nodiscard]] constexpr double to_seconds(TimeNs t) noexcept {
  return static_cast<double>(t) * 1e-9;
}

[[nodiscard]] constexpr TimeNs from_seconds(double s) noexcept {
  return static_cast<TimeNs>(s * 1e9 + (s >= 0 ? 0.5 : -0.5));
}

}  // namespace lins
