// libFuzzer target: arbitrary bytes as a pcap file through PcapSource, and as a captured
// frame of every link type through the frame parser. Must never crash or read out of bounds.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "lins/io/log.hpp"
#include "lins/io/pcap_source.hpp"
#include "src/io/udp_frame.hpp"

namespace {

const std::string& scratch_file() {
  // /dev/shm when present: the file is rewritten for every input.
  static const std::string dir = ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  static const std::string path = dir + "/lins_fuzz_pcap_" + std::to_string(::getpid()) + ".pcap";
  return path;
}

void fuzz_frames(const std::uint8_t* data, std::size_t size) {
  using lins::io::LinkLayer;
  const lins::ByteSpan frame(data, size);
  for (const auto link :
       {LinkLayer::kEthernet, LinkLayer::kLinuxSll, LinkLayer::kLinuxSll2, LinkLayer::kRawIpv4}) {
    lins::io::UdpDatagram d;
    if (lins::io::parse_udp_frame(link, frame, d) == lins::io::FrameResult::kUdp) {
      // The payload must lie inside the frame.
      if (d.payload.data() < data || d.payload.data() + d.payload.size() > data + size)
        __builtin_trap();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = [] {
    lins::io::io_logger().set_level(spdlog::level::off);
    return true;
  }();
  (void)quiet;
  fuzz_frames(data, size);
  std::FILE* f = std::fopen(scratch_file().c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    lins::io::PcapSource src(scratch_file());
    lins::io::SourceRecord rec;
    std::size_t sum = 0;
    for (int i = 0;
         i < 100000 && src.read(rec, std::chrono::milliseconds(0)) == lins::io::ReadStatus::kOk;
         ++i) {
      for (const auto b : rec.data) sum += b;  // touch every delivered byte
    }
    volatile std::size_t sink = sum;
    (void)sink;
  } catch (const std::runtime_error&) {
    // not a pcap / unsupported link type: expected for most inputs
  }
  return 0;
}
