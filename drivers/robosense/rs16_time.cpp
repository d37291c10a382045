#include "drivers/robosense/rs16_time.hpp"

#include "drivers/robosense/rs16_layout.hpp"

namespace lins {

namespace {

[[nodiscard]] constexpr std::int64_t floor_div(std::int64_t a, std::int64_t b) noexcept {
  const std::int64_t q = a / b;
  return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

struct CivilDate {
  std::int64_t year;
  unsigned month;
  unsigned day;
};

// Inverse of days_from_civil (same March-based era arithmetic).
[[nodiscard]] constexpr CivilDate civil_from_days(std::int64_t days) noexcept {
  days += 719468;
  const std::int64_t era = floor_div(days, 146097);
  const auto day_of_era = static_cast<unsigned>(days - era * 146097);  // [0, 146096]
  const unsigned year_of_era =
      (day_of_era - day_of_era / 1460 + day_of_era / 36524 - day_of_era / 146096) / 365;
  const unsigned day_of_year =
      day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);  // [0, 365]
  const unsigned month_from_march = (5 * day_of_year + 2) / 153;               // [0, 11]
  const unsigned day = day_of_year - (153 * month_from_march + 2) / 5 + 1;
  const unsigned month = month_from_march < 10 ? month_from_march + 3 : month_from_march - 9;
  const std::int64_t year = static_cast<std::int64_t>(year_of_era) + era * 400 + (month <= 2);
  return {year, month, day};
}

static_assert(days_from_civil(1970, 1, 1) == 0);
static_assert(days_from_civil(2000, 3, 1) == 11017);
static_assert(civil_from_days(11017).year == 2000 && civil_from_days(11017).month == 3);

}  // namespace

Rs16CalendarTime read_rs16_calendar(ByteSpan buf, std::size_t offset) noexcept {
  Rs16CalendarTime t;
  t.year = static_cast<std::uint16_t>(2000U + buf[offset + rs16::kTimeYear]);
  t.month = buf[offset + rs16::kTimeMonth];
  t.day = buf[offset + rs16::kTimeDay];
  t.hour = buf[offset + rs16::kTimeHour];
  t.minute = buf[offset + rs16::kTimeMinute];
  t.second = buf[offset + rs16::kTimeSecond];
  t.millisecond = load_be<std::uint16_t>(buf, offset + rs16::kTimeMillis);
  t.microsecond = load_be<std::uint16_t>(buf, offset + rs16::kTimeMicros);
  return t;
}

void write_rs16_calendar(MutableByteSpan buf, std::size_t offset,
                         const Rs16CalendarTime& t) noexcept {
  buf[offset + rs16::kTimeYear] = static_cast<std::uint8_t>(t.year - 2000U);
  buf[offset + rs16::kTimeMonth] = t.month;
  buf[offset + rs16::kTimeDay] = t.day;
  buf[offset + rs16::kTimeHour] = t.hour;
  buf[offset + rs16::kTimeMinute] = t.minute;
  buf[offset + rs16::kTimeSecond] = t.second;
  store_be<std::uint16_t>(buf, offset + rs16::kTimeMillis, t.millisecond);
  store_be<std::uint16_t>(buf, offset + rs16::kTimeMicros, t.microsecond);
}

Expected<TimeNs, Rs16Error> rs16_calendar_to_utc_ns(const Rs16CalendarTime& t) noexcept {
  const bool date_ok =
      t.month >= 1 && t.month <= 12 && t.day >= 1 && t.day <= days_in_month(t.year, t.month);
  // Second 60 is a leap second; like timegm it maps onto the next minute's second 0.
  const bool time_ok = t.hour <= 23 && t.minute <= 59 && t.second <= 60 && t.millisecond <= 999 &&
                       t.microsecond <= 999;
  if (!date_ok || !time_ok) {
    return Unexpected{Rs16Error::kCorruptTimestamp};
  }
  const std::int64_t days = days_from_civil(t.year, t.month, t.day);
  const std::int64_t seconds = days * 86'400 + std::int64_t{t.hour} * 3'600 +
                               std::int64_t{t.minute} * 60 + std::int64_t{t.second};
  return seconds * kNsPerSec + t.millisecond * kNsPerMs + t.microsecond * kNsPerUs;
}

Rs16CalendarTime rs16_calendar_from_utc_ns(TimeNs utc_ns) noexcept {
  const std::int64_t total_us = floor_div(utc_ns, kNsPerUs);
  const std::int64_t seconds = floor_div(total_us, 1'000'000);
  const std::int64_t sub_us = total_us - seconds * 1'000'000;
  const std::int64_t days = floor_div(seconds, 86'400);
  const std::int64_t second_of_day = seconds - days * 86'400;
  const CivilDate date = civil_from_days(days);
  Rs16CalendarTime t;
  t.year = static_cast<std::uint16_t>(date.year);
  t.month = static_cast<std::uint8_t>(date.month);
  t.day = static_cast<std::uint8_t>(date.day);
  t.hour = static_cast<std::uint8_t>(second_of_day / 3'600);
  t.minute = static_cast<std::uint8_t>(second_of_day / 60 % 60);
  t.second = static_cast<std::uint8_t>(second_of_day % 60);
  t.millisecond = static_cast<std::uint16_t>(sub_us / 1'000);
  t.microsecond = static_cast<std::uint16_t>(sub_us % 1'000);
  return t;
}

}  // namespace lins
