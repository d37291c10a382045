// Summary figures of a run: per-stage median / p99 timings, feature counts, iterations,
// degeneracy events, drop counters; written as DIR/stats.json and logged at the end.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "processing_chain.hpp"

namespace lins::app {

class RunStats {
 public:
  void add_scan(const ScanRecord& r) { scans_.push_back(r); }
  void add_output_ns(std::int64_t ns) { output_ns_.push_back(ns); }
  /// A named counter (drops, decode errors, ...), shown under "counters".
  void set_counter(const std::string& name, std::uint64_t v) { counters_[name] = v; }
  /// A counter's value (0 when it was never set).
  [[nodiscard]] std::uint64_t counter(const std::string& name) const {
    const auto it = counters_.find(name);
    return it == counters_.end() ? 0 : it->second;
  }
  void set_value(const std::string& name, double v) { values_[name] = v; }

  [[nodiscard]] std::size_t scans() const noexcept { return scans_.size(); }
  [[nodiscard]] std::string to_json() const;
  /// A few lines for the log / terminal.
  [[nodiscard]] std::string summary() const;

 private:
  std::vector<ScanRecord> scans_;
  std::vector<std::int64_t> output_ns_;
  std::map<std::string, std::uint64_t> counters_;
  std::map<std::string, double> values_;
};

}  // namespace lins::app
