// RS-LiDAR-16 packet layouts: named payload offsets and constants (wire-formats.md §2).
// Everything multi-byte on the wire is big-endian (the opposite of Velodyne).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace lins::rs16 {

inline constexpr std::size_t kPacketBytes = 1248;  ///< MSOP and DIFOP payloads (§2.1)
inline constexpr std::size_t kBlocks = 12;
inline constexpr std::size_t kRecordsPerBlock = 32;
inline constexpr std::size_t kChannels = 16;

// ---- MSOP (§2.2) ----
inline constexpr std::array<std::uint8_t, 8> kMsopMagic{0x55, 0xAA, 0x05, 0x0A,
                                                        0x5A, 0xA5, 0x50, 0xA0};
/// RS-Helios-16P shares the port but uses this 4-byte magic; it must not be decoded as RS-16.
inline constexpr std::array<std::uint8_t, 4> kHelios16pMagic{0x55, 0xAA, 0x05, 0x5A};
inline constexpr std::size_t kMsopTimestamp = 20;  ///< 10-byte calendar time (§2.3)
inline constexpr std::size_t kMsopModelFlag = 30;
inline constexpr std::size_t kMsopTemperature = 38;  ///< 2 bytes, sign-magnitude (§2.3)
inline constexpr std::size_t kMsopFirstBlock = 42;
inline constexpr std::size_t kMsopBlockBytes = 100;
inline constexpr std::size_t kBlockFlag = 0;     ///< relative to the block: FF EE
inline constexpr std::size_t kBlockAzimuth = 2;  ///< uint16 BE, 0.01 deg
inline constexpr std::size_t kBlockRecords = 4;  ///< 32 x (uint16 BE distance, uint8 reflectivity)
inline constexpr std::size_t kRecordBytes = 3;
inline constexpr std::uint8_t kBlockFlag0 = 0xFF;
inline constexpr std::uint8_t kBlockFlag1 = 0xEE;
inline constexpr std::size_t kMsopTail = 1246;  ///< 00 FF
inline constexpr std::array<std::uint8_t, 2> kMsopTailBytes{0x00, 0xFF};

// ---- Calendar timestamp (MSOP offset 20, DIFOP offset 303) ----
inline constexpr std::size_t kTimeBytes = 10;
inline constexpr std::size_t kTimeYear = 0;    ///< year - 2000
inline constexpr std::size_t kTimeMonth = 1;   ///< 1..12
inline constexpr std::size_t kTimeDay = 2;     ///< 1..31
inline constexpr std::size_t kTimeHour = 3;    ///< 0..23
inline constexpr std::size_t kTimeMinute = 4;  ///< 0..59
inline constexpr std::size_t kTimeSecond = 5;  ///< 0..59 (60 accepted: leap second)
inline constexpr std::size_t kTimeMillis = 6;  ///< uint16 BE 0..999
inline constexpr std::size_t kTimeMicros = 8;  ///< uint16 BE 0..999

// ---- DIFOP (§2.8) ----
inline constexpr std::array<std::uint8_t, 8> kDifopHeader{0xA5, 0xFF, 0x00, 0x5A,
                                                          0x11, 0x11, 0x55, 0x55};
inline constexpr std::size_t kDifopRpm = 8;
inline constexpr std::size_t kDifopLidarIp = 10;
inline constexpr std::size_t kDifopDestIp = 14;
inline constexpr std::size_t kDifopMac = 18;
inline constexpr std::size_t kDifopMsopSrcPort = 24;
inline constexpr std::size_t kDifopMsopDstPort = 26;
inline constexpr std::size_t kDifopDifopSrcPort = 28;
inline constexpr std::size_t kDifopDifopDstPort = 30;
inline constexpr std::size_t kDifopFovStart = 32;
inline constexpr std::size_t kDifopFovEnd = 34;
inline constexpr std::size_t kDifopTopFirmware = 40;     ///< 5 bytes
inline constexpr std::size_t kDifopBottomFirmware = 45;  ///< 5 bytes
inline constexpr std::size_t kFirmwareBytes = 5;
inline constexpr std::size_t kDifopSerial = 292;  ///< 6 bytes
inline constexpr std::size_t kSerialBytes = 6;
inline constexpr std::size_t kDifopReturnMode = 300;
inline constexpr std::size_t kDifopUtcTime = 303;
inline constexpr std::size_t kDifopVerticalAngles = 1165;  ///< 16 x uint24 BE, 0.0001 deg
inline constexpr std::size_t kAngleBytes = 3;
inline constexpr std::size_t kDifopTail = 1246;  ///< 0F F0
inline constexpr std::array<std::uint8_t, 2> kDifopTailBytes{0x0F, 0xF0};

inline constexpr std::uint8_t kReturnModeDual = 0x00;
inline constexpr std::uint8_t kReturnModeStrongest = 0x01;
inline constexpr std::uint8_t kReturnModeLast = 0x02;

// ---- Geometry (§2.5, §2.9) ----
/// Channels 1..8 (index 0..7) point down (negative angle), 9..16 up (§2.5).
inline constexpr std::size_t kFirstUpwardChannel = 8;
/// Nominal vertical angles in packet order, degrees (shipped ROS calibration, rounded).
inline constexpr std::array<double, kChannels> kNominalVerticalDeg{
    -15.0, -13.0, -11.0, -9.0, -7.0, -5.0, -3.0, -1.0, 15.0, 13.0, 11.0, 9.0, 7.0, 5.0, 3.0, 1.0};
inline constexpr double kLensOffsetRx = 0.03825;  ///< m, receiver lens centre offset (§2.9)
inline constexpr double kLensOffsetRz = 0.0;
inline constexpr double kDefaultRpm = 600.0;  ///< substituted when DIFOP reports 0 rpm

}  // namespace lins::rs16
