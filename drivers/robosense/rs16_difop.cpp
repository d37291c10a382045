#include "drivers/robosense/rs16_difop.hpp"

#include <algorithm>

#include "drivers/robosense/rs16_time.hpp"

namespace lins {

namespace {

inline constexpr std::uint32_t kMaxAngleRaw = 900'000;  // 90 deg in 0.0001 deg

template <std::size_t N>
[[nodiscard]] bool matches(ByteSpan buf, std::size_t offset,
                           const std::array<std::uint8_t, N>& bytes) noexcept {
  return std::equal(bytes.begin(), bytes.end(), buf.begin() + static_cast<std::ptrdiff_t>(offset));
}

template <std::size_t N>
void copy_out(ByteSpan buf, std::size_t offset, std::array<std::uint8_t, N>& out) noexcept {
  std::copy_n(buf.begin() + static_cast<std::ptrdiff_t>(offset), N, out.begin());
}

[[nodiscard]] ReturnMode return_mode_from_byte(std::uint8_t b) noexcept {
  switch (b) {
    case rs16::kReturnModeDual:
      return ReturnMode::kDual;
    case rs16::kReturnModeStrongest:
      return ReturnMode::kStrongest;
    case rs16::kReturnModeLast:
      return ReturnMode::kLast;
    default:
      return ReturnMode::kUnknown;
  }
}

void read_network(ByteSpan p, Rs16DeviceInfo& info) noexcept {
  info.lidar_ip = load_be<std::uint32_t>(p, rs16::kDifopLidarIp);
  info.dest_ip = load_be<std::uint32_t>(p, rs16::kDifopDestIp);
  copy_out(p, rs16::kDifopMac, info.mac);
  info.msop_src_port = load_be<std::uint16_t>(p, rs16::kDifopMsopSrcPort);
  info.msop_dst_port = load_be<std::uint16_t>(p, rs16::kDifopMsopDstPort);
  info.difop_src_port = load_be<std::uint16_t>(p, rs16::kDifopDifopSrcPort);
  info.difop_dst_port = load_be<std::uint16_t>(p, rs16::kDifopDifopDstPort);
}

void read_angles(ByteSpan p, Rs16DeviceInfo& info) noexcept {
  for (std::size_t ch = 0; ch < rs16::kChannels; ++ch) {
    const std::uint32_t raw = load_be_u24(p, rs16::kDifopVerticalAngles + ch * rs16::kAngleBytes);
    info.vertical_angle_raw[ch] = raw;
    const double magnitude = static_cast<double>(raw) * 1e-4;
    info.vertical_angles_deg[ch] = ch < rs16::kFirstUpwardChannel ? -magnitude : magnitude;
  }
  info.angle_status = classify_rs16_angle_table(
      p.subspan(rs16::kDifopVerticalAngles, rs16::kChannels * rs16::kAngleBytes));
}

}  // namespace

Rs16AngleTableStatus classify_rs16_angle_table(ByteSpan table) noexcept {
  const bool all_zero = std::all_of(table.begin(), table.end(), [](auto b) { return b == 0x00; });
  const bool all_ff = std::all_of(table.begin(), table.end(), [](auto b) { return b == 0xFF; });
  if (all_zero || all_ff) {
    return Rs16AngleTableStatus::kUnflashed;
  }
  for (std::size_t ch = 0; ch < rs16::kChannels; ++ch) {
    const std::size_t off = ch * rs16::kAngleBytes;
    if (table[off] == 0xFF) {
      return Rs16AngleTableStatus::kUnflashed;
    }
    if (load_be_u24(table, off) > kMaxAngleRaw) {
      return Rs16AngleTableStatus::kOutOfRange;
    }
  }
  return Rs16AngleTableStatus::kValid;
}

Expected<Rs16DeviceInfo, Rs16Error> decode_rs16_difop(ByteSpan p) noexcept {
  if (p.size() != rs16::kPacketBytes) {
    return Unexpected{Rs16Error::kWrongSize};
  }
  if (!matches(p, 0, rs16::kDifopHeader)) {
    return Unexpected{Rs16Error::kWrongMagic};
  }
  Rs16DeviceInfo info;
  info.rpm = load_be<std::uint16_t>(p, rs16::kDifopRpm);
  read_network(p, info);
  info.fov_start_cdeg = load_be<std::uint16_t>(p, rs16::kDifopFovStart);
  info.fov_end_cdeg = load_be<std::uint16_t>(p, rs16::kDifopFovEnd);
  copy_out(p, rs16::kDifopTopFirmware, info.top_firmware);
  copy_out(p, rs16::kDifopBottomFirmware, info.bottom_firmware);
  copy_out(p, rs16::kDifopSerial, info.serial);
  info.return_mode_byte = p[rs16::kDifopReturnMode];
  info.return_mode = return_mode_from_byte(info.return_mode_byte);
  const auto utc = rs16_calendar_to_utc_ns(read_rs16_calendar(p, rs16::kDifopUtcTime));
  info.utc_valid = utc.has_value();
  info.utc_ns = utc.has_value() ? utc.value() : 0;
  read_angles(p, info);
  info.tail_ok = matches(p, rs16::kDifopTail, rs16::kDifopTailBytes);
  return info;
}

}  // namespace lins
