// Deterministic random numbers for the simulator: a seeded std::mt19937_64 (its output sequence
// is fixed by the C++ standard) with our own uniform and Box-Muller normal transforms, so the same
// seed gives bit-identical files on every platform (std::normal_distribution is
// implementation-defined). Each subsystem draws from its own stream so that, for example, fault
// injection never changes the lidar noise.
#pragma once

#include <cstdint>
#include <random>

namespace lins::sim {

/// Independent streams derived from one seed.
enum class RngStream : std::uint64_t {
  kScene = 1,
  kRoute = 2,
  kLidarNoise = 3,
  kImuNoise = 4,
  kFaults = 5,
  kTiming = 6,
  kBody = 7,
};

class SimRng {
 public:
  SimRng(std::uint64_t seed, RngStream stream);

  /// Uniform in [0, 1) with 53 random bits.
  double uniform() noexcept;
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }
  /// Standard normal by the Box-Muller transform (pairs; the second value is cached).
  double normal() noexcept;
  /// True with probability p.
  bool bernoulli(double p) noexcept { return uniform() < p; }
  /// Uniform integer in [0, n), n > 0.
  std::uint64_t below(std::uint64_t n) noexcept;

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

/// SplitMix64 finaliser: decorrelates (seed, stream) pairs.
[[nodiscard]] std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream) noexcept;

}  // namespace lins::sim
