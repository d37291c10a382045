// RS-LiDAR-16 packet encoder: the test bed for the decoder and the simulator's packet writer.
// There is no real RS-16 capture, so every decoder test goes through these functions.
#pragma once

#include <array>
#include <cstdint>

#include "drivers/robosense/rs16_layout.hpp"
#include "lins/common/time.hpp"

namespace lins {

/// One MSOP packet. The return mode is not on the wire (it is in DIFOP byte 300): the caller
/// fills the records in the layout of its mode (single: records 16..31 are the second firing
/// sequence; dual: records 0..15 first return, 16..31 second return of the same sequence).
struct Rs16MsopSpec {
  TimeNs stamp_utc_ns = 0;     ///< time of the first firing; encoded to whole microseconds
  float temperature_c = 25.F;  ///< encoded sign-magnitude, 0.0625 degC per LSB
  std::array<std::uint16_t, rs16::kBlocks> azimuth_cdeg{};  ///< 0.01 deg, 0..35999
  /// Raw distance per record (LSB = distance resolution, 0.5 cm by default; 0 = no return).
  std::array<std::array<std::uint16_t, rs16::kRecordsPerBlock>, rs16::kBlocks> distance_raw{};
  std::array<std::array<std::uint8_t, rs16::kRecordsPerBlock>, rs16::kBlocks> reflectivity{};
};

/// One DIFOP packet (only the fields the decoder reads; the rest is zero).
struct Rs16DifopSpec {
  std::uint16_t rpm = 600;
  std::uint32_t lidar_ip = 0xC0A801C8;  ///< 192.168.1.200, host order
  std::uint32_t dest_ip = 0xC0A80166;   ///< 192.168.1.102
  std::array<std::uint8_t, 6> mac{0x40, 0x2C, 0x76, 0x08, 0x4A, 0xCC};
  std::uint16_t msop_port = 6699;
  std::uint16_t difop_port = 7788;
  std::uint16_t fov_start_cdeg = 0;
  std::uint16_t fov_end_cdeg = 36000;
  std::array<std::uint8_t, rs16::kFirmwareBytes> top_firmware{0x06, 0x23, 0x06, 0x06, 0xA0};
  std::array<std::uint8_t, rs16::kFirmwareBytes> bottom_firmware{0x08, 0x02, 0x09, 0x01, 0xF0};
  std::array<std::uint8_t, rs16::kSerialBytes> serial{0x00, 0x00, 0x00, 0x00, 0x00, 0x01};
  std::uint8_t return_mode = rs16::kReturnModeStrongest;  ///< 0x00 dual, 0x01 strongest, 0x02 last
  TimeNs utc_ns = 0;
  /// Packet order, degrees. Only the magnitude is encoded (uint24, 0.0001 deg); the sign is
  /// implied by the channel (1..8 down, 9..16 up), so a value with the wrong sign cannot
  /// round-trip.
  std::array<double, rs16::kChannels> vertical_angles_deg = rs16::kNominalVerticalDeg;
};

[[nodiscard]] std::array<std::uint8_t, rs16::kPacketBytes> encode_rs16_msop(
    const Rs16MsopSpec& spec);
[[nodiscard]] std::array<std::uint8_t, rs16::kPacketBytes> encode_rs16_difop(
    const Rs16DifopSpec& spec);

/// Sign-magnitude temperature bytes (offset 38, 39): magnitude in 0.0625 degC, sign in bit 7 of
/// byte 39 (§2.3). Magnitudes beyond the 12-bit field saturate.
[[nodiscard]] std::array<std::uint8_t, 2> encode_rs16_temperature(float celsius) noexcept;

}  // namespace lins
