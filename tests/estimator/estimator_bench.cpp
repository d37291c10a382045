// estimator_bench: feature extraction and the LIO update (propagation + iterated update +
// deskew + composition) on rendered VLP-16 10 Hz scans (~28,000 points), one core.
// Prints median / p99 per scan, then runs the Google Benchmark cases.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "lins/estimator/feature_extractor.hpp"
#include "lins/estimator/lidar_inertial_odometry.hpp"
#include "tests/estimator/lio_harness.hpp"

namespace {

using namespace lins::estimator;

const test::Sequence& sequence() {
  static const test::Sequence seq = [] {
    test::SequenceSpec spec;
    spec.duration_s = 6.0;
    spec.accel_noise = 0.02;
    spec.gyro_noise = 0.002;
    return test::make_sequence(test::courtyard_scene(), spec, test::rig_extrinsic());
  }();
  return seq;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

void print_figures() {
  const test::Sequence& seq = sequence();
  std::vector<double> extraction_ms, lio_ms, update_ms;
  double points = 0.0;
  for (int pass = 0; pass < 5; ++pass) {
    LidarInertialOdometry lio(test::to_config(seq.lidar_in_body), lins::ImuNoise{},
                              test::vlp16_geometry());
    const test::RunSummary s = test::run_lio(seq, lio);
    for (const OdometryResult& r : s.results) {
      if (r.status != OdometryStatus::kTracking) continue;
      extraction_ms.push_back(static_cast<double>(r.timings.extraction_ns) * 1e-6);
      lio_ms.push_back(static_cast<double>(r.timings.lio_ns()) * 1e-6);
      update_ms.push_back(static_cast<double>(r.timings.update_ns) * 1e-6);
    }
  }
  for (const auto& rs : seq.scans) points += static_cast<double>(rs.points.size());
  std::printf("estimator_bench: %zu scans x 5 passes, %.0f points per scan (VLP-16, 10 Hz)\n",
              seq.scans.size(), points / static_cast<double>(seq.scans.size()));
  std::printf("feature extraction per scan: median %.3f ms, p99 %.3f ms (target median <= 1 ms)\n",
              percentile(extraction_ms, 0.5), percentile(extraction_ms, 0.99));
  std::printf(
      "LIO update per scan (propagation + iterated update + deskew + composition): "
      "median %.3f ms, p99 %.3f ms (targets 2 ms / 5 ms)\n",
      percentile(lio_ms, 0.5), percentile(lio_ms, 0.99));
  std::printf("  of which iterated update: median %.3f ms\n", percentile(update_ms, 0.5));
}

void BM_FeatureExtraction(benchmark::State& state) {
  const test::Sequence& seq = sequence();
  FeatureExtractor fx(test::vlp16_geometry(), FeatureParams{}, 80000);
  FeatureSet out;
  out.reserve(fx.max_edges(), fx.max_planes());
  std::size_t k = 0;
  for (auto _ : state) {
    fx.extract(seq.scans[k].scan.points, out);
    benchmark::DoNotOptimize(out.less_flat.size());
    k = (k + 1) % seq.scans.size();
  }
}
BENCHMARK(BM_FeatureExtraction)->Unit(benchmark::kMillisecond);

void BM_LioSequence(benchmark::State& state) {
  const test::Sequence& seq = sequence();
  for (auto _ : state) {
    LidarInertialOdometry lio(test::to_config(seq.lidar_in_body), lins::ImuNoise{},
                              test::vlp16_geometry());
    const test::RunSummary s = test::run_lio(seq, lio);
    benchmark::DoNotOptimize(s.final_translation_error);
  }
  state.counters["scans"] = static_cast<double>(seq.scans.size());
}
BENCHMARK(BM_LioSequence)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

int main(int argc, char** argv) {
  print_figures();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
