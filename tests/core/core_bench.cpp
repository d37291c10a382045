// core_bench: scan assembly throughput (packets/s, the figure asked for), plus the clocks'
// cost and the ImuClock's mapping error on the simulated MTi (max and p99, in us).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "lins/core/imu_clock.hpp"
#include "lins/core/lidar_clock.hpp"
#include "lins/core/scan_assembler.hpp"
#include "tests/core/simulated_imu.hpp"
#include "tests/core/synthetic_packets.hpp"

namespace {

void BM_ScanAssembly(benchmark::State& state) {
  lins::test::SyntheticLidar lidar;
  lidar.rpm = static_cast<double>(state.range(0));
  lidar.dual = state.range(1) != 0;
  lins::LidarConfig config;
  lins::LidarGeometry geometry;
  lins::ScanAssembler assembler(config, geometry);
  // Pre-built packets (one revolution and a bit), replayed with advancing times.
  constexpr int kPackets = 256;
  std::vector<lins::PacketPoints> packets(kPackets);
  for (int i = 0; i < kPackets; ++i) lidar.fill(i, packets[static_cast<std::size_t>(i)]);
  const lins::TimeNs span = lidar.packet_time(kPackets) - lidar.packet_time(0);
  std::int64_t i = 0;
  std::uint64_t scans = 0;
  for (auto _ : state) {
    const auto k = static_cast<std::size_t>(i % kPackets);
    const lins::TimeNs t = lidar.packet_time(static_cast<std::int64_t>(k)) + (i / kPackets) * span;
    for (auto s = assembler.process(packets[k], t); s; s = assembler.poll()) {
      ++scans;
      assembler.release(s->pool_index);
    }
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["packets_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["points_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * packets[0].count, benchmark::Counter::kIsRate);
  state.counters["scans"] = static_cast<double>(scans);
}
BENCHMARK(BM_ScanAssembly)->Args({600, 0})->Args({1200, 0})->Args({600, 1});

void BM_LidarClockResolve(benchmark::State& state) {
  lins::LidarClock clock;
  lins::LidarStamp stamp;
  lins::TimeNs t = 1'700'002'800LL * lins::kNsPerSec;
  for (auto _ : state) {
    stamp.us_past_hour = static_cast<std::uint32_t>((t % lins::kNsPerHour) / 1000);
    benchmark::DoNotOptimize(clock.resolve(stamp, t + 500'000));
    t += 1'327'104;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LidarClockResolve);

/// ImuClock on 60 s of the simulated MTi (+15 ppm, 0.4 ms + exp(1 ms) latency, 1 % spikes).
void BM_ImuClockMappingError(benchmark::State& state) {
  std::vector<lins::TimeNs> errors;
  for (auto _ : state) {
    lins::test::SimulatedImu sim;
    lins::ImuClock clock;
    errors.clear();
    for (std::int64_t n = 0; n < 24'000; ++n) {
      const auto s = sim.at(n);
      const auto r = clock.resolve(lins::ImuTimeFields{std::nullopt, 0, s.stf}, s.receive);
      if (n >= 800) {  // after 2 s
        const lins::TimeNs e = r->time - (s.event + lins::test::kBaseLatency);
        errors.push_back(e < 0 ? -e : e);
      }
    }
  }
  std::sort(errors.begin(), errors.end());
  state.SetItemsProcessed(state.iterations() * 24'000);
  state.counters["err_max_us"] = static_cast<double>(errors.back()) * 1e-3;
  state.counters["err_p99_us"] = static_cast<double>(errors[errors.size() * 99 / 100]) * 1e-3;
  state.counters["err_median_us"] = static_cast<double>(errors[errors.size() / 2]) * 1e-3;
}
BENCHMARK(BM_ImuClockMappingError)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
