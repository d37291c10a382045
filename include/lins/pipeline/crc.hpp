// Checksums of the pose stream: CRC-32C for the linsd protocol, CRC-16/MCRF4XX ("X.25" in
// MAVLink's wording) for MAVLink v2. Both are constexpr so frame constants can be checked at
// compile time.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace lins::pipeline {

/// CRC-32C (Castagnoli): reflected polynomial 0x82F63B78, init 0xFFFFFFFF, final xor
/// 0xFFFFFFFF. Check value: crc32c("123456789") == 0xE3069283.
[[nodiscard]] std::uint32_t crc32c(std::span<const std::uint8_t> data) noexcept;

/// MAVLink's X.25 CRC accumulation step (CRC-16/MCRF4XX: poly 0x1021 reflected, init 0xFFFF,
/// no final xor). Check value over "123456789": 0x6F91.
[[nodiscard]] constexpr std::uint16_t crc16_x25_accumulate(std::uint8_t byte,
                                                           std::uint16_t crc) noexcept {
  auto tmp = static_cast<std::uint8_t>(byte ^ static_cast<std::uint8_t>(crc & 0xFFU));
  tmp = static_cast<std::uint8_t>(tmp ^ static_cast<std::uint8_t>(tmp << 4U));
  return static_cast<std::uint16_t>((crc >> 8U) ^ (static_cast<std::uint16_t>(tmp) << 8U) ^
                                    (static_cast<std::uint16_t>(tmp) << 3U) ^
                                    (static_cast<std::uint16_t>(tmp) >> 4U));
}

inline constexpr std::uint16_t kCrc16X25Init = 0xFFFF;

[[nodiscard]] constexpr std::uint16_t crc16_x25(std::span<const std::uint8_t> data,
                                                std::uint16_t crc = kCrc16X25Init) noexcept {
  for (const std::uint8_t b : data) crc = crc16_x25_accumulate(b, crc);
  return crc;
}

[[nodiscard]] constexpr std::uint16_t crc16_x25(std::string_view text,
                                                std::uint16_t crc = kCrc16X25Init) noexcept {
  for (const char c : text) crc = crc16_x25_accumulate(static_cast<std::uint8_t>(c), crc);
  return crc;
}

}  // namespace lins::pipeline
