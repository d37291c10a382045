// Shared baselines: the clean city drive and its replay, computed once per process (and
// cached on disk across processes), plus the checks every faulted replay must pass.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "tests/reliability/reliability_support.hpp"

namespace lins::reliability {

inline const Drive& city_drive() {
  static const Drive d = simulate("city");
  return d;
}
inline const Replay& city_clean() {
  static const Replay r = replay_cached(city_drive());
  return r;
}
inline const Metrics& city_clean_metrics() {
  static const Metrics m = [] {
    auto e = evaluate(city_drive().groundtruth(), city_clean().odometry());
    return e ? *e : Metrics{};
  }();
  return m;
}

/// Every trajectory file parses, has finite values and strictly increasing stamps.
inline void expect_sane_outputs(const Replay& r) {
  for (const auto& f : {r.odometry(), r.mapped(), r.poses()}) {
    const Tum t = read_tum(f);
    EXPECT_EQ(t.bad_lines, 0U) << f;
    EXPECT_EQ(t.non_finite, 0U) << f;
    EXPECT_EQ(t.non_monotonic, 0U) << f;
  }
  const std::string stats = read_text(r.stats());
  for (const char* bad : {": nan", ": -nan", ": inf", ": -inf"}) {
    EXPECT_EQ(stats.find(bad), std::string::npos) << r.stats() << " holds" << bad;
  }
}

/// The clean baseline exists and is usable; otherwise the comparison is meaningless.
inline void require_clean_baseline() {
  ASSERT_EQ(city_clean().result.exit_code, 0) << city_clean().result.output;
  ASSERT_GT(city_clean_metrics().pairs, 10) << "clean replay does not evaluate";
}

inline std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

}  // namespace lins::reliability
