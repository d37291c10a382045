// Decode throughput of one core: packets per second for single and dual return, on a real
// capture when shared/data is present (else synthetic packets). Target >= 200,000 packets/s.
#include <benchmark/benchmark.h>

#include <vector>

#include "drivers/velodyne/vlp16_decoder.hpp"
#include "drivers/velodyne/vlp16_encoder.hpp"
#include "tests/support/shared_data.hpp"
#include "tests/velodyne/vlp16_capture_util.hpp"
#include "tests/velodyne/vlp16_test_util.hpp"

namespace {

std::vector<std::vector<std::uint8_t>> bench_packets(const char* capture, std::uint8_t mode) {
  if (const auto path = lins::test::shared_data_file(capture)) {
    auto cap = lins::test::load_velodyne_capture(*path);
    if (!cap.data.empty()) return std::move(cap.data);
  }
  std::vector<std::vector<std::uint8_t>> out;
  for (std::uint16_t k = 0; k < 64; ++k) {
    const auto a = lins::encode_vlp16_data_packet(
        lins::test::make_single_spec(static_cast<std::uint16_t>(k * 480 % 36000), 40, mode));
    out.emplace_back(a.begin(), a.end());
  }
  return out;
}

void run(benchmark::State& state, const std::vector<std::vector<std::uint8_t>>& packets) {
  const lins::Vlp16Decoder decoder(lins::Vlp16DecoderOptions{});
  lins::PacketPoints out;
  std::size_t i = 0;
  std::uint64_t points = 0;
  for (auto _ : state) {
    const auto r = decoder.decode(packets[i], out);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(out.points.data());
    points += out.count;
    i = i + 1 == packets.size() ? 0 : i + 1;
  }
  state.counters["packets_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["points_per_s"] =
      benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsRate);
}

void BM_Vlp16DecodeSingle(benchmark::State& state) {
  static const auto packets = bench_packets("velodyne/einride_vlp16_13rot_raw.bin", 0x37);
  run(state, packets);
}
BENCHMARK(BM_Vlp16DecodeSingle);

void BM_Vlp16DecodeDual(benchmark::State& state) {
  static const auto packets = bench_packets("velodyne/nebula_vlp16_dual_8rot.CONVERTED.pcap", 0x39);
  run(state, packets);
}
BENCHMARK(BM_Vlp16DecodeDual);

}  // namespace

BENCHMARK_MAIN();
