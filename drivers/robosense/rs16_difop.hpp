// RS-LiDAR-16 DIFOP (device information, port 7788) decoding (wire-formats.md §2.8).
#pragma once

#include <array>
#include <cstdint>

#include "drivers/robosense/rs16_error.hpp"
#include "drivers/robosense/rs16_layout.hpp"
#include "lins/common/bytes.hpp"
#include "lins/common/expected.hpp"
#include "lins/common/lidar_types.hpp"
#include "lins/common/time.hpp"

namespace lins {

/// Whether the DIFOP's vertical-angle table can be used (§2.8, §4.2 item 6).
enum class Rs16AngleTableStatus : std::uint8_t {
  kValid,
  kUnflashed,   ///< all 0x00, all 0xFF, or an entry starting with 0xFF (never-written flash)
  kOutOfRange,  ///< an angle beyond +-90 deg
};

struct Rs16DeviceInfo {
  std::uint16_t rpm = 0;       ///< as reported (0 = not reported; the calibration substitutes 600)
  std::uint32_t lidar_ip = 0;  ///< host order
  std::uint32_t dest_ip = 0;
  std::array<std::uint8_t, 6> mac{};
  std::uint16_t msop_src_port = 0;
  std::uint16_t msop_dst_port = 0;
  std::uint16_t difop_src_port = 0;
  std::uint16_t difop_dst_port = 0;
  std::uint16_t fov_start_cdeg = 0;
  std::uint16_t fov_end_cdeg = 0;
  std::array<std::uint8_t, rs16::kFirmwareBytes> top_firmware{};
  std::array<std::uint8_t, rs16::kFirmwareBytes> bottom_firmware{};
  std::array<std::uint8_t, rs16::kSerialBytes> serial{};
  std::uint8_t return_mode_byte = 0;              ///< byte 300 as sent
  ReturnMode return_mode = ReturnMode::kUnknown;  ///< kUnknown for codes other than 0/1/2
  bool utc_valid = false;  ///< false when a calendar field is out of range (utc_ns then 0)
  TimeNs utc_ns = 0;
  std::array<std::uint32_t, rs16::kChannels> vertical_angle_raw{};  ///< uint24, 0.0001 deg
  std::array<double, rs16::kChannels> vertical_angles_deg{};  ///< signed by channel (1..8 < 0)
  Rs16AngleTableStatus angle_status = Rs16AngleTableStatus::kUnflashed;
  bool tail_ok = false;  ///< 0F F0 at 1246 (informational: not a reason to reject)
};

/// Checks size (1248) and the 8-byte header, then reads every field. A corrupt UTC field or an
/// unusable angle table is reported in the info, not as an error: the rest is still valid.
[[nodiscard]] Expected<Rs16DeviceInfo, Rs16Error> decode_rs16_difop(ByteSpan payload) noexcept;

/// Classifies a 48-byte angle table (exposed for tests).
[[nodiscard]] Rs16AngleTableStatus classify_rs16_angle_table(ByteSpan table) noexcept;

}  // namespace lins
