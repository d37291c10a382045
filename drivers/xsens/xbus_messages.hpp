// Decoding the non-MTData2 device messages (wire-formats.md §3.2-3.5): acknowledgements,
// Error (0x42) and Warning (0x43), DeviceID, FirmwareRev, ProductCode, OutputConfiguration.
// Pure functions from a frame payload to a fixed-size struct or an error value.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "drivers/xsens/xbus_constants.hpp"
#include "lins/common/bytes.hpp"
#include "lins/common/expected.hpp"

namespace lins::xsens {

enum class XbusMessageError : std::uint8_t {
  kTooShort,   ///< fewer bytes than the message needs
  kTooLong,    ///< more bytes than the message can have
  kBadLength,  ///< length not a multiple of the entry size
};
[[nodiscard]] const char* to_string(XbusMessageError e) noexcept;

/// True when `mid` acknowledges a request with MID `request_mid` (m + 1).
[[nodiscard]] constexpr bool is_ack_of(std::uint8_t request_mid, std::uint8_t mid) noexcept {
  return mid == ack_mid(request_mid);
}

// ---- Error 0x42 ----
struct XbusErrorMessage {
  std::uint8_t code = 0;
};
/// Codes: 3 invalid period, 4 invalid message, 30 timer overflow, 32 baud rate, 33 invalid
/// parameter, 40 device error, 41 data overflow, 42 buffer overflow, 43 external trigger.
[[nodiscard]] Expected<XbusErrorMessage, XbusMessageError> decode_error_message(
    ByteSpan payload) noexcept;
/// Text of an Error code ("unknown error code" for others).
[[nodiscard]] std::string_view xbus_error_text(std::uint8_t code) noexcept;

// ---- Warning 0x43 (SDK: u32 result code, then optional text/data) ----
struct XbusWarningMessage {
  std::uint32_t code = 0;
  std::size_t extra_bytes = 0;
};
[[nodiscard]] Expected<XbusWarningMessage, XbusMessageError> decode_warning_message(
    ByteSpan payload) noexcept;

// ---- DeviceID 0x01 (4 bytes; 8 on some newer devices) ----
struct DeviceId {
  std::uint64_t id = 0;
  std::uint8_t size = 0;
};
[[nodiscard]] Expected<DeviceId, XbusMessageError> decode_device_id(ByteSpan payload) noexcept;

// ---- FirmwareRev 0x13: major, minor, revision [, build u32, svn revision u32] ----
struct FirmwareRevision {
  std::uint8_t major = 0;
  std::uint8_t minor = 0;
  std::uint8_t revision = 0;
  bool has_build = false;
  std::uint32_t build = 0;
  std::uint32_t svn_revision = 0;
};
[[nodiscard]] Expected<FirmwareRevision, XbusMessageError> decode_firmware_rev(
    ByteSpan payload) noexcept;

// ---- ProductCode 0x1D: up to 20 ASCII bytes (trailing spaces / NULs removed) ----
struct ProductCode {
  std::array<char, 20> chars{};
  std::uint8_t size = 0;
  [[nodiscard]] std::string_view view() const noexcept { return {chars.data(), size}; }
};
[[nodiscard]] Expected<ProductCode, XbusMessageError> decode_product_code(
    ByteSpan payload) noexcept;

// ---- OutputConfiguration 0xC1 (also the SetOutputConfiguration payload): N x (XDI, rate) ----
struct OutputConfiguration {
  std::array<OutputConfigEntry, kMaxOutputConfigEntries> entries{};
  std::uint8_t count = 0;
  [[nodiscard]] std::span<const OutputConfigEntry> view() const noexcept {
    return {entries.data(), count};
  }
};
[[nodiscard]] Expected<OutputConfiguration, XbusMessageError> decode_output_configuration(
    ByteSpan payload) noexcept;

}  // namespace lins::xsens
