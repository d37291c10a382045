#include "listen_stats.hpp"

#include <algorithm>
#include <cstdio>

namespace lins::listen {

std::uint64_t SequenceTracker::record(std::uint64_t seq) noexcept {
  ++received_;
  seq &= mask_;
  if (!started_) {
    started_ = true;
    first_ = seq;
    last_ = seq;
    return 0;
  }
  const std::uint64_t step = (seq - last_) & mask_;
  // A step in the upper half of the counter range is a duplicate or a reordered datagram.
  if (step == 0 || step > mask_ / 2) {
    ++reordered_;
    return 0;
  }
  last_ = seq;
  const std::uint64_t lost = step - 1;
  if (lost > 0) {
    ++gaps_;
    missing_ += lost;
  }
  return lost;
}

double LatencyStats::quantile(double q) const {
  if (samples_.empty()) return 0.0;
  std::vector<double> s = samples_;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(s.size() - 1) + 0.5);
  std::nth_element(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(k), s.end());
  return s[k];
}

std::string LatencyStats::summary() const {
  if (samples_.empty()) return "n=0";
  const double mx = *std::max_element(samples_.begin(), samples_.end());
  char buf[160];
  std::snprintf(buf, sizeof buf, "n=%zu p50=%.3f ms p99=%.3f ms max=%.3f ms", samples_.size(),
                quantile(0.5) * 1e3, quantile(0.99) * 1e3, mx * 1e3);
  return buf;
}

}  // namespace lins::listen
