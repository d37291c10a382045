// libFuzzer target over the RS-16 MSOP and DIFOP decoders. The first input byte picks the
// calibration state (nominal single / dual / last / a DIFOP built from the input itself); the
// rest is the payload. Also fuzzes a packet that passes the size and magic checks by
// overlaying the input on a valid encoded packet, so the block decoding is reached.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "drivers/robosense/rs16_msop.hpp"
#include "drivers/robosense/rs16_encoder.hpp"

namespace {

void check_points(const lins::PacketPoints& out) {
  if (out.count > lins::PacketPoints::kCapacity) {
    std::abort();
  }
  for (std::size_t i = 0; i < out.count; ++i) {
    const auto& p = out.points[i];
    if (p.azimuth_cdeg >= 36000 || p.ring >= 16 || !(p.range > 0.F) || p.return_flags == 0) {
      std::abort();
    }
  }
  if (out.count + out.filtered_points > lins::PacketPoints::kCapacity) {
    std::abort();
  }
}

lins::Rs16Calibration pick_calibration(std::uint8_t selector, lins::ByteSpan rest) {
  lins::Rs16Calibration cal;
  switch (selector % 4) {
    case 1:
      cal.set_return_mode(lins::ReturnMode::kDual);
      break;
    case 2:
      cal.set_return_mode(lins::ReturnMode::kLast);
      (void)cal.set_distance_resolution(0.01);
      break;
    case 3: {
      auto difop = lins::encode_rs16_difop(lins::Rs16DifopSpec{});
      // Overlay the input from the rpm field on, so angle tables and modes vary.
      std::copy_n(rest.begin(), std::min(rest.size(), difop.size() - 8), difop.begin() + 8);
      const auto info = lins::decode_rs16_difop(difop);
      if (info.has_value()) {
        (void)cal.apply_difop(info.value());
      }
      break;
    }
    default:
      break;
  }
  return cal;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) {
    return 0;
  }
  const lins::ByteSpan rest(data + 1, size - 1);
  const lins::Rs16Calibration cal = pick_calibration(data[0], rest);
  lins::Rs16DecodeOptions opt;
  opt.timing = (data[0] & 0x10U) != 0 ? lins::Rs16Timing::kLegacy : lins::Rs16Timing::kStandard;
  static lins::PacketPoints out;

  // Raw input on both decoders (size/magic rejections mostly).
  if (lins::decode_rs16_msop(rest, cal, opt, out).has_value()) {
    check_points(out);
  }
  (void)lins::decode_rs16_difop(rest);

  // Input overlaid on a valid MSOP after the magic (selector bit 5) or after the timestamp, so
  // both the timestamp checks and the block decoding are reached.
  auto msop = lins::encode_rs16_msop(lins::Rs16MsopSpec{});
  const std::size_t from = (data[0] & 0x20U) != 0 ? 8 : lins::rs16::kMsopTimestamp + 10;
  std::copy_n(rest.begin(), std::min(rest.size(), msop.size() - from),
              msop.begin() + static_cast<std::ptrdiff_t>(from));
  if (lins::decode_rs16_msop(msop, cal, opt, out).has_value()) {
    check_points(out);
  }
  return 0;
}
