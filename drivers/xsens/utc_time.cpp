#include "drivers/xsens/utc_time.hpp"

#include <limits>

namespace lins::xsens {
namespace {

// Days since 1970-01-01 of a civil date (H. Hinnant's days_from_civil algorithm).
constexpr std::int64_t days_from_civil(std::int64_t y, unsigned m, unsigned d) noexcept {
  y -= m <= 2 ? 1 : 0;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const auto yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m > 2 ? m - 3 : m + 9) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

constexpr bool is_leap(unsigned y) noexcept {
  return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
}

constexpr unsigned days_in_month(unsigned y, unsigned m) noexcept {
  constexpr unsigned kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && is_leap(y) ? 29 : kDays[m - 1];
}

}  // namespace

std::optional<TimeNs> utc_fields_to_time_ns(const UtcTimeFields& f) noexcept {
  if (f.month < 1 || f.month > 12 || f.day < 1 || f.day > days_in_month(f.year, f.month) ||
      f.hour > 23 || f.minute > 59 || f.second > 60 || f.nanoseconds >= 1'000'000'000U) {
    return std::nullopt;
  }
  const std::int64_t days = days_from_civil(f.year, f.month, f.day);
  const std::int64_t secs = days * 86400 + f.hour * 3600 + f.minute * 60 + f.second;
  // TimeNs spans 1677-09-21 .. 2262-04-11: a year field beyond that (uint16 allows 65535) would
  // overflow the multiplication (found by fuzz_mtdata2).
  constexpr std::int64_t kMaxSecs = std::numeric_limits<TimeNs>::max() / kNsPerSec - 1;
  if (secs > kMaxSecs || secs < -kMaxSecs) {
    return std::nullopt;
  }
  return secs * kNsPerSec + static_cast<TimeNs>(f.nanoseconds);
}

UtcTimeFields time_ns_to_utc_fields(TimeNs t, std::uint8_t flags) noexcept {
  // civil_from_days (H. Hinnant), for t >= 0.
  const std::int64_t secs = t / kNsPerSec;
  const std::int64_t z = secs / 86400 + 719468;
  const std::int64_t era = z / 146097;
  const auto doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  const unsigned d = doy - (153 * mp + 2) / 5 + 1;
  const unsigned m = mp < 10 ? mp + 3 : mp - 9;
  const std::int64_t y = static_cast<std::int64_t>(yoe) + era * 400 + (m <= 2 ? 1 : 0);
  const std::int64_t sod = secs % 86400;
  UtcTimeFields f;
  f.nanoseconds = static_cast<std::uint32_t>(t % kNsPerSec);
  f.year = static_cast<std::uint16_t>(y);
  f.month = static_cast<std::uint8_t>(m);
  f.day = static_cast<std::uint8_t>(d);
  f.hour = static_cast<std::uint8_t>(sod / 3600);
  f.minute = static_cast<std::uint8_t>(sod / 60 % 60);
  f.second = static_cast<std::uint8_t>(sod % 60);
  f.flags = flags;
  return f;
}

}  // namespace lins::xsens
