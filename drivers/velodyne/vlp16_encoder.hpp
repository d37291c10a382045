// Test/simulator encoder for VLP-16 packets: writes the exact wire layout the decoder reads
// (wire-formats.md §1.2, §1.9). Used by round-trip tests and lins-sim; not in the daemon's path.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "drivers/velodyne/vlp16_packet_layout.hpp"

namespace lins {

struct Vlp16PacketSpec {
  std::uint32_t timestamp_us = 0;  ///< microseconds past the hour (offset 1200)
  std::uint8_t return_mode = vlp16_layout::kReturnStrongest;     ///< 0x37 / 0x38 / 0x39
  std::uint8_t product_id = vlp16_layout::kProductVlp16;         ///< 0x22 VLP-16, 0x24 Hi-Res
  std::array<std::uint16_t, 12> azimuth_cdeg{};                  ///< per block, 0.01 deg
  std::array<std::array<std::uint16_t, 32>, 12> distance_raw{};  ///< 2 mm units, 0 = no return
  std::array<std::array<std::uint8_t, 32>, 12> reflectivity{};
};

/// A 1206-byte data packet: 12 blocks (flag FF EE, azimuth, 32 records), timestamp, factory bytes.
[[nodiscard]] std::array<std::uint8_t, 1206> encode_vlp16_data_packet(const Vlp16PacketSpec& spec);

/// A 512-byte position packet: timestamp at 198, PPS status at 202, `nmea` copied at 206
/// (truncated to 128 bytes; "\r\n" appended when the sentence lacks it and there is room).
[[nodiscard]] std::array<std::uint8_t, 512> encode_vlp16_position_packet(std::uint32_t timestamp_us,
                                                                         std::uint8_t pps_status,
                                                                         std::string_view nmea);

/// XOR of the characters between '$' and '*' (or the end) of an NMEA sentence.
[[nodiscard]] std::uint8_t nmea_checksum(std::string_view sentence) noexcept;

/// "$" + body + "*HH\r\n" with the checksum of body (e.g. body = "GPRMC,214106,A,...").
[[nodiscard]] std::string make_nmea_sentence(std::string_view body);

}  // namespace lins
