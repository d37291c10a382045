#include "drivers/velodyne/nmea.hpp"

#include <array>
#include <charconv>
#include <cstddef>

namespace lins {
namespace {

constexpr std::size_t kMaxFields = 24;

struct Fields {
  std::array<std::string_view, kMaxFields> f{};
  std::size_t n = 0;
  [[nodiscard]] std::string_view operator[](std::size_t i) const noexcept {
    return i < n ? f[i] : std::string_view{};
  }
};

Fields split_fields(std::string_view body) noexcept {
  Fields out;
  std::size_t start = 0;
  while (out.n < kMaxFields) {
    const std::size_t comma = body.find(',', start);
    out.f[out.n++] = body.substr(start, comma == std::string_view::npos ? comma : comma - start);
    if (comma == std::string_view::npos) {
      break;
    }
    start = comma + 1;
  }
  return out;
}

int hex_value(char c) noexcept {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

template <typename T>
bool parse_number(std::string_view s, T& out) noexcept {
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc{} && r.ptr == s.data() + s.size();
}

bool two_digits(std::string_view s, std::size_t at, std::uint8_t& out) noexcept {
  if (at + 2 > s.size() || s[at] < '0' || s[at] > '9' || s[at + 1] < '0' || s[at + 1] > '9') {
    return false;
  }
  out = static_cast<std::uint8_t>((s[at] - '0') * 10 + (s[at + 1] - '0'));
  return true;
}

/// hhmmss[.sss]
bool parse_time(std::string_view s, NmeaFix& fix) noexcept {
  if (!two_digits(s, 0, fix.hour) || !two_digits(s, 2, fix.minute) ||
      !two_digits(s, 4, fix.second) || fix.hour > 23 || fix.minute > 59 || fix.second > 60) {
    return false;
  }
  fix.microsecond = 0;
  if (s.size() > 6) {
    if (s[6] != '.' || s.size() > 13) return false;
    std::uint32_t scale = 100'000;
    for (std::size_t i = 7; i < s.size(); ++i, scale /= 10) {
      if (s[i] < '0' || s[i] > '9') return false;
      fix.microsecond += static_cast<std::uint32_t>(s[i] - '0') * scale;
    }
  }
  return fix.has_time = true;
}

/// ddmmyy
bool parse_date(std::string_view s, NmeaFix& fix) noexcept {
  std::uint8_t yy = 0;
  if (s.size() != 6 || !two_digits(s, 0, fix.day) || !two_digits(s, 2, fix.month) ||
      !two_digits(s, 4, yy) || fix.day < 1 || fix.day > 31 || fix.month < 1 || fix.month > 12) {
    return false;
  }
  fix.year = static_cast<std::uint16_t>(yy < 80 ? 2000 + yy : 1900 + yy);
  return fix.has_date = true;
}

/// (d)ddmm.mmmm + hemisphere -> signed degrees.
bool parse_angle(std::string_view value, std::string_view hemi, std::size_t degree_digits,
                 char negative, char positive, double& out) noexcept {
  if (value.size() < degree_digits + 2 || hemi.size() != 1) return false;
  int degrees = 0;
  double minutes = 0.0;
  if (!parse_number(value.substr(0, degree_digits), degrees) ||
      !parse_number(value.substr(degree_digits), minutes) || minutes < 0.0 || minutes >= 60.0) {
    return false;
  }
  if (hemi[0] != negative && hemi[0] != positive) return false;
  out = (degrees + minutes / 60.0) * (hemi[0] == negative ? -1.0 : 1.0);
  return true;
}

bool parse_position(const Fields& f, std::size_t lat_at, NmeaFix& fix) noexcept {
  if (f[lat_at].empty() && f[lat_at + 2].empty()) return true;  // no fix: fields empty
  fix.has_position = parse_angle(f[lat_at], f[lat_at + 1], 2, 'S', 'N', fix.latitude_deg) &&
                     parse_angle(f[lat_at + 2], f[lat_at + 3], 3, 'W', 'E', fix.longitude_deg);
  return fix.has_position && fix.latitude_deg >= -90.0 && fix.latitude_deg <= 90.0 &&
         fix.longitude_deg >= -180.0 && fix.longitude_deg <= 180.0;
}

// $--RMC,hhmmss.ss,A,llll.ll,a,yyyyy.yy,a,speed,course,ddmmyy,magvar,E[,mode]
NmeaStatus parse_rmc(const Fields& f, NmeaFix& fix) noexcept {
  fix.sentence = NmeaSentence::kRmc;
  if (f.n < 10 || (f[2] != "A" && f[2] != "V")) return NmeaStatus::kMalformed;
  fix.valid = f[2] == "A";
  if ((!f[1].empty() && !parse_time(f[1], fix)) || (!f[9].empty() && !parse_date(f[9], fix)) ||
      !parse_position(f, 3, fix)) {
    return NmeaStatus::kMalformed;
  }
  return NmeaStatus::kOk;
}

// $--GGA,hhmmss.ss,llll.ll,a,yyyyy.yy,a,quality,sats,hdop,alt,M,geoid,M,age,station
NmeaStatus parse_gga(const Fields& f, NmeaFix& fix) noexcept {
  fix.sentence = NmeaSentence::kGga;
  if (f.n < 7 || !parse_number(f[6], fix.fix_quality)) return NmeaStatus::kMalformed;
  fix.valid = fix.fix_quality > 0;
  if ((!f[1].empty() && !parse_time(f[1], fix)) || !parse_position(f, 2, fix)) {
    return NmeaStatus::kMalformed;
  }
  return NmeaStatus::kOk;
}

/// Days from 1970-01-01 to a civil date (proleptic Gregorian), H. Hinnant's algorithm.
std::int64_t days_from_civil(int y, unsigned m, unsigned d) noexcept {
  y -= m <= 2 ? 1 : 0;
  const int era = (y >= 0 ? y : y - 399) / 400;
  const auto yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m > 2 ? m - 3 : m + 9) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return static_cast<std::int64_t>(era) * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

}  // namespace

std::optional<TimeNs> NmeaFix::utc_time_ns() const noexcept {
  if (!has_date || !has_time) return std::nullopt;
  const std::int64_t days = days_from_civil(year, month, day);
  const std::int64_t secs = days * 86400 + hour * 3600 + minute * 60 + second;
  return secs * kNsPerSec + static_cast<TimeNs>(microsecond) * kNsPerUs;
}

NmeaParseResult parse_nmea_sentence(std::string_view s) noexcept {
  NmeaParseResult result;
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.remove_suffix(1);
  if (s.empty()) return result;
  result.status = NmeaStatus::kMalformed;
  if (s.front() != '$') return result;
  std::uint8_t sum = 0;
  std::size_t star = std::string_view::npos;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const char c = s[i];
    if (c < 0x20 || c > 0x7E) return result;
    if (c == '*') {
      star = i;
      break;
    }
    sum = static_cast<std::uint8_t>(sum ^ static_cast<std::uint8_t>(c));
  }
  if (star == std::string_view::npos) {
    result.status = NmeaStatus::kMissingChecksum;
    return result;
  }
  if (star + 3 != s.size() || hex_value(s[star + 1]) < 0 || hex_value(s[star + 2]) < 0) {
    return result;
  }
  if (hex_value(s[star + 1]) * 16 + hex_value(s[star + 2]) != sum) {
    result.status = NmeaStatus::kBadChecksum;
    return result;
  }
  const Fields fields = split_fields(s.substr(1, star - 1));
  const std::string_view tag = fields[0];
  if (tag.size() != 5) return result;
  const std::string_view type = tag.substr(2);
  if (type == "RMC") {
    result.status = parse_rmc(fields, result.fix);
  } else if (type == "GGA") {
    result.status = parse_gga(fields, result.fix);
  } else {
    result.status = NmeaStatus::kUnsupported;
  }
  return result;
}

}  // namespace lins
