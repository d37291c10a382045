// Counters of a pose-stream listener: sequence gaps and latency percentiles.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lins::listen {

/// Tracks a wrapping sequence counter of `bits` bits (32 for linsd, 8 for MAVLink).
class SequenceTracker {
 public:
  explicit SequenceTracker(int bits) : mask_(bits >= 64 ? ~0ULL : (1ULL << bits) - 1) {}
  /// Records a sequence number; returns how many were missing before it.
  std::uint64_t record(std::uint64_t seq) noexcept;
  [[nodiscard]] std::uint64_t received() const noexcept { return received_; }
  [[nodiscard]] std::uint64_t missing() const noexcept { return missing_; }
  [[nodiscard]] std::uint64_t gaps() const noexcept { return gaps_; }
  [[nodiscard]] std::uint64_t duplicates_or_reordered() const noexcept { return reordered_; }
  /// The first and the newest in-order sequence number (0 before the first).
  [[nodiscard]] std::uint64_t first() const noexcept { return first_; }
  [[nodiscard]] std::uint64_t last() const noexcept { return last_; }

 private:
  std::uint64_t mask_;
  bool started_ = false;
  std::uint64_t first_ = 0;
  std::uint64_t last_ = 0;
  std::uint64_t received_ = 0;
  std::uint64_t missing_ = 0;
  std::uint64_t gaps_ = 0;
  std::uint64_t reordered_ = 0;
};

class LatencyStats {
 public:
  void add(double seconds) { samples_.push_back(seconds); }
  [[nodiscard]] std::size_t count() const noexcept { return samples_.size(); }
  /// "n=.. p50=.. ms p99=.. ms max=.. ms" over the samples so far (empty samples: "n=0").
  [[nodiscard]] std::string summary() const;
  /// The q-quantile (0..1) in seconds; 0 when empty.
  [[nodiscard]] double quantile(double q) const;

 private:
  std::vector<double> samples_;
};

}  // namespace lins::listen
