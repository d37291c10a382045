#include "run_stats.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace lins::app {
namespace {

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

double ms(const pipeline::LatencyHistogram& h, double q) { return h.quantile_ns(q) * 1e-6; }

}  // namespace

void RunStats::add_scan(const ScanRecord& r) noexcept {
  const auto& t = r.timings;
  timing_[kExtraction].add(t.extraction_ns);
  timing_[kPropagation].add(t.propagation_ns);
  timing_[kUpdate].add(t.update_ns);
  timing_[kDeskew].add(t.deskew_ns);
  timing_[kComposition].add(t.composition_ns);
  timing_[kLio].add(t.lio_ns());
  timing_[kEstimatorTotal].add(t.total_ns);
  if (r.mapping_ns > 0) {
    timing_[kMapping].add(r.mapping_ns);
    timing_[kScanTotal].add(t.total_ns + r.mapping_ns);
  }
  ++scans_;
  sharp_ += r.features.sharp;
  less_sharp_ += r.features.less_sharp;
  flat_ += r.features.flat;
  less_flat_ += r.features.less_flat;
  edge_matches_ += r.features.edge_matches;
  plane_matches_ += r.features.plane_matches;
  iterations_ += r.iterations;
  max_iterations_ = std::max<std::uint64_t>(max_iterations_, r.iterations);
  degenerate_ += r.degenerate ? 1 : 0;
  resets_ += r.reset ? 1 : 0;
  converged_ += r.converged ? 1 : 0;
}

void RunStats::merge(const RunStats& o) noexcept {
  for (std::size_t i = 0; i < kStages; ++i) timing_[i].merge(o.timing_[i]);
  scans_ += o.scans_;
  sharp_ += o.sharp_;
  less_sharp_ += o.less_sharp_;
  flat_ += o.flat_;
  less_flat_ += o.less_flat_;
  edge_matches_ += o.edge_matches_;
  plane_matches_ += o.plane_matches_;
  iterations_ += o.iterations_;
  max_iterations_ = std::max(max_iterations_, o.max_iterations_);
  degenerate_ += o.degenerate_;
  resets_ += o.resets_;
  converged_ += o.converged_;
}

std::string RunStats::to_json() const {
  std::ostringstream os;
  os << "{\n  \"scans\": " << scans_ << ",\n  \"stage_timing_ms\": {\n";
  bool first_stage = true;
  for (std::size_t i = 0; i < kStages; ++i) {
    if (!mapping_enabled_ && (i == kMapping || i == kScanTotal)) continue;
    const auto& h = timing_[i];
    os << (first_stage ? "" : ",\n") << "    \"" << kStageNames[i] << "\": {\"median\": "
       << number(ms(h, 0.5)) << ", \"p99\": " << number(ms(h, 0.99)) << ", \"max\": "
       << number(ms(h, 1.0)) << ", \"count\": " << h.count() << "}";
    first_stage = false;
  }
  os << "\n";
  const double n = scans_ == 0 ? 1.0 : static_cast<double>(scans_);
  const auto mean = [n](std::uint64_t v) { return number(static_cast<double>(v) / n); };
  os << "  },\n  \"features_mean_per_scan\": {\"sharp\": " << mean(sharp_)
     << ", \"less_sharp\": " << mean(less_sharp_) << ", \"flat\": " << mean(flat_)
     << ", \"less_flat\": " << mean(less_flat_) << ", \"edge_matches\": " << mean(edge_matches_)
     << ", \"plane_matches\": " << mean(plane_matches_) << "},\n"
     << "  \"iterations\": {\"mean\": " << mean(iterations_) << ", \"max\": " << max_iterations_
     << ", \"converged_scans\": " << converged_ << "},\n"
     << "  \"degeneracy_events\": " << degenerate_ << ",\n  \"resets\": " << resets_ << ",\n"
     << "  \"counters\": {";
  bool first = true;
  for (const auto& [k, v] : counters_) {
    os << (first ? "\n" : ",\n") << "    \"" << k << "\": " << v;
    first = false;
  }
  os << "\n  },\n  \"values\": {";
  first = true;
  for (const auto& [k, v] : values_) {
    os << (first ? "\n" : ",\n") << "    \"" << k << "\": " << number(v);
    first = false;
  }
  os << "\n  }\n}\n";
  return os.str();
}

std::string RunStats::summary() const {
  const auto& est = timing_[kEstimatorTotal];
  const auto& map = timing_[kMapping];
  const auto& out = timing_[kOutput];
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "scans %llu | estimator median %.2f ms p99 %.2f ms | mapping median %.2f ms p99 "
                "%.2f ms | output median %.1f us p99 %.1f us",
                static_cast<unsigned long long>(scans_), ms(est, 0.5), ms(est, 0.99),
                ms(map, 0.5), ms(map, 0.99), ms(out, 0.5) * 1e3, ms(out, 0.99) * 1e3);
  std::string s = buf;
  const auto& lat = timing_[kImuToDatagram];
  if (lat.count() > 0) {
    std::snprintf(buf, sizeof buf, " | IMU frame -> datagram p50 %.1f us p99 %.1f us",
                  ms(lat, 0.5) * 1e3, ms(lat, 0.99) * 1e3);
    s += buf;
  }
  for (const auto& [k, v] : counters_) {
    if (v != 0) s += "\n  " + k + ": " + std::to_string(v);
  }
  return s;
}

}  // namespace lins::app
