// Minimal NMEA 0183 sentence parser for the VLP-16 position packet (wire-formats.md §1.9):
// $--RMC (UTC time, date, validity, latitude/longitude) and $--GGA (time, position, fix quality).
// Checksum (XOR between '$' and '*') validated. No allocation.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "lins/common/time.hpp"

namespace lins {

enum class NmeaStatus : std::uint8_t {
  kAbsent,  ///< no sentence (empty field): normal without a GPS receiver
  kOk,
  kBadChecksum,      ///< checksum present but wrong
  kMissingChecksum,  ///< no "*hh" suffix
  kMalformed,        ///< not "$...", bad characters or unparsable fields
  kUnsupported,      ///< a valid sentence other than RMC / GGA
};

enum class NmeaSentence : std::uint8_t { kNone, kRmc, kGga };

struct NmeaFix {
  NmeaSentence sentence = NmeaSentence::kNone;
  bool valid = false;  ///< RMC status 'A', or GGA fix quality > 0
  bool has_time = false;
  bool has_date = false;  ///< RMC only
  bool has_position = false;
  std::uint8_t hour = 0;
  std::uint8_t minute = 0;
  std::uint8_t second = 0;
  std::uint32_t microsecond = 0;
  std::uint16_t year = 0;  ///< four digits (two-digit years < 80 are 20xx)
  std::uint8_t month = 0;
  std::uint8_t day = 0;
  std::uint8_t fix_quality = 0;  ///< GGA only
  double latitude_deg = 0.0;     ///< positive north
  double longitude_deg = 0.0;    ///< positive east

  /// Nanoseconds since the UNIX epoch when both date and time are present.
  [[nodiscard]] std::optional<TimeNs> utc_time_ns() const noexcept;
};

struct NmeaParseResult {
  NmeaStatus status = NmeaStatus::kAbsent;
  NmeaFix fix{};
};

/// Parses one sentence ("$GPRMC,...*hh", optional trailing CR LF).
[[nodiscard]] NmeaParseResult parse_nmea_sentence(std::string_view sentence) noexcept;

}  // namespace lins
