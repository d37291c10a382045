#include "drivers/velodyne/vlp16_encoder.hpp"

#include <algorithm>

#include "lins/common/bytes.hpp"

namespace lins {

namespace L = vlp16_layout;

std::array<std::uint8_t, 1206> encode_vlp16_data_packet(const Vlp16PacketSpec& spec) {
  std::array<std::uint8_t, 1206> out{};
  const MutableByteSpan buf(out);
  for (std::size_t b = 0; b < 12; ++b) {
    store_le<std::uint16_t>(buf, L::block_offset(b) + L::kBlockFlagOffset, L::kBlockFlag);
    store_le<std::uint16_t>(buf, L::block_offset(b) + L::kBlockAzimuthOffset, spec.azimuth_cdeg[b]);
    for (std::size_t r = 0; r < 32; ++r) {
      const std::size_t at = L::record_offset(b, r);
      store_le<std::uint16_t>(buf, at, spec.distance_raw[b][r]);
      out[at + 2] = spec.reflectivity[b][r];
    }
  }
  store_le<std::uint32_t>(buf, L::kTimestampOffset, spec.timestamp_us);
  out[L::kReturnModeOffset] = spec.return_mode;
  out[L::kProductIdOffset] = spec.product_id;
  return out;
}

std::array<std::uint8_t, 512> encode_vlp16_position_packet(std::uint32_t timestamp_us,
                                                           std::uint8_t pps_status,
                                                           std::string_view nmea) {
  std::array<std::uint8_t, 512> out{};
  const MutableByteSpan buf(out);
  store_le<std::uint32_t>(buf, L::kPositionTimestampOffset, timestamp_us);
  out[L::kPositionPpsOffset] = pps_status;
  const std::size_t n = std::min(nmea.size(), L::kPositionNmeaMaxLength);
  std::copy_n(nmea.begin(), n, out.begin() + L::kPositionNmeaOffset);
  const bool terminated = n >= 2 && nmea[n - 2] == '\r' && nmea[n - 1] == '\n';
  if (n > 0 && !terminated && n + 2 <= L::kPositionNmeaMaxLength) {
    out[L::kPositionNmeaOffset + n] = '\r';
    out[L::kPositionNmeaOffset + n + 1] = '\n';
  }
  return out;
}

std::uint8_t nmea_checksum(std::string_view sentence) noexcept {
  std::size_t begin = sentence.empty() || sentence.front() != '$' ? 0 : 1;
  std::uint8_t sum = 0;
  for (std::size_t i = begin; i < sentence.size() && sentence[i] != '*'; ++i) {
    sum = static_cast<std::uint8_t>(sum ^ static_cast<std::uint8_t>(sentence[i]));
  }
  return sum;
}

std::string make_nmea_sentence(std::string_view body) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  const std::uint8_t sum = nmea_checksum(body);
  std::string s;
  s.reserve(body.size() + 6);
  s += '$';
  s += body;
  s += '*';
  s += kHex[sum >> 4U];
  s += kHex[sum & 0xFU];
  s += "\r\n";
  return s;
}

}  // namespace lins
