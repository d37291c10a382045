// Throughput of the replay sources and the frame parser (prints packets/s and bytes/s).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "lins/io/pcap_source.hpp"
#include "lins/io/pcap_writer.hpp"
#include "lins/io/xlog.hpp"
#include "src/io/udp_frame.hpp"
#include "tests/support/shared_data.hpp"

namespace {

using namespace std::chrono_literals;
using lins::io::ReadStatus;

void BM_PcapSourceRealCapture(benchmark::State& state) {
  const auto path = lins::test::shared_data_file("velodyne/veloview_vlp16_1200rpm_51rot.pcap");
  if (!path) {
    state.SkipWithError("shared capture absent");
    return;
  }
  std::uint64_t packets = 0, bytes = 0;
  for (auto _ : state) {
    lins::io::PcapSource src(*path, lins::io::PcapFilter{{2368, 8308}, std::nullopt});
    lins::io::SourceRecord rec;
    while (src.read(rec, 0ms) == ReadStatus::kOk) benchmark::DoNotOptimize(rec.data.data());
    packets += src.stats().records;
    bytes += src.stats().bytes;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(packets));
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}
BENCHMARK(BM_PcapSourceRealCapture)->Unit(benchmark::kMillisecond);

void BM_ParseUdpFrame(benchmark::State& state) {
  std::vector<std::uint8_t> frame(14 + 20 + 8 + 1206, 0);
  frame[12] = 0x08;
  frame[14] = 0x45;
  lins::store_be<std::uint16_t>(frame, 16, 20 + 8 + 1206);
  frame[14 + 9] = 17;
  lins::store_be<std::uint16_t>(frame, 14 + 20 + 2, 2368);
  lins::store_be<std::uint16_t>(frame, 14 + 20 + 4, 8 + 1206);
  lins::io::UdpDatagram d;
  for (auto _ : state) {
    benchmark::DoNotOptimize(lins::io::parse_udp_frame(lins::io::LinkLayer::kEthernet, frame, d));
    benchmark::DoNotOptimize(d.payload.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_ParseUdpFrame);

void BM_XlogSource(benchmark::State& state) {
  const auto path = std::filesystem::temp_directory_path() / "lins_io_bench.xlog";
  {
    lins::io::XlogWriter w(path);
    std::vector<std::uint8_t> chunk(256, 0xAB);
    for (int i = 0; i < 20000; ++i) w.write(i, chunk);
  }
  std::uint64_t records = 0, bytes = 0;
  for (auto _ : state) {
    lins::io::XlogSource src(path);
    lins::io::SourceRecord rec;
    while (src.read(rec, 0ms) == ReadStatus::kOk) benchmark::DoNotOptimize(rec.data.data());
    records += src.stats().records;
    bytes += src.stats().bytes;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(records));
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
  std::filesystem::remove(path);
}
BENCHMARK(BM_XlogSource)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
