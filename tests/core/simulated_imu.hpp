// A simulated MTi for the ImuClock tests and benchmark: SampleTimeFine ticks from a device
// clock off by `ppm`, delivered with latency jitter and occasional spikes (deterministic RNG).
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "lins/common/time.hpp"

namespace lins::test {

inline constexpr TimeNs kT0 = 1'700'000'000LL * kNsPerSec;
inline constexpr TimeNs kPeriod = 2'500'000;  // 400 Hz
inline constexpr TimeNs kBaseLatency = 400'000;

/// A simulated MTi: device clock runs (1 - ppm) relative to the receive clock; each sample
/// reaches the host after 0.4 ms + exponential jitter (mean 1 ms) + 1 % spikes of 20-50 ms.
struct SimulatedImu {
  double ppm = 15.0;
  std::uint32_t stf0 = 123'456;
  std::mt19937_64 rng{42};

  struct Sample {
    std::uint32_t stf;
    TimeNs event;  ///< true time on the receive clock
    TimeNs receive;
  };
  Sample at(std::int64_t n) {
    // The device samples on its own ticks: 25 ticks per sample at 400 Hz.
    const std::int64_t ticks = n * 25;
    const TimeNs event =
        kT0 +
        static_cast<TimeNs>(std::llround(static_cast<double>(ticks) * 1e5 / (1.0 - ppm * 1e-6)));
    std::exponential_distribution<double> jitter(1.0 / 1e6);  // ns
    std::uniform_real_distribution<double> u(0.0, 1.0);
    TimeNs latency = kBaseLatency + static_cast<TimeNs>(jitter(rng));
    if (u(rng) < 0.01) latency += static_cast<TimeNs>(20e6 + 30e6 * u(rng));
    return Sample{static_cast<std::uint32_t>(stf0 + static_cast<std::uint32_t>(ticks)), event,
                  event + latency};
  }
};

}  // namespace lins::test
