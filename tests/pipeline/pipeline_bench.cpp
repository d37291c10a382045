// pipeline_bench: SPSC ring throughput (one thread and two threads) and the output-stage
// latency from an IMU sample entering the output stage to its datagram handed to the socket.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <thread>
#include <vector>

#include "lins/common/steady_clock.hpp"
#include "lins/pipeline/spsc_ring.hpp"

namespace lins::pipeline {
namespace {

struct Element {
  std::uint64_t seq = 0;
  std::array<std::uint64_t, 3> pad{};
};

void BM_RingPushPopSameThread(benchmark::State& state) {
  SpscRing<Element> ring(1024);
  Element e;
  Element out;
  for (auto _ : state) {
    e.seq++;
    benchmark::DoNotOptimize(ring.try_push(e));
    benchmark::DoNotOptimize(ring.try_pop(out));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RingPushPopSameThread);

// Producer on the benchmark thread, consumer on a second thread; items/s is the throughput.
void BM_RingTwoThreads(benchmark::State& state) {
  const auto policy = static_cast<OverflowPolicy>(state.range(0));
  SpscRing<Element> ring(1024, policy);
  std::atomic<bool> stop{false};
  std::uint64_t consumed = 0;
  std::thread consumer([&] {
    Element out;
    while (!stop.load(std::memory_order_acquire)) {
      while (ring.try_pop(out)) ++consumed;
    }
    while (ring.try_pop(out)) ++consumed;
  });
  Element e;
  std::uint64_t pushed = 0;
  for (auto _ : state) {
    e.seq++;
    if (policy == OverflowPolicy::kBlock) {
      ring.push(e);
    } else {
      while (!ring.try_push(e)) {
      }
    }
    ++pushed;
  }
  stop.store(true, std::memory_order_release);
  consumer.join();
  state.SetItemsProcessed(static_cast<std::int64_t>(pushed));
  state.counters["dropped"] = static_cast<double>(ring.stats().dropped());
}
BENCHMARK(BM_RingTwoThreads)
    ->Arg(static_cast<int>(OverflowPolicy::kDropNewest))
    ->Arg(static_cast<int>(OverflowPolicy::kDropOldest))
    ->Arg(static_cast<int>(OverflowPolicy::kBlock))
    ->UseRealTime();

}  // namespace
}  // namespace lins::pipeline

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "src/app/processing_chain.hpp"

namespace lins::app {
namespace {

// Latency from an IMU sample entering the output stage (predictor + publisher) to its datagram
// handed to the socket (sendto returned), with a 10 Hz estimate re-propagated over the ring.
void BM_OutputStageImuToDatagram(benchmark::State& state) {
  const int rx = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(rx, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  ::getsockname(rx, reinterpret_cast<sockaddr*>(&a), &len);
  pipeline::StreamConfig pc;
  pc.destination = "127.0.0.1:" + std::to_string(ntohs(a.sin_port));
  pc.format = state.range(0) == 0 ? pipeline::PoseFormat::kLinsd : pipeline::PoseFormat::kMavlink;
  pipeline::PosePublisher publisher(pc);
  OutputStage output(&publisher, nullptr);
  std::vector<std::int64_t> lat;
  lat.reserve(1 << 20);
  ImuSample s;
  s.accel = {0.0, 0.0, 9.81};
  s.time = 1'700'000'000LL * kNsPerSec;
  std::array<std::uint8_t, 512> sink{};
  std::uint64_t n = 0;
  for (auto _ : state) {
    s.time += 2'500'000;
    if (++n % 40 == 0) {
      EstimateUpdate u;
      u.time = s.time - 50'000'000;  // one scan late
      u.state.time = u.time;
      output.process_estimate(u);
    }
    const std::int64_t t0 = steady_ns();
    benchmark::DoNotOptimize(output.process_imu(s, t0));
    lat.push_back(steady_ns() - t0);
    if (n % 64 == 0) {
      state.PauseTiming();
      while (::recv(rx, sink.data(), sink.size(), 0) > 0) {
      }
      state.ResumeTiming();
    }
  }
  ::close(rx);
  std::sort(lat.begin(), lat.end());
  const auto q = [&](double f) {
    return lat.empty()
               ? 0.0
               : static_cast<double>(
                     lat[static_cast<std::size_t>(f * static_cast<double>(lat.size() - 1))]) *
                     1e-3;
  };
  state.counters["p50_us"] = q(0.5);
  state.counters["p99_us"] = q(0.99);
  state.counters["send_errors"] =
      static_cast<double>(publisher.stats().send_errors + publisher.stats().would_block);
  std::printf("output stage IMU->datagram (%s): p50 %.2f us, p99 %.2f us over %zu samples\n",
              state.range(0) == 0 ? "linsd" : "mavlink", q(0.5), q(0.99), lat.size());
}
BENCHMARK(BM_OutputStageImuToDatagram)->Arg(0)->Arg(1)->Iterations(200'000);

}  // namespace
}  // namespace lins::app

BENCHMARK_MAIN();
