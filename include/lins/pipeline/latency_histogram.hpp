// A fixed-size log-binned histogram of durations (ns) for run statistics: O(1) add, no
// allocation, bounded memory however long the daemon runs. 100 bins per decade from 10 ns to
// 100 s: a quantile is reported as its bin's geometric centre, within 1.2 % of the true value.
#pragma once

#include <array>
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace lins::pipeline {

class LatencyHistogram {
 public:
  static constexpr int kBinsPerDecade = 100;
  static constexpr int kDecades = 10;  ///< 1e1 .. 1e11 ns
  static constexpr double kMinNs = 10.0;

  void add(std::int64_t ns) noexcept {
    ++count_;
    if (ns > max_ns_) max_ns_ = ns;
    bins_[static_cast<std::size_t>(bin_of(ns))] += 1;
  }

  [[nodiscard]] std::uint64_t count() const noexcept { return count_; }
  [[nodiscard]] std::int64_t max_ns() const noexcept { return max_ns_; }

  /// The value below which a fraction `q` (0..1) of the samples fall; 0 when empty. The maximum
  /// is exact (q >= 1 returns it).
  [[nodiscard]] double quantile_ns(double q) const noexcept {
    if (count_ == 0) return 0.0;
    if (q >= 1.0) return static_cast<double>(max_ns_);
    const auto rank = static_cast<std::uint64_t>(q * static_cast<double>(count_ - 1)) + 1;
    std::uint64_t seen = 0;
    for (int b = 0; b < kBins; ++b) {
      seen += bins_[static_cast<std::size_t>(b)];
      if (seen >= rank) {
        if (b == 0) return kMinNs;
        const double centre = kMinNs * std::pow(10.0, (b - 0.5) / kBinsPerDecade);
        return std::min(centre, static_cast<double>(max_ns_));
      }
    }
    return static_cast<double>(max_ns_);
  }

  void merge(const LatencyHistogram& o) noexcept {
    for (std::size_t b = 0; b < bins_.size(); ++b) bins_[b] += o.bins_[b];
    count_ += o.count_;
    if (o.max_ns_ > max_ns_) max_ns_ = o.max_ns_;
  }

 private:
  static constexpr int kBins = kBinsPerDecade * kDecades + 1;  ///< bin 0: below kMinNs
  static int bin_of(std::int64_t ns) noexcept {
    if (static_cast<double>(ns) < kMinNs) return 0;
    const int b =
        1 + static_cast<int>(std::log10(static_cast<double>(ns) / kMinNs) * kBinsPerDecade);
    return b < kBins ? b : kBins - 1;
  }

  std::array<std::uint64_t, kBins> bins_{};
  std::uint64_t count_ = 0;
  std::int64_t max_ns_ = 0;
};

}  // namespace lins::pipeline
