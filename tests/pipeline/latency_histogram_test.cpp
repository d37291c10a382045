#include "lins/pipeline/latency_histogram.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "lins/pipeline/realtime.hpp"

namespace lins::pipeline {
namespace {

TEST(LatencyHistogram, QuantilesWithinTheBinResolution) {
  std::mt19937_64 rng(7);
  std::lognormal_distribution<double> d(10.0, 1.5);  // ~22 us median, long tail
  LatencyHistogram h;
  std::vector<std::int64_t> v;
  for (int i = 0; i < 20000; ++i) {
    const auto ns = static_cast<std::int64_t>(d(rng)) + 1;
    v.push_back(ns);
    h.add(ns);
  }
  std::sort(v.begin(), v.end());
  for (const double q : {0.01, 0.5, 0.9, 0.99, 0.999}) {
    const double exact = static_cast<double>(v[static_cast<std::size_t>(q * (v.size() - 1))]);
    EXPECT_NEAR(h.quantile_ns(q) / exact, 1.0, 0.013) << "q " << q;
  }
  EXPECT_EQ(h.quantile_ns(1.0), static_cast<double>(v.back()));
  EXPECT_EQ(h.count(), v.size());
}

TEST(LatencyHistogram, EmptyTinyHugeAndMerge) {
  LatencyHistogram a;
  EXPECT_EQ(a.quantile_ns(0.5), 0.0);
  a.add(0);
  a.add(-5);  // clock oddity: counted in the lowest bin, never out of bounds
  EXPECT_EQ(a.count(), 2U);
  LatencyHistogram b;
  b.add(1'000'000'000'000'000);  // beyond 100 s: the top bin
  a.merge(b);
  EXPECT_EQ(a.count(), 3U);
  EXPECT_EQ(a.max_ns(), 1'000'000'000'000'000);
  EXPECT_LE(a.quantile_ns(0.5), LatencyHistogram::kMinNs);
}

TEST(Realtime, CommandLineWinsOnlyWhereGiven) {
  RealtimeConfig file;
  file.estimator = {1, 60};
  file.output = {0, 70};
  RealtimeConfig cli;
  parse_thread_settings("output=1:80,mapping=1", cli);
  const RealtimeConfig m = merge_realtime(file, cli);
  EXPECT_EQ(m.estimator, (ThreadRealtime{1, 60}));  // from the file
  EXPECT_EQ(m.output, (ThreadRealtime{1, 80}));     // the command line wins
  EXPECT_EQ(m.mapping, (ThreadRealtime{1, 0}));
  EXPECT_EQ(m.lidar_rx, ThreadRealtime{});
  EXPECT_FALSE(m.mlockall);
  cli.mlockall = true;
  EXPECT_TRUE(merge_realtime(file, cli).mlockall);
}

}  // namespace
}  // namespace lins::pipeline
