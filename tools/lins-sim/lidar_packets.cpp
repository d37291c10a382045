#include "tools/lins-sim/lidar_packets.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "drivers/robosense/rs16_encoder.hpp"
#include "drivers/velodyne/vlp16_encoder.hpp"
#include "lins/common/angles.hpp"

namespace lins::sim {
namespace {

struct Civil {
  int year, month, day, hour, minute, second;
};

// Days since 1970-01-01 to a proleptic Gregorian date (H. Hinnant's algorithm).
Civil civil_from_unix(std::int64_t secs) {
  std::int64_t days = secs / 86400;
  std::int64_t rem = secs % 86400;
  if (rem < 0) {
    rem += 86400;
    --days;
  }
  days += 719468;
  const std::int64_t era = (days >= 0 ? days : days - 146096) / 146097;
  const std::int64_t doe = days - era * 146097;
  const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const std::int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const std::int64_t mp = (5 * doy + 2) / 153;
  const std::int64_t d = doy - (153 * mp + 2) / 5 + 1;
  const std::int64_t m = mp < 10 ? mp + 3 : mp - 9;
  const std::int64_t y = yoe + era * 400 + (m <= 2 ? 1 : 0);
  return {static_cast<int>(y),
          static_cast<int>(m),
          static_cast<int>(d),
          static_cast<int>(rem / 3600),
          static_cast<int>(rem % 3600 / 60),
          static_cast<int>(rem % 60)};
}

std::uint16_t azimuth_cdeg(double deg) noexcept {
  auto v = static_cast<std::int64_t>(std::llround(deg * 100.0)) % 36000;
  if (v < 0) v += 36000;
  return static_cast<std::uint16_t>(v);
}

void fill_vlp16(const LidarScanner& scanner, LidarPacket& out) {
  const LidarSensorSpec& spec = scanner.spec();
  Vlp16PacketSpec p;
  p.timestamp_us = micros_past_hour(out.stamp);
  p.return_mode = spec.dual ? vlp16_layout::kReturnDual : vlp16_layout::kReturnStrongest;
  p.product_id = spec.model == LidarModel::kVlp16HiRes ? vlp16_layout::kProductPuckHiRes
                                                       : vlp16_layout::kProductVlp16;
  for (std::size_t b = 0; b < 12; ++b) {
    // Single: block b holds sequences 2b, 2b+1. Dual: blocks 2k (last) and 2k+1 (strongest, or
    // the second return when the strongest is the last) both hold sequences 2k, 2k+1.
    const std::size_t s0 = spec.dual ? (b / 2) * 2 : 2 * b;
    p.azimuth_cdeg[b] = azimuth_cdeg(out.sequences[s0].azimuth_deg);
    for (std::size_t r = 0; r < 32; ++r) {
      const FiringSequence& seq = out.sequences[s0 + r / 16];
      const std::size_t laser = r % 16;
      const LaserReturn& ret = !spec.dual     ? seq.strongest(laser)
                               : (b % 2 == 0) ? seq.last[laser]
                                              : seq.second_return(laser);
      p.distance_raw[b][r] = quantize_range(ret.range, spec.distance_unit_m);
      p.reflectivity[b][r] = p.distance_raw[b][r] != 0 ? ret.intensity : 0;
    }
  }
  const auto bytes = encode_vlp16_data_packet(p);
  std::copy(bytes.begin(), bytes.end(), out.bytes.begin());
  out.size = bytes.size();
}

void fill_rs16(const LidarScanner& scanner, LidarPacket& out) {
  const LidarSensorSpec& spec = scanner.spec();
  Rs16MsopSpec p;
  p.stamp_utc_ns = out.stamp;
  for (std::size_t b = 0; b < 12; ++b) {
    // Single: block b holds sequences 2b, 2b+1. Dual: block b holds sequence b, records 0..15
    // the strongest and 16..31 the last return.
    const std::size_t s0 = spec.dual ? b : 2 * b;
    p.azimuth_cdeg[b] = azimuth_cdeg(out.sequences[s0].azimuth_deg);
    for (std::size_t r = 0; r < 32; ++r) {
      const std::size_t laser = r % 16;
      const FiringSequence& seq = out.sequences[spec.dual ? s0 : s0 + r / 16];
      const LaserReturn& ret = !spec.dual ? seq.strongest(laser)
                               : r < 16   ? seq.strongest(laser)
                                          : seq.last[laser];
      p.distance_raw[b][r] = quantize_range(ret.range, spec.distance_unit_m);
      p.reflectivity[b][r] = p.distance_raw[b][r] != 0 ? ret.intensity : 0;
    }
  }
  const auto bytes = encode_rs16_msop(p);
  std::copy(bytes.begin(), bytes.end(), out.bytes.begin());
  out.size = bytes.size();
}

}  // namespace

std::uint32_t micros_past_hour(TimeNs t) noexcept {
  const TimeNs us = t / kNsPerUs;
  return static_cast<std::uint32_t>(us % 3'600'000'000LL);
}

std::uint16_t quantize_range(double range, double unit) noexcept {
  if (range <= 0.0) return 0;
  const double raw = std::round(range / unit);
  return static_cast<std::uint16_t>(std::clamp(raw, 1.0, 65535.0));
}

void build_data_packet(LidarScanner& scanner, std::uint64_t index, TimeNs first_firing,
                       LidarPacket& out, TimeNs clock_offset) {
  const LidarSensorSpec& spec = scanner.spec();
  out.index = index;
  out.first_firing = first_firing;
  out.stamp = first_firing + clock_offset;
  out.sequence_count = static_cast<std::size_t>(spec.sequences_per_packet);
  scanner.reseed(index);
  for (std::size_t s = 0; s < out.sequence_count; ++s) {
    out.sequences[s] = scanner.fire(first_firing + static_cast<TimeNs>(s) * spec.sequence_ns);
  }
  if (spec.model == LidarModel::kRs16) {
    fill_rs16(scanner, out);
  } else {
    fill_vlp16(scanner, out);
  }
}

std::string gprmc_sentence(std::int64_t utc_second, double lat_deg, double lon_deg,
                           double speed_mps, double course_deg) {
  const Civil c = civil_from_unix(utc_second);
  const double alat = std::abs(lat_deg);
  const double alon = std::abs(lon_deg);
  const int lat_d = static_cast<int>(alat);
  const int lon_d = static_cast<int>(alon);
  char body[160];
  std::snprintf(body, sizeof body,
                "GPRMC,%02d%02d%02d,A,%02d%07.4f,%c,%03d%07.4f,%c,%05.1f,%05.1f,%02d%02d%02d,,,A",
                c.hour, c.minute, c.second, lat_d, (alat - lat_d) * 60.0, lat_deg >= 0 ? 'N' : 'S',
                lon_d, (alon - lon_d) * 60.0, lon_deg >= 0 ? 'E' : 'W', speed_mps * 1.943844,
                course_deg, c.day, c.month, c.year % 100);
  return make_nmea_sentence(body);
}

std::array<std::uint8_t, 512> build_position_packet(TimeNs send_time, std::int64_t utc_second,
                                                    double lat_deg, double lon_deg,
                                                    double speed_mps, double course_deg) {
  constexpr std::uint8_t kPpsLocked = 2;
  return encode_vlp16_position_packet(
      micros_past_hour(send_time), kPpsLocked,
      gprmc_sentence(utc_second, lat_deg, lon_deg, speed_mps, course_deg));
}

std::array<std::uint8_t, 1248> build_difop_packet(const LidarSensorSpec& spec, TimeNs t) {
  Rs16DifopSpec d;
  d.rpm = static_cast<std::uint16_t>(std::lround(spec.rpm));
  d.lidar_ip = spec.sensor_ip;
  d.dest_ip = spec.host_ip;
  d.msop_port = spec.data_port;
  d.difop_port = spec.aux_port;
  d.return_mode = spec.dual ? rs16::kReturnModeDual : rs16::kReturnModeStrongest;
  d.utc_ns = t;
  for (std::size_t i = 0; i < 16; ++i) d.vertical_angles_deg[i] = spec.elevation_rad[i] * kRadToDeg;
  return encode_rs16_difop(d);
}

}  // namespace lins::sim
