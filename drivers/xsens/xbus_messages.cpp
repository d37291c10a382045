#include "drivers/xsens/xbus_messages.hpp"

namespace lins::xsens {

const char* to_string(XbusMessageError e) noexcept {
  switch (e) {
    case XbusMessageError::kTooShort:
      return "message too short";
    case XbusMessageError::kTooLong:
      return "message too long";
    case XbusMessageError::kBadLength:
      return "message length not a multiple of the entry size";
  }
  return "unknown message error";
}

Expected<XbusErrorMessage, XbusMessageError> decode_error_message(ByteSpan payload) noexcept {
  if (payload.empty()) {
    return Unexpected{XbusMessageError::kTooShort};
  }
  // Some firmware appends detail bytes after the code; the code is the first byte.
  return XbusErrorMessage{payload[0]};
}

std::string_view xbus_error_text(std::uint8_t code) noexcept {
  switch (code) {
    case 3:
      return "invalid period";
    case 4:
      return "invalid or not implemented message";
    case 30:
      return "timer overflow";
    case 32:
      return "baud rate out of range";
    case 33:
      return "invalid parameter";
    case 40:
      return "device error (update firmware)";
    case 41:
      return "device generates more data than the bus can carry (baud rate too low)";
    case 42:
      return "sample buffer full during outage";
    case 43:
      return "external trigger misbehaves";
    default:
      return "unknown error code";
  }
}

Expected<XbusWarningMessage, XbusMessageError> decode_warning_message(ByteSpan payload) noexcept {
  if (payload.size() < 4) {
    return Unexpected{XbusMessageError::kTooShort};
  }
  return XbusWarningMessage{load_be<std::uint32_t>(payload, 0), payload.size() - 4};
}

Expected<DeviceId, XbusMessageError> decode_device_id(ByteSpan payload) noexcept {
  if (payload.size() != 4 && payload.size() != 8) {
    return Unexpected{payload.size() < 4 ? XbusMessageError::kTooShort
                                         : XbusMessageError::kBadLength};
  }
  const std::uint64_t id =
      payload.size() == 4 ? load_be<std::uint32_t>(payload, 0) : load_be<std::uint64_t>(payload, 0);
  return DeviceId{id, static_cast<std::uint8_t>(payload.size())};
}

Expected<FirmwareRevision, XbusMessageError> decode_firmware_rev(ByteSpan payload) noexcept {
  if (payload.size() < 3) {
    return Unexpected{XbusMessageError::kTooShort};
  }
  FirmwareRevision r;
  r.major = payload[0];
  r.minor = payload[1];
  r.revision = payload[2];
  if (payload.size() >= 11) {
    r.has_build = true;
    r.build = load_be<std::uint32_t>(payload, 3);
    r.svn_revision = load_be<std::uint32_t>(payload, 7);
  }
  return r;
}

Expected<ProductCode, XbusMessageError> decode_product_code(ByteSpan payload) noexcept {
  ProductCode pc;
  if (payload.size() > pc.chars.size()) {
    return Unexpected{XbusMessageError::kTooLong};
  }
  std::size_t n = payload.size();
  while (n > 0 && (payload[n - 1] == ' ' || payload[n - 1] == 0)) {
    --n;
  }
  for (std::size_t i = 0; i < n; ++i) {
    pc.chars[i] = static_cast<char>(payload[i]);
  }
  pc.size = static_cast<std::uint8_t>(n);
  return pc;
}

Expected<OutputConfiguration, XbusMessageError> decode_output_configuration(
    ByteSpan payload) noexcept {
  if (payload.size() % 4 != 0) {
    return Unexpected{XbusMessageError::kBadLength};
  }
  if (payload.size() / 4 > kMaxOutputConfigEntries) {
    return Unexpected{XbusMessageError::kTooLong};
  }
  OutputConfiguration c;
  c.count = static_cast<std::uint8_t>(payload.size() / 4);
  for (std::size_t i = 0; i < c.count; ++i) {
    c.entries[i] = {load_be<std::uint16_t>(payload, 4 * i),
                    load_be<std::uint16_t>(payload, 4 * i + 2)};
  }
  return c;
}

}  // namespace lins::xsens
