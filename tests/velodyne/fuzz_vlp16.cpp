// libFuzzer target over the VLP-16 data and position packet decoders (and the NMEA parser):
// any input must yield a value or an error, never a crash, and respect the output capacity.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "drivers/velodyne/nmea.hpp"
#include "drivers/velodyne/vlp16_decoder.hpp"
#include "drivers/velodyne/vlp16_position.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const lins::Vlp16Decoder decoder(lins::Vlp16DecoderOptions{});
  static const lins::Vlp16Decoder hires([] {
    lins::Vlp16DecoderOptions o;
    o.model = lins::LidarModel::kVlp16HiRes;
    o.min_range_m = 0.F;
    o.max_range_m = 1000.F;
    return o;
  }());
  static lins::PacketPoints out;
  const lins::ByteSpan bytes(data, size);
  // As given (mostly wrong sizes), then padded / cut to the exact packet sizes.
  static std::uint8_t packet[1206];
  for (std::size_t i = 0; i < sizeof packet; ++i) packet[i] = size > 0 ? data[i % size] : 0;
  for (const auto* d : {&decoder, &hires}) {
    for (const lins::ByteSpan in : {bytes, lins::ByteSpan(packet, 1206)}) {
      const auto r = d->decode(in, out);
      if (r && (out.count > lins::PacketPoints::kCapacity || out.bad_blocks > 11)) std::abort();
      for (std::size_t i = 0; r && i < out.count; ++i) {
        if (out.points[i].azimuth_cdeg >= 36000 || out.points[i].ring >= 16) std::abort();
      }
    }
  }
  const auto pos = lins::decode_vlp16_position_packet(bytes);
  const auto pos512 = lins::decode_vlp16_position_packet(lins::ByteSpan(packet, 512));
  if (pos512 && pos512->sentence_length > lins::Vlp16PositionPacket::kMaxSentence) std::abort();
  (void)pos;
  (void)lins::parse_nmea_sentence(
      std::string_view(reinterpret_cast<const char*>(data), size));  // NOLINT
  return 0;
}
