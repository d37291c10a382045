// VLP-16 packet layouts as named payload offsets (wire-formats.md §1.2, §1.4, §1.9).
#pragma once

#include <cstddef>
#include <cstdint>

namespace lins::vlp16_layout {

// Data packet (UDP port 2368).
inline constexpr std::size_t kDataPacketSize = 1206;
inline constexpr std::size_t kBlockSize = 100;
inline constexpr std::size_t kBlockFlagOffset = 0;     ///< bytes FF EE, LE uint16 0xEEFF
inline constexpr std::size_t kBlockAzimuthOffset = 2;  ///< uint16 LE, 0.01 deg
inline constexpr std::size_t kBlockRecordsOffset = 4;  ///< 32 records of 3 bytes
inline constexpr std::size_t kRecordSize = 3;  ///< uint16 LE distance (2 mm), uint8 reflectivity
inline constexpr std::size_t kTimestampOffset = 1200;  ///< uint32 LE, microseconds past the hour
inline constexpr std::size_t kReturnModeOffset = 1204;
inline constexpr std::size_t kProductIdOffset = 1205;
inline constexpr std::uint16_t kBlockFlag = 0xEEFF;    ///< upper bank flag as an LE uint16
inline constexpr std::uint16_t kAzimuthLimit = 36000;  ///< raw > 36000 invalid; 36000 reads as 0
inline constexpr double kDistanceUnitM = 0.002;
inline constexpr std::uint32_t kMicrosPerHour = 3'600'000'000U;

[[nodiscard]] constexpr std::size_t block_offset(std::size_t block) noexcept {
  return block * kBlockSize;
}
[[nodiscard]] constexpr std::size_t record_offset(std::size_t block, std::size_t record) noexcept {
  return block * kBlockSize + kBlockRecordsOffset + record * kRecordSize;
}

// Position (telemetry) packet (UDP port 8308).
inline constexpr std::size_t kPositionPacketSize = 512;
inline constexpr std::size_t kPositionTimestampOffset =
    198;  ///< uint32 LE, microseconds past the hour
inline constexpr std::size_t kPositionPpsOffset = 202;
inline constexpr std::size_t kPositionNmeaOffset = 206;
inline constexpr std::size_t kPositionNmeaMaxLength = 128;  ///< NMEA field 206..333 (newer layout)

// Factory bytes.
inline constexpr std::uint8_t kReturnStrongest = 0x37;
inline constexpr std::uint8_t kReturnLast = 0x38;
inline constexpr std::uint8_t kReturnDual = 0x39;
inline constexpr std::uint8_t kProductHdl32OrEarlyVlp16 = 0x21;  ///< seen in early VLP-16 firmware
inline constexpr std::uint8_t kProductVlp16 = 0x22;              ///< VLP-16 and Puck LITE
inline constexpr std::uint8_t kProductPuckHiRes = 0x24;

}  // namespace lins::vlp16_layout
