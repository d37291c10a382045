// Pure decoder of the VLP-16 position (telemetry) packet, UDP port 8308, 512 bytes
// (wire-formats.md §1.9): timestamp, PPS status and the NMEA sentence from the GPS input.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "drivers/velodyne/nmea.hpp"
#include "drivers/velodyne/vlp16_decoder.hpp"
#include "lins/common/bytes.hpp"
#include "lins/common/expected.hpp"

namespace lins {

enum class Vlp16PpsStatus : std::uint8_t {
  kAbsent = 0,
  kSynchronizing = 1,
  kLocked = 2,
  kError = 3,
  kInvalid = 0xFF,  ///< any other byte value
};

struct Vlp16PositionPacket {
  static constexpr std::size_t kMaxSentence = 128;
  std::uint32_t timestamp_us = 0;  ///< microseconds past the hour when the packet was assembled
  std::uint8_t pps_raw = 0;
  Vlp16PpsStatus pps = Vlp16PpsStatus::kAbsent;
  NmeaStatus nmea_status = NmeaStatus::kAbsent;
  NmeaFix nmea{};
  std::array<char, kMaxSentence> sentence{};  ///< the raw sentence without CR LF (not terminated)
  std::uint8_t sentence_length = 0;

  [[nodiscard]] std::string_view sentence_text() const noexcept {
    return {sentence.data(), sentence_length};
  }
};

/// Decodes a 512-byte position packet. A bad or absent NMEA sentence is reported in
/// nmea_status, not as an error: the timestamp and PPS state remain useful.
[[nodiscard]] Expected<Vlp16PositionPacket, Vlp16Error> decode_vlp16_position_packet(
    ByteSpan packet) noexcept;

}  // namespace lins
