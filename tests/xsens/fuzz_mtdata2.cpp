// libFuzzer target: decode_mtdata2 on arbitrary payloads in every output frame.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "drivers/xsens/mtdata2_decoder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lins::xsens;
  for (CoordinateFrame f : {CoordinateFrame::kEnu, CoordinateFrame::kNed, CoordinateFrame::kNwu}) {
    const auto r = decode_mtdata2(lins::ByteSpan(data, size), MtData2DecodeOptions{f});
    if (r.has_value()) {
      const auto& m = *r;
      if (m.unknown_packets + m.size_mismatch_packets + m.bad_frame_packets > m.packets)
        std::abort();
      if (static_cast<std::size_t>(m.packets) * 3 > size) std::abort();
    }
  }
  return 0;
}
