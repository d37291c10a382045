// Parsers for the text goldens next to the real captures (test-only).
//  * xsens-go "*_output.golden": records separated by blank lines; each item is "Name(attrs):"
//    followed by indented "  value" or "  Key:value" lines.
//  * xsens-go "*_outputconfig.golden": "Name(attrs):" then "  Max" or "  <n> Hz".
//  * MT Manager decoded lines in the scottapotamas .md: "{(Name|Float|ENU, 16 bytes, (q0: 1, ...)),
//  ...}".
#pragma once

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "drivers/xsens/xbus_constants.hpp"

namespace lins::xsens::test {

struct GoldenItem {
  std::string name;                                     ///< e.g. "Acceleration(Float32)"
  std::vector<std::pair<std::string, std::string>> kv;  ///< key ("" when none) -> value text
  [[nodiscard]] std::string base() const { return name.substr(0, name.find('(')); }
  [[nodiscard]] const std::string& value(const std::string& key) const {
    for (const auto& [k, v] : kv) {
      if (k == key) return v;
    }
    static const std::string kEmpty;
    return kEmpty;
  }
};
using GoldenRecord = std::vector<GoldenItem>;

inline std::vector<GoldenRecord> parse_go_golden(const std::string& text) {
  std::vector<GoldenRecord> out;
  GoldenRecord cur;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) {
      if (!cur.empty()) out.push_back(std::move(cur));
      cur.clear();
    } else if (line.rfind("  ", 0) == 0 && !cur.empty()) {
      const std::string body = line.substr(2);
      const auto colon = body.find(':');
      // UTC times contain ':' but no key; keys are letters only.
      const bool keyed = colon != std::string::npos && body.find('-') != 4 && colon > 0 &&
                         std::isalpha(static_cast<unsigned char>(body[0])) != 0;
      cur.back().kv.emplace_back(keyed ? body.substr(0, colon) : "",
                                 keyed ? body.substr(colon + 1) : body);
    } else if (!line.empty() && line.back() == ':') {
      cur.push_back({line.substr(0, line.size() - 1), {}});
    }
  }
  if (!cur.empty()) out.push_back(std::move(cur));
  return out;
}

/// "2019-01-20T13:47:24.1219Z" -> fields (nanoseconds from the fraction).
inline std::optional<UtcTimeFields> parse_rfc3339(const std::string& s) {
  UtcTimeFields f;
  unsigned y = 0, mo = 0, d = 0, h = 0, mi = 0, sec = 0;
  if (std::sscanf(s.c_str(), "%4u-%2u-%2uT%2u:%2u:%2u", &y, &mo, &d, &h, &mi, &sec) != 6) {
    return std::nullopt;
  }
  f.year = static_cast<std::uint16_t>(y);
  f.month = static_cast<std::uint8_t>(mo);
  f.day = static_cast<std::uint8_t>(d);
  f.hour = static_cast<std::uint8_t>(h);
  f.minute = static_cast<std::uint8_t>(mi);
  f.second = static_cast<std::uint8_t>(sec);
  const auto dot = s.find('.');
  if (dot != std::string::npos) {
    std::uint32_t ns = 0;
    int digits = 0;
    for (std::size_t i = dot + 1; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]));
         ++i) {
      ns = ns * 10 + static_cast<std::uint32_t>(s[i] - '0');
      ++digits;
    }
    for (; digits < 9; ++digits) ns *= 10;
    f.nanoseconds = ns;
  }
  return f;
}

/// "00000001100000000000000000000111" -> 0x01800007.
inline std::uint32_t parse_bits(const std::string& s) {
  return static_cast<std::uint32_t>(std::strtoul(s.c_str(), nullptr, 2));
}

/// xsens-go item name -> XDI, e.g. "EulerAngles(EastNorthUp,FP1220)" -> 0x2035.
inline std::optional<std::uint16_t> go_name_to_xdi(const std::string& name) {
  const std::string base = name.substr(0, name.find('('));
  static const std::vector<std::pair<std::string, std::uint16_t>> kTypes{
      {"PacketCounter", xdi::kPacketCounter},
      {"SampleTimeFine", xdi::kSampleTimeFine},
      {"UTCTime", xdi::kUtcTime},
      {"StatusWord", xdi::kStatusWord},
      {"StatusByte", xdi::kStatusByte},
      {"EulerAngles", xdi::kEulerAngles},
      {"Acceleration", xdi::kAcceleration},
      {"DeltaV", xdi::kDeltaV},
      {"RateOfTurn", xdi::kRateOfTurn},
      {"DeltaQ", xdi::kDeltaQ},
      {"LatLon", xdi::kLatLon},
      {"AltitudeEllipsoid", xdi::kAltitudeEllipsoid},
      {"VelocityXYZ", xdi::kVelocityXyz},
      {"GNSSPVTData", xdi::kGnssPvtData},
      {"Quaternion", xdi::kQuaternion},
      {"FreeAcceleration", xdi::kFreeAcceleration}};
  std::optional<std::uint16_t> type;
  for (const auto& [n, t] : kTypes) {
    if (n == base) type = t;
  }
  if (!type) return std::nullopt;
  std::uint16_t x = *type;
  const auto has = [&](const char* attr) { return name.find(attr) != std::string::npos; };
  if (has("FP1220")) x |= 1;
  if (has("FP1632")) x |= 2;
  if (has("Float64")) x |= 3;
  if (has("NorthEastDown")) x |= 4;
  if (has("NorthWestUp")) x |= 8;
  return x;
}

}  // namespace lins::xsens::test
