// Xbus message identifiers, MTData2 data identifiers (XDI) and their bit fields
// (wire-formats.md §3.2, §3.4, §3.6, §3.7). Big-endian on the wire.
#pragma once

#include <cstddef>
#include <cstdint>

namespace lins::xsens {

// ---- Framing (§3.2) ----
inline constexpr std::uint8_t kPreamble = 0xFA;
inline constexpr std::uint8_t kBusMaster = 0xFF;  ///< BID of a directly connected MTi
inline constexpr std::uint8_t kExtendedLengthMarker = 0xFF;
inline constexpr std::size_t kStandardHeaderSize = 4;  ///< PRE BID MID LEN
inline constexpr std::size_t kExtendedHeaderSize = 6;  ///< PRE BID MID 0xFF LENH LENL
inline constexpr std::size_t kChecksumSize = 1;
inline constexpr std::size_t kMaxStandardPayload = 254;
inline constexpr std::size_t kMaxPayloadSdk = 8185;  ///< 8192 - 7 (Xsens SDK); FMT1000 says 2048
inline constexpr std::size_t kMaxFrameSize = kMaxPayloadSdk + kExtendedHeaderSize + kChecksumSize;

// ---- Message identifiers (§3.4) ----
namespace mid {
inline constexpr std::uint8_t kReqDid = 0x00;
inline constexpr std::uint8_t kDeviceId = 0x01;
inline constexpr std::uint8_t kReqConfiguration = 0x0C;
inline constexpr std::uint8_t kConfiguration = 0x0D;
inline constexpr std::uint8_t kGoToMeasurement = 0x10;
inline constexpr std::uint8_t kGoToMeasurementAck = 0x11;
inline constexpr std::uint8_t kReqFwRev = 0x12;
inline constexpr std::uint8_t kFirmwareRev = 0x13;
inline constexpr std::uint8_t kSetBaudrate = 0x18;
inline constexpr std::uint8_t kReqProductCode = 0x1C;
inline constexpr std::uint8_t kProductCode = 0x1D;
inline constexpr std::uint8_t kGoToConfig = 0x30;
inline constexpr std::uint8_t kGoToConfigAck = 0x31;
inline constexpr std::uint8_t kMtData2 = 0x36;
inline constexpr std::uint8_t kWakeUp = 0x3E;
inline constexpr std::uint8_t kWakeUpAck = 0x3F;
inline constexpr std::uint8_t kReset = 0x40;
inline constexpr std::uint8_t kError = 0x42;
inline constexpr std::uint8_t kWarning = 0x43;
inline constexpr std::uint8_t kSetUtcTime = 0x60;
inline constexpr std::uint8_t kReqEmts = 0x90;
inline constexpr std::uint8_t kEmtsData = 0x91;
inline constexpr std::uint8_t kSetOutputConfiguration =
    0xC0;  ///< also ReqOutputConfiguration (no data)
inline constexpr std::uint8_t kOutputConfiguration = 0xC1;
}  // namespace mid

/// The acknowledgement of a request with MID m has MID m + 1 (§3.2).
[[nodiscard]] constexpr std::uint8_t ack_mid(std::uint8_t request_mid) noexcept {
  return static_cast<std::uint8_t>(request_mid + 1U);
}

// ---- XDI bit fields (§3.6) ----
inline constexpr std::uint16_t kXdiTypeMask = 0xFFF0;
inline constexpr std::uint16_t kXdiGroupMask = 0xFE00;
inline constexpr std::uint16_t kXdiPrecisionMask = 0x0003;
inline constexpr std::uint16_t kXdiCoordinateMask = 0x000C;

/// Number format selected by XDI bits 0-1.
enum class NumberFormat : std::uint8_t { kFloat32 = 0, kFp1220 = 1, kFp1632 = 2, kFloat64 = 3 };

/// Local earth frame selected by XDI bits 2-3 (0xC is reserved).
enum class CoordinateFrame : std::uint8_t { kEnu = 0, kNed = 1, kNwu = 2 };

[[nodiscard]] constexpr std::uint16_t xdi_type(std::uint16_t xdi) noexcept {
  return static_cast<std::uint16_t>(xdi & kXdiTypeMask);
}
[[nodiscard]] constexpr NumberFormat xdi_format(std::uint16_t xdi) noexcept {
  return static_cast<NumberFormat>(xdi & kXdiPrecisionMask);
}
[[nodiscard]] constexpr std::uint8_t xdi_coordinate_bits(std::uint16_t xdi) noexcept {
  return static_cast<std::uint8_t>((xdi & kXdiCoordinateMask) >> 2U);
}
/// Bytes per value of a number format: 4, 4, 6, 8.
[[nodiscard]] constexpr std::size_t bytes_per_value(NumberFormat f) noexcept {
  switch (f) {
    case NumberFormat::kFloat32:
    case NumberFormat::kFp1220:
      return 4;
    case NumberFormat::kFp1632:
      return 6;
    case NumberFormat::kFloat64:
      return 8;
  }
  return 4;
}
/// An XDI with the given format and coordinate frame bits.
[[nodiscard]] constexpr std::uint16_t make_xdi(std::uint16_t type, NumberFormat f,
                                               CoordinateFrame c = CoordinateFrame::kEnu) noexcept {
  return static_cast<std::uint16_t>(xdi_type(type) | (static_cast<std::uint16_t>(c) << 2U) |
                                    static_cast<std::uint16_t>(f));
}

// ---- XDI types (format bits zero, §3.7) ----
namespace xdi {
inline constexpr std::uint16_t kTemperature = 0x0810;
inline constexpr std::uint16_t kUtcTime = 0x1010;
inline constexpr std::uint16_t kPacketCounter = 0x1020;
inline constexpr std::uint16_t kItow = 0x1030;
inline constexpr std::uint16_t kSampleTimeFine = 0x1060;
inline constexpr std::uint16_t kSampleTimeCoarse = 0x1070;
inline constexpr std::uint16_t kQuaternion = 0x2010;
inline constexpr std::uint16_t kRotationMatrix = 0x2020;
inline constexpr std::uint16_t kEulerAngles = 0x2030;
inline constexpr std::uint16_t kBaroPressure = 0x3010;
inline constexpr std::uint16_t kDeltaV = 0x4010;
inline constexpr std::uint16_t kAcceleration = 0x4020;
inline constexpr std::uint16_t kFreeAcceleration = 0x4030;
inline constexpr std::uint16_t kAltitudeEllipsoid = 0x5020;
inline constexpr std::uint16_t kPositionEcef = 0x5030;
inline constexpr std::uint16_t kLatLon = 0x5040;
inline constexpr std::uint16_t kGnssPvtData = 0x7010;
inline constexpr std::uint16_t kGnssSatInfo = 0x7020;
inline constexpr std::uint16_t kRateOfTurn = 0x8020;
inline constexpr std::uint16_t kDeltaQ = 0x8030;
inline constexpr std::uint16_t kMagneticField = 0xC020;
inline constexpr std::uint16_t kVelocityXyz = 0xD010;
inline constexpr std::uint16_t kStatusByte = 0xE010;
inline constexpr std::uint16_t kStatusWord = 0xE020;
}  // namespace xdi

/// Output frequency meaning "every packet / maximum" for time and status items (§3.5).
inline constexpr std::uint16_t kRateEveryPacket = 0xFFFF;
inline constexpr std::size_t kMaxOutputConfigEntries = 32;

/// One SetOutputConfiguration entry: XDI + output frequency in Hz (§3.5).
struct OutputConfigEntry {
  std::uint16_t xdi = 0;
  std::uint16_t rate_hz = 0;
  friend constexpr bool operator==(const OutputConfigEntry&, const OutputConfigEntry&) = default;
};

/// UtcTime (XDI 0x1010, also the SetUtcTime message): 12 bytes (§3.7).
struct UtcTimeFields {
  std::uint32_t nanoseconds = 0;
  std::uint16_t year = 0;
  std::uint8_t month = 0;
  std::uint8_t day = 0;
  std::uint8_t hour = 0;
  std::uint8_t minute = 0;
  std::uint8_t second = 0;
  std::uint8_t flags = 0;
  friend constexpr bool operator==(const UtcTimeFields&, const UtcTimeFields&) = default;
};
inline constexpr std::uint8_t kUtcFlagValidTimeOfWeek = 0x01;
inline constexpr std::uint8_t kUtcFlagValidWeekNumber = 0x02;
inline constexpr std::uint8_t kUtcFlagValidUtc = 0x04;
inline constexpr std::size_t kUtcTimeSize = 12;

}  // namespace lins::xsens
