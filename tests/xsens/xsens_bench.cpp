// Framing + MTData2 decode throughput on one core (target >= 1,000,000 frames/s).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <vector>

#include "drivers/xsens/mtdata2_decoder.hpp"
#include "drivers/xsens/xbus_framer.hpp"
#include "drivers/xsens/xbus_writer.hpp"

namespace lins::xsens {
namespace {

// A typical IMU message at 400 Hz: counter, fine time, UTC, acc, gyro, status (float32: 71 B).
std::vector<std::uint8_t> make_stream(std::size_t messages, NumberFormat fmt) {
  std::vector<std::uint8_t> s;
  std::vector<std::uint8_t> frame(256);
  for (std::size_t i = 0; i < messages; ++i) {
    MtData2Builder b;
    (void)b.add_u16(xdi::kPacketCounter, static_cast<std::uint16_t>(i));
    (void)b.add_u32(xdi::kSampleTimeFine, static_cast<std::uint32_t>(25 * i));
    (void)b.add_utc_time(1'700'000'000'000'000'000LL + static_cast<TimeNs>(i) * 2'500'000, 0x37);
    (void)b.add_vec3(make_xdi(xdi::kAcceleration, fmt), 0.1 + 1e-4 * static_cast<double>(i % 97),
                     -0.2, 9.81);
    (void)b.add_vec3(make_xdi(xdi::kRateOfTurn, fmt), 0.01, 0.02, -0.03);
    (void)b.add_u32(xdi::kStatusWord, 3);
    const std::size_t n = b.write_frame(frame);
    s.insert(s.end(), frame.begin(), frame.begin() + static_cast<long>(n));
  }
  return s;
}

void BM_FrameAndDecode(benchmark::State& state) {
  const auto fmt = static_cast<NumberFormat>(state.range(0));
  const std::size_t kMessages = 10000;
  const auto stream = make_stream(kMessages, fmt);
  const std::size_t chunk = static_cast<std::size_t>(state.range(1));
  XbusFramer framer;
  std::uint64_t frames = 0;
  double sink = 0.0;
  for (auto _ : state) {
    for (std::size_t at = 0; at < stream.size(); at += chunk) {
      framer.push(ByteSpan(stream).subspan(at, std::min(chunk, stream.size() - at)),
                  [&](const XbusFrame& f) {
                    const auto m = decode_mtdata2(f.payload);
                    if (m.has_value()) {
                      sink += m->acceleration[2] + m->rate_of_turn[0];
                      ++frames;
                    }
                  });
    }
  }
  benchmark::DoNotOptimize(sink);
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(stream.size()));
  state.SetLabel("frame " + std::to_string(stream.size() / kMessages) + " B");
}
// Args: number format (0 float32, 1 fp12.20, 2 fp16.32, 3 float64), push chunk size in bytes.
BENCHMARK(BM_FrameAndDecode)
    ->Args({0, 64})
    ->Args({0, 4096})
    ->Args({1, 4096})
    ->Args({2, 4096})
    ->Args({3, 4096})
    ->Unit(benchmark::kMillisecond);

void BM_FrameOnly(benchmark::State& state) {
  const auto stream = make_stream(10000, NumberFormat::kFloat32);
  XbusFramer framer;
  std::uint64_t frames = 0;
  for (auto _ : state) {
    for (std::size_t at = 0; at < stream.size(); at += 4096) {
      framer.push(ByteSpan(stream).subspan(at, std::min<std::size_t>(4096, stream.size() - at)),
                  [&](const XbusFrame&) { ++frames; });
    }
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FrameOnly)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lins::xsens

BENCHMARK_MAIN();
