// libFuzzer target: XbusFramer on arbitrary bytes, fed in chunks whose sizes come from the input;
// every frame found must pass its own checks and MTData2 frames go through the decoder.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "drivers/xsens/mtdata2_decoder.hpp"
#include "drivers/xsens/xbus_framer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lins::xsens;
  if (size < 2) return 0;
  XbusFramerConfig cfg;
  cfg.max_payload = data[0] % 2 == 0 ? kMaxPayloadSdk : 64 + data[0];
  XbusFramer framer(cfg);
  const std::size_t chunk = 1 + data[1] % 61;
  const lins::ByteSpan all(data + 2, size - 2);
  std::uint64_t framed_bytes = 0;
  const auto on_frame = [&](const XbusFrame& f) {
    if (f.payload.size() > cfg.max_payload) std::abort();
    framed_bytes += f.payload.size();
    if (f.mid == mid::kMtData2) (void)decode_mtdata2(f.payload);
  };
  for (std::size_t at = 0; at < all.size(); at += chunk) {
    framer.push(all.subspan(at, std::min(chunk, all.size() - at)), on_frame);
  }
  framer.finish();
  framer.push({}, on_frame);
  if (framer.buffered() != 0) std::abort();  // finish() must drain everything
  if (framer.stats().bytes_in != all.size()) std::abort();
  if (framed_bytes > all.size()) std::abort();
  return 0;
}
