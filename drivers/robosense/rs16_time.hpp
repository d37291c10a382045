// RoboSense calendar timestamps (wire-formats.md §2.3): 10 bytes year-2000, month, day, hour,
// minute, second, ms (uint16 BE), us (uint16 BE). Converted as UTC with our own timegm-style
// arithmetic: never the C library's local-time functions, so the result is host-TZ independent.
#pragma once

#include <cstddef>
#include <cstdint>

#include "drivers/robosense/rs16_error.hpp"
#include "lins/common/bytes.hpp"
#include "lins/common/expected.hpp"
#include "lins/common/time.hpp"

namespace lins {

struct Rs16CalendarTime {
  std::uint16_t year = 2000;  ///< full year (wire: year - 2000 in one byte, 2000..2255)
  std::uint8_t month = 1;
  std::uint8_t day = 1;
  std::uint8_t hour = 0;
  std::uint8_t minute = 0;
  std::uint8_t second = 0;
  std::uint16_t millisecond = 0;
  std::uint16_t microsecond = 0;
};

/// Days since 1970-01-01 of a proleptic Gregorian date (month 1..12, day 1..31).
[[nodiscard]] constexpr std::int64_t days_from_civil(std::int64_t y, unsigned month,
                                                     unsigned day) noexcept {
  // Shift the year to start in March so the leap day is the last day of the year.
  y -= month <= 2 ? 1 : 0;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const auto year_of_era = static_cast<unsigned>(y - era * 400);            // [0, 399]
  const unsigned month_from_march = month > 2 ? month - 3 : month + 9;      // [0, 11]
  const unsigned day_of_year = (153 * month_from_march + 2) / 5 + day - 1;  // [0, 365]
  const unsigned day_of_era =
      year_of_era * 365 + year_of_era / 4 - year_of_era / 100 + day_of_year;  // [0, 146096]
  return era * 146097 + static_cast<std::int64_t>(day_of_era) - 719468;
}

[[nodiscard]] constexpr bool is_leap_year(unsigned y) noexcept {
  return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
}

[[nodiscard]] constexpr unsigned days_in_month(unsigned y, unsigned month) noexcept {
  constexpr unsigned kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return month == 2 && is_leap_year(y) ? 29 : kDays[month - 1];
}

/// Reads the 10 raw fields at `offset` (the caller checked the length); no validation.
[[nodiscard]] Rs16CalendarTime read_rs16_calendar(ByteSpan buf, std::size_t offset) noexcept;

/// Writes the 10 bytes at `offset` (year must be 2000..2255).
void write_rs16_calendar(MutableByteSpan buf, std::size_t offset,
                         const Rs16CalendarTime& t) noexcept;

/// Range-checks every field and converts to ns since the UNIX epoch (UTC).
[[nodiscard]] Expected<TimeNs, Rs16Error> rs16_calendar_to_utc_ns(
    const Rs16CalendarTime& t) noexcept;

/// The calendar fields of `utc_ns` (truncated to whole microseconds, floor for negatives).
[[nodiscard]] Rs16CalendarTime rs16_calendar_from_utc_ns(TimeNs utc_ns) noexcept;

}  // namespace lins
