#include "lins/estimator/consistency_monitor.hpp"

#include <algorithm>
#include <cmath>

namespace lins::estimator {

ConsistencyMonitor::ConsistencyMonitor(std::uint32_t window, double max_mean_nis)
    : ring_(std::max<std::uint32_t>(window, 1U)), max_mean_nis_(max_mean_nis) {}

bool ConsistencyMonitor::add(double nis, std::uint32_t dof) {
  passed_ = false;
  if (settle_ > 0) {
    --settle_;
    return false;
  }
  if (!std::isfinite(nis) || nis < 0.0) {  // no test from this scan
    nis = 0.0;
    dof = 0;
  }
  ring_[next_] = Entry{nis, dof};
  next_ = (next_ + 1) % ring_.size();
  count_ = std::min(count_ + 1, ring_.size());
  // Summed afresh (the window is short): no drift of a running sum.
  sum_nis_ = 0.0;
  sum_dof_ = 0;
  for (std::size_t i = 0; i < count_; ++i) {
    sum_nis_ += ring_[i].nis;
    sum_dof_ += ring_[i].dof;
  }
  // A scan that carries no test is never flagged itself; it only leaves the window shorter.
  const bool tested = dof > 0 && count_ == ring_.size();
  passed_ = tested && mean() <= max_mean_nis_;
  return tested && !passed_;
}

void ConsistencyMonitor::clear() {
  std::fill(ring_.begin(), ring_.end(), Entry{});
  next_ = 0;
  count_ = 0;
  sum_nis_ = 0.0;
  sum_dof_ = 0;
  settle_ = ring_.size();
  passed_ = false;
}

double ConsistencyMonitor::mean() const noexcept {
  return sum_dof_ > 0 ? sum_nis_ / static_cast<double>(sum_dof_) : 0.0;
}

}  // namespace lins::estimator
