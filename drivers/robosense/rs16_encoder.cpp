#include "drivers/robosense/rs16_encoder.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "drivers/robosense/rs16_time.hpp"
#include "lins/common/bytes.hpp"

namespace lins {

namespace {

using Packet = std::array<std::uint8_t, rs16::kPacketBytes>;

template <std::size_t N>
void put_bytes(Packet& p, std::size_t offset, const std::array<std::uint8_t, N>& bytes) {
  std::copy(bytes.begin(), bytes.end(), p.begin() + static_cast<std::ptrdiff_t>(offset));
}

void put_block(Packet& p, std::size_t b, const Rs16MsopSpec& spec) {
  const std::size_t base = rs16::kMsopFirstBlock + b * rs16::kMsopBlockBytes;
  p[base + rs16::kBlockFlag] = rs16::kBlockFlag0;
  p[base + rs16::kBlockFlag + 1] = rs16::kBlockFlag1;
  store_be<std::uint16_t>(p, base + rs16::kBlockAzimuth, spec.azimuth_cdeg[b]);
  for (std::size_t r = 0; r < rs16::kRecordsPerBlock; ++r) {
    const std::size_t rec = base + rs16::kBlockRecords + r * rs16::kRecordBytes;
    store_be<std::uint16_t>(p, rec, spec.distance_raw[b][r]);
    p[rec + 2] = spec.reflectivity[b][r];
  }
}

void put_vertical_angles(Packet& p, const std::array<double, rs16::kChannels>& deg) {
  for (std::size_t ch = 0; ch < rs16::kChannels; ++ch) {
    const double units = std::min(std::round(std::abs(deg[ch]) * 1e4), 16777215.0);
    const auto v = static_cast<std::uint32_t>(units);
    const std::size_t off = rs16::kDifopVerticalAngles + ch * rs16::kAngleBytes;
    p[off] = static_cast<std::uint8_t>(v >> 16U);
    p[off + 1] = static_cast<std::uint8_t>(v >> 8U);
    p[off + 2] = static_cast<std::uint8_t>(v);
  }
}

}  // namespace

std::array<std::uint8_t, 2> encode_rs16_temperature(float celsius) noexcept {
  const float magnitude_lsb = std::min(std::round(std::abs(celsius) / 0.0625F), 4095.F);
  const auto m = static_cast<std::uint32_t>(magnitude_lsb);
  const bool negative = celsius < 0.F && m != 0;
  // value = ((byte39 & 0x7F) << 5 | byte38 >> 3): byte38 holds the low 5 bits in its top bits.
  const auto lo = static_cast<std::uint8_t>((m & 0x1FU) << 3U);
  const auto hi = static_cast<std::uint8_t>(((m >> 5U) & 0x7FU) | (negative ? 0x80U : 0U));
  return {lo, hi};
}

std::array<std::uint8_t, rs16::kPacketBytes> encode_rs16_msop(const Rs16MsopSpec& spec) {
  Packet p{};
  put_bytes(p, 0, rs16::kMsopMagic);
  write_rs16_calendar(p, rs16::kMsopTimestamp, rs16_calendar_from_utc_ns(spec.stamp_utc_ns));
  put_bytes(p, rs16::kMsopTemperature, encode_rs16_temperature(spec.temperature_c));
  for (std::size_t b = 0; b < rs16::kBlocks; ++b) {
    put_block(p, b, spec);
  }
  put_bytes(p, rs16::kMsopTail, rs16::kMsopTailBytes);
  return p;
}

std::array<std::uint8_t, rs16::kPacketBytes> encode_rs16_difop(const Rs16DifopSpec& spec) {
  Packet p{};
  put_bytes(p, 0, rs16::kDifopHeader);
  store_be<std::uint16_t>(p, rs16::kDifopRpm, spec.rpm);
  store_be<std::uint32_t>(p, rs16::kDifopLidarIp, spec.lidar_ip);
  store_be<std::uint32_t>(p, rs16::kDifopDestIp, spec.dest_ip);
  put_bytes(p, rs16::kDifopMac, spec.mac);
  store_be<std::uint16_t>(p, rs16::kDifopMsopSrcPort, spec.msop_port);
  store_be<std::uint16_t>(p, rs16::kDifopMsopDstPort, spec.msop_port);
  store_be<std::uint16_t>(p, rs16::kDifopDifopSrcPort, spec.difop_port);
  store_be<std::uint16_t>(p, rs16::kDifopDifopDstPort, spec.difop_port);
  store_be<std::uint16_t>(p, rs16::kDifopFovStart, spec.fov_start_cdeg);
  store_be<std::uint16_t>(p, rs16::kDifopFovEnd, spec.fov_end_cdeg);
  put_bytes(p, rs16::kDifopTopFirmware, spec.top_firmware);
  put_bytes(p, rs16::kDifopBottomFirmware, spec.bottom_firmware);
  put_bytes(p, rs16::kDifopSerial, spec.serial);
  p[rs16::kDifopReturnMode] = spec.return_mode;
  write_rs16_calendar(p, rs16::kDifopUtcTime, rs16_calendar_from_utc_ns(spec.utc_ns));
  put_vertical_angles(p, spec.vertical_angles_deg);
  put_bytes(p, rs16::kDifopTail, rs16::kDifopTailBytes);
  return p;
}

}  // namespace lins
