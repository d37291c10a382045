// RS-16 MSOP/DIFOP decode throughput on one core. Prints packets/s (the "packets_per_s" counter;
// items_per_second is the same figure). A real RS-16 sends ~750 MSOP packets/s at 600 rpm.
#include <benchmark/benchmark.h>

#include <vector>

#include "drivers/robosense/rs16_msop.hpp"
#include "drivers/robosense/rs16_encoder.hpp"
#include "tests/robosense/rs16_test_scene.hpp"

namespace {

using lins::PacketPoints;
using lins::Rs16Calibration;

constexpr lins::TimeNs kStamp = 1'547'992'044'121'900LL * lins::kNsPerUs;

// A revolution's worth of distinct packets (azimuth advancing 480 cdeg per packet).
std::vector<std::array<std::uint8_t, 1248>> make_packets() {
  std::vector<std::array<std::uint8_t, 1248>> packets;
  for (std::uint16_t i = 0; i < 75; ++i) {
    const auto az = static_cast<std::uint16_t>((i * 480) % 36000);
    packets.push_back(lins::encode_rs16_msop(lins::test::rs16_spinning_spec(
        kStamp + i * 1'332'000LL, az, 40, static_cast<std::uint16_t>(400 + 13 * i))));
  }
  return packets;
}

void run_decode(benchmark::State& state, const Rs16Calibration& cal) {
  const auto packets = make_packets();
  const lins::Rs16DecodeOptions options;
  PacketPoints out;
  std::size_t i = 0;
  std::size_t points = 0;
  for (auto _ : state) {
    const auto res = lins::decode_rs16_msop(packets[i], cal, options, out);
    benchmark::DoNotOptimize(res);
    benchmark::DoNotOptimize(out.points.data());
    points += out.count;
    i = i + 1 == packets.size() ? 0 : i + 1;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["packets_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["points_per_s"] =
      benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsRate);
}

void BM_Rs16DecodeMsopSingle(benchmark::State& state) {
  run_decode(state, Rs16Calibration{});
}

void BM_Rs16DecodeMsopDual(benchmark::State& state) {
  Rs16Calibration cal;
  cal.set_return_mode(lins::ReturnMode::kDual);
  run_decode(state, cal);
}

void BM_Rs16DecodeDifop(benchmark::State& state) {
  const auto packet = lins::encode_rs16_difop(lins::Rs16DifopSpec{});
  Rs16Calibration cal;
  for (auto _ : state) {
    const auto info = lins::decode_rs16_difop(packet);
    if (info.has_value()) {
      benchmark::DoNotOptimize(cal.apply_difop(info.value()));
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["packets_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_Rs16DecodeMsopSingle);
BENCHMARK(BM_Rs16DecodeMsopDual);
BENCHMARK(BM_Rs16DecodeDifop);

}  // namespace

BENCHMARK_MAIN();
