// Simulator speed: 60 s of VLP-16 (strongest return) + 400 Hz IMU on one core must take less
// than 60 s. Prints the wall time, the real-time factor and the ray rate.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <ctime>

#include "tools/lins-sim/random.hpp"
#include "tools/lins-sim/sim_world.hpp"
#include "tools/lins-sim/simulator.hpp"

namespace {

using namespace lins::sim;

class CountingSink final : public SimSink {
 public:
  void on_datagram(const Datagram& d) override { bytes += d.size; }
  void on_imu(const ImuFrame& f) override { bytes += f.size; }
  std::uint64_t bytes = 0;
};

void BM_Simulate60s(benchmark::State& state) {
  const auto scene = static_cast<SceneKind>(state.range(0));
  SimSummary s;
  double wall = 0.0;
  double cpu = 0.0;
  for (auto _ : state) {
    SimOptions o;
    o.scene = scene;
    o.seconds = 60.0;
    o.seed = 1;
    CountingSink sink;
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    s = run_simulation(o, sink);
    cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    benchmark::DoNotOptimize(sink.bytes);
  }
  state.counters["sim_s_per_cpu_s"] = 60.0 / cpu;
  state.counters["rays_per_cpu_s"] = static_cast<double>(s.rays) / cpu;
  state.counters["cpu_s"] = cpu;
  state.counters["wall_s"] = wall;
  // One thread: CPU time is the single-core figure even when the machine is shared.
  std::printf(
      "sim_bench: %s 60 s of VLP-16 + 400 Hz IMU (%.1f M rays): %.2f s CPU on one core "
      "(%.1fx real time, %.2f M rays/s), %.2f s wall; target < 60 s\n",
      scene_kind_name(scene).c_str(), static_cast<double>(s.rays) * 1e-6, cpu, 60.0 / cpu,
      static_cast<double>(s.rays) / cpu * 1e-6, wall);
}
BENCHMARK(BM_Simulate60s)
    ->Arg(static_cast<int>(SceneKind::kCity))
    ->Arg(static_cast<int>(SceneKind::kPort))
    ->Arg(static_cast<int>(SceneKind::kPark))
    ->Arg(static_cast<int>(SceneKind::kForest))
    ->Arg(static_cast<int>(SceneKind::kParking))
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

void BM_RayCast(benchmark::State& state) {
  const SimWorld w = make_world(static_cast<SceneKind>(state.range(0)), 1, 30.0);
  SimRng rng(1, RngStream::kScene);
  std::vector<Eigen::Vector3d> dirs;
  for (int i = 0; i < 4096; ++i) {
    const double az = rng.uniform(0, 6.283185307179586);
    const double el = rng.uniform(-0.26, 0.26);
    dirs.emplace_back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  }
  const Eigen::Vector3d o = w.trajectory->at(15.0).p + Eigen::Vector3d(0, 0, 0.8);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(w.scene->raycast(o, dirs[i++ & 4095], 100.0));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RayCast)
    ->Arg(static_cast<int>(SceneKind::kCity))
    ->Arg(static_cast<int>(SceneKind::kPort))
    ->Arg(static_cast<int>(SceneKind::kForest));

}  // namespace

BENCHMARK_MAIN();
