// Mapping per-scan time on a synthetic yard: prints median and p99 of MapRefiner::process.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "lins/mapping/map_refiner.hpp"
#include "tests/mapping/synthetic_scene.hpp"

namespace {

void BM_MapRefinerProcess(benchmark::State& state) {
  using namespace lins::mapping;
  const auto scene = test::make_scene(false, 9);
  MapRefiner refiner(MapRefinerParams{});
  std::vector<Eigen::Vector3f> edges, planes;
  std::vector<double> times_ms;
  int k = 0;
  for (auto _ : state) {
    state.PauseTiming();
    Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
    truth.translation() = Eigen::Vector3d(-15.0 + 0.2 * (k % 100), 0.0, 1.0);
    test::observe(scene, truth, 30.F, 0.01F, static_cast<unsigned>(k), edges, planes);
    // A typical LOAM feature budget: ~200 edges and ~1500 planar points per scan.
    if (edges.size() > 200) edges.resize(200);
    if (planes.size() > 1500) planes.resize(1500);
    MappingInput in{k * 100'000'000LL, truth, edges, planes};
    state.ResumeTiming();
    const MappingOutput out = refiner.process(in);
    benchmark::DoNotOptimize(out);
    times_ms.push_back(static_cast<double>(out.process_ns) * 1e-6);
    ++k;
  }
  std::sort(times_ms.begin(), times_ms.end());
  if (!times_ms.empty()) {
    state.counters["median_ms"] = times_ms[times_ms.size() / 2];
    state.counters["p99_ms"] = times_ms[std::min(times_ms.size() - 1, times_ms.size() * 99 / 100)];
  }
}
BENCHMARK(BM_MapRefinerProcess)->Iterations(300)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
