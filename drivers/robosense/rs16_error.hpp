// Error values of the RS-LiDAR-16 decoders (errors are values in the hot path).
#pragma once

#include <cstdint>
#include <string_view>

namespace lins {

enum class Rs16Error : std::uint8_t {
  kWrongSize,         ///< payload is not 1248 bytes (runt or oversize)
  kWrongMagic,        ///< header is neither RS-16 MSOP nor DIFOP
  kHelios16pPacket,   ///< RS-Helios-16P MSOP (55 AA 05 5A): another product, not decoded as RS-16
  kCorruptTimestamp,  ///< a calendar field is out of range (month 0, ms >= 1000, ...)
  kNoValidBlocks,     ///< every block had a bad flag or azimuth
};

[[nodiscard]] constexpr std::string_view to_string(Rs16Error e) noexcept {
  switch (e) {
    case Rs16Error::kWrongSize:
      return "wrong size";
    case Rs16Error::kWrongMagic:
      return "wrong magic";
    case Rs16Error::kHelios16pPacket:
      return "RS-Helios-16P packet";
    case Rs16Error::kCorruptTimestamp:
      return "corrupt timestamp";
    case Rs16Error::kNoValidBlocks:
      return "no valid blocks";
  }
  return "unknown";
}

}  // namespace lins
