#include "run_stats.hpp"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <sstream>

namespace lins::app {
namespace {

struct Quantiles {
  double median_ms = 0;
  double p99_ms = 0;
  double max_ms = 0;
};

Quantiles quantiles(std::vector<std::int64_t> v) {
  Quantiles q;
  if (v.empty()) return q;
  std::sort(v.begin(), v.end());
  const auto at = [&](double f) {
    return static_cast<double>(
               v[static_cast<std::size_t>(f * static_cast<double>(v.size() - 1) + 0.5)]) *
           1e-6;
  };
  q.median_ms = at(0.5);
  q.p99_ms = at(0.99);
  q.max_ms = static_cast<double>(v.back()) * 1e-6;
  return q;
}

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

std::string RunStats::to_json() const {
  using Getter = std::function<std::int64_t(const ScanRecord&)>;
  const std::vector<std::pair<const char*, Getter>> stages = {
      {"extraction", [](const ScanRecord& r) { return r.timings.extraction_ns; }},
      {"propagation", [](const ScanRecord& r) { return r.timings.propagation_ns; }},
      {"update", [](const ScanRecord& r) { return r.timings.update_ns; }},
      {"deskew", [](const ScanRecord& r) { return r.timings.deskew_ns; }},
      {"composition", [](const ScanRecord& r) { return r.timings.composition_ns; }},
      {"lio", [](const ScanRecord& r) { return r.timings.lio_ns(); }},
      {"estimator_total", [](const ScanRecord& r) { return r.timings.total_ns; }},
      {"mapping", [](const ScanRecord& r) { return r.mapping_ns; }},
  };
  std::ostringstream os;
  os << "{\n  \"scans\": " << scans_.size() << ",\n  \"stage_timing_ms\": {\n";
  const auto emit_q = [&os](const char* name, const Quantiles& q, bool last) {
    os << "    \"" << name << "\": {\"median\": " << number(q.median_ms)
       << ", \"p99\": " << number(q.p99_ms) << ", \"max\": " << number(q.max_ms) << "}"
       << (last ? "\n" : ",\n");
  };
  for (const auto& [name, get] : stages) {
    std::vector<std::int64_t> v;
    v.reserve(scans_.size());
    for (const auto& r : scans_) v.push_back(get(r));
    emit_q(name, quantiles(std::move(v)), false);
  }
  emit_q("output_per_imu_sample", quantiles(output_ns_), true);
  std::uint64_t sharp = 0, less_sharp = 0, flat = 0, less_flat = 0, edge_m = 0, plane_m = 0;
  std::uint64_t iters = 0, max_iters = 0, degenerate = 0, resets = 0, converged = 0;
  for (const auto& r : scans_) {
    sharp += r.features.sharp;
    less_sharp += r.features.less_sharp;
    flat += r.features.flat;
    less_flat += r.features.less_flat;
    edge_m += r.features.edge_matches;
    plane_m += r.features.plane_matches;
    iters += r.iterations;
    max_iters = std::max<std::uint64_t>(max_iters, r.iterations);
    degenerate += r.degenerate ? 1 : 0;
    resets += r.reset ? 1 : 0;
    converged += r.converged ? 1 : 0;
  }
  const double n = scans_.empty() ? 1.0 : static_cast<double>(scans_.size());
  os << "  },\n  \"features_mean_per_scan\": {\"sharp\": " << number(static_cast<double>(sharp) / n)
     << ", \"less_sharp\": " << number(static_cast<double>(less_sharp) / n)
     << ", \"flat\": " << number(static_cast<double>(flat) / n)
     << ", \"less_flat\": " << number(static_cast<double>(less_flat) / n)
     << ", \"edge_matches\": " << number(static_cast<double>(edge_m) / n)
     << ", \"plane_matches\": " << number(static_cast<double>(plane_m) / n) << "},\n"
     << "  \"iterations\": {\"mean\": " << number(static_cast<double>(iters) / n)
     << ", \"max\": " << max_iters << ", \"converged_scans\": " << converged << "},\n"
     << "  \"degeneracy_events\": " << degenerate << ",\n  \"resets\": " << resets << ",\n"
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
  std::vector<std::int64_t> lio;
  std::vector<std::int64_t> map;
  for (const auto& r : scans_) {
    lio.push_back(r.timings.total_ns);
    map.push_back(r.mapping_ns);
  }
  const Quantiles ql = quantiles(lio);
  const Quantiles qm = quantiles(map);
  const Quantiles qo = quantiles(output_ns_);
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "scans %zu | estimator median %.2f ms p99 %.2f ms | mapping median %.2f ms p99 %.2f ms"
      " | output median %.1f us p99 %.1f us",
      scans_.size(), ql.median_ms, ql.p99_ms, qm.median_ms, qm.p99_ms, qo.median_ms * 1e3,
      qo.p99_ms * 1e3);
  std::string s = buf;
  for (const auto& [k, v] : counters_) {
    if (v != 0) s += "\n  " + k + ": " + std::to_string(v);
  }
  return s;
}

}  // namespace lins::app
