// Summary figures of a run: per-stage median / p99 timings, feature counts, iterations,
// degeneracy events, drop counters; written as DIR/stats.json and logged at the end.
// Bounded: timings go into fixed histograms and sums, so adding a scan or an output sample never
// allocates and memory does not grow with the length of the run (a daemon runs for days).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>

#include "lins/pipeline/latency_histogram.hpp"
#include "processing_chain.hpp"

namespace lins::app {

class RunStats {
 public:
  /// One scan's figures (mapping time included when the scan was mapped on the same thread).
  void add_scan(const ScanRecord& r) noexcept;
  /// Mapping time of a scan refined on the mapping thread.
  void add_mapping_ns(std::int64_t ns) noexcept { timing_[kMapping].add(ns); }
  /// mapping.enabled false: stats.json then has no mapping or scan_total timings.
  void set_mapping_enabled(bool enabled) noexcept { mapping_enabled_ = enabled; }
  /// Output stage time per IMU sample (pop -> datagram handed to the socket).
  void add_output_ns(std::int64_t ns) noexcept { timing_[kOutput].add(ns); }
  /// IMU frame complete at the serial source -> pose datagram handed to the socket.
  void add_imu_to_datagram_ns(std::int64_t ns) noexcept { timing_[kImuToDatagram].add(ns); }
  /// Adds another thread's figures (timings, sums, scan count; not counters).
  void merge(const RunStats& o) noexcept;

  /// A named counter (drops, decode errors, ...), shown under "counters".
  void set_counter(const std::string& name, std::uint64_t v) { counters_[name] = v; }
  /// A counter's value (0 when it was never set).
  [[nodiscard]] std::uint64_t counter(const std::string& name) const {
    const auto it = counters_.find(name);
    return it == counters_.end() ? 0 : it->second;
  }
  void set_value(const std::string& name, double v) { values_[name] = v; }

  [[nodiscard]] std::size_t scans() const noexcept { return static_cast<std::size_t>(scans_); }
  [[nodiscard]] std::string to_json() const;
  /// A few lines for the log / terminal.
  [[nodiscard]] std::string summary() const;

 private:
  enum Stage : std::size_t {
    kExtraction,
    kPropagation,
    kUpdate,
    kDeskew,
    kComposition,
    kLio,
    kEstimatorTotal,
    kMapping,
    kScanTotal,
    kOutput,
    kImuToDatagram,
    kStages
  };
  static constexpr std::array<const char*, kStages> kStageNames = {
      "extraction", "propagation", "update",   "deskew",     "composition",          "lio",
      "estimator_total", "mapping", "scan_total", "output_per_imu_sample", "imu_to_datagram"};

  std::array<pipeline::LatencyHistogram, kStages> timing_{};
  bool mapping_enabled_ = true;
  std::uint64_t scans_ = 0;
  std::uint64_t sharp_ = 0, less_sharp_ = 0, flat_ = 0, less_flat_ = 0;
  std::uint64_t edge_matches_ = 0, plane_matches_ = 0;
  std::uint64_t iterations_ = 0, max_iterations_ = 0;
  std::uint64_t degenerate_ = 0, resets_ = 0, converged_ = 0;
  std::map<std::string, std::uint64_t> counters_;
  std::map<std::string, double> values_;
};

}  // namespace lins::app
