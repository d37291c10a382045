#include "drivers/velodyne/vlp16_position.hpp"

#include "drivers/velodyne/vlp16_packet_layout.hpp"

namespace lins {

namespace L = vlp16_layout;

Expected<Vlp16PositionPacket, Vlp16Error> decode_vlp16_position_packet(ByteSpan packet) noexcept {
  if (packet.size() != L::kPositionPacketSize) {
    return Unexpected{Vlp16Error::kWrongSize};
  }
  Vlp16PositionPacket out;
  out.timestamp_us = load_le<std::uint32_t>(packet, L::kPositionTimestampOffset);
  if (out.timestamp_us >= L::kMicrosPerHour) {
    return Unexpected{Vlp16Error::kTimestampOutOfRange};
  }
  out.pps_raw = packet[L::kPositionPpsOffset];
  out.pps = out.pps_raw <= 3 ? static_cast<Vlp16PpsStatus>(out.pps_raw) : Vlp16PpsStatus::kInvalid;

  // The sentence runs from offset 206 to its CR / LF / NUL, at most 128 bytes.
  std::size_t n = 0;
  while (n < L::kPositionNmeaMaxLength) {
    const auto c = packet[L::kPositionNmeaOffset + n];
    if (c == 0 || c == '\r' || c == '\n') {
      break;
    }
    out.sentence[n++] = static_cast<char>(c);
  }
  out.sentence_length = static_cast<std::uint8_t>(n);
  const NmeaParseResult parsed = parse_nmea_sentence(out.sentence_text());
  out.nmea_status = parsed.status;
  out.nmea = parsed.fix;
  return out;
}

}  // namespace lins
