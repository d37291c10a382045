// Lidar / IMU consistency over recent scans (issue 7: a wrong extrinsic makes the lidar solution
// disagree with the IMU prediction every scan, which the update then silently averages). Each
// scan contributes the NIS of its update and its degrees of freedom (RobocentricIeskf::update);
// the test statistic is the windowed sum of NIS over the windowed sum of degrees of freedom,
// i.e. the mean NIS per degree of freedom (1 for a consistent filter). Storage fixed at
// construction.
#pragma once

#include <cstdint>
#include <vector>

namespace lins::estimator {

class ConsistencyMonitor {
 public:
  ConsistencyMonitor(std::uint32_t window, double max_mean_nis);

  /// Adds one scan's NIS with `dof` degrees of freedom (0: the scan carries no test, e.g. no
  /// lidar update). Returns true when this scan carries a test, the window is full and its mean
  /// NIS per degree of freedom exceeds the limit.
  bool add(double nis, std::uint32_t dof);
  /// Forgets the history after a filter reset, and lets the next `window` scans settle (they
  /// are neither tested nor kept): the re-initialised covariance makes their NIS meaningless.
  void clear();

  /// Whether the latest add() was tested over a full window and passed.
  [[nodiscard]] bool passed() const noexcept { return passed_; }

  /// Mean NIS per degree of freedom over the window (0 while empty).
  [[nodiscard]] double mean() const noexcept;

 private:
  struct Entry {
    double nis = 0.0;
    std::uint32_t dof = 0;
  };
  std::vector<Entry> ring_;
  std::size_t next_ = 0;
  std::size_t count_ = 0;
  double sum_nis_ = 0.0;
  std::uint64_t sum_dof_ = 0;
  std::size_t settle_ = 0;  ///< scans still to skip after a reset
  bool passed_ = false;
  double max_mean_nis_;
};

}  // namespace lins::estimator
