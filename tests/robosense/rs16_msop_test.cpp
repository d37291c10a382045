// MSOP decoding through the encoder: single and dual round trips against an independent model
// of a lidar spinning at a constant rate, byte order, header fields and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include "drivers/robosense/rs16_msop.hpp"
#include "drivers/robosense/rs16_encoder.hpp"
#include "drivers/robosense/rs16_time.hpp"
#include "tests/robosense/rs16_test_scene.hpp"
#include "tests/support/alloc_counter.hpp"

namespace lins {
namespace {

constexpr TimeNs kStamp = 1'547'992'044'121'900LL * kNsPerUs;
constexpr double kRx = 0.03825;

Rs16Calibration calibration_with_mode(std::uint8_t mode_byte) {
  Rs16Calibration cal;
  Rs16DifopSpec spec;
  spec.return_mode = mode_byte;
  const auto info = decode_rs16_difop(encode_rs16_difop(spec));
  EXPECT_TRUE(info.has_value());
  cal.apply_difop(info.value());
  return cal;
}

struct Expected3 {
  double x, y, z;
};

// The sensor model of §2.9, written from the spec independently of the decoder.
Expected3 model_xyz(double d, double elevation_deg, double azimuth_cdeg) {
  const double w = elevation_deg * std::numbers::pi / 180.0;
  const double a = azimuth_cdeg * std::numbers::pi / 18000.0;
  return {(d * std::cos(w) + kRx) * std::cos(a), -(d * std::cos(w) + kRx) * std::sin(a),
          d * std::sin(w)};
}

TEST(RobosenseMsop, SingleReturnRoundTrip) {
  // 40 cdeg per 111 us block: the true azimuth of a firing at time t is 1000 + 40 t / 111 us.
  const auto spec = test::rs16_spinning_spec(kStamp, 1000, 40);
  const auto packet = encode_rs16_msop(spec);
  const Rs16Calibration cal;
  PacketPoints out;
  const auto res = decode_rs16_msop(packet, cal, Rs16DecodeOptions{}, out);
  ASSERT_TRUE(res.has_value()) << to_string(res.error());
  ASSERT_EQ(out.count, 384);
  EXPECT_EQ(out.model, LidarModel::kRs16);
  EXPECT_EQ(out.stamp.kind, LidarStamp::Kind::kUtcNs);
  EXPECT_EQ(out.stamp.utc_ns, kStamp);
  EXPECT_EQ(out.bad_blocks, 0);
  EXPECT_EQ(out.filtered_points, 0);
  EXPECT_EQ(out.first_azimuth_cdeg, 1000);
  EXPECT_EQ(out.last_azimuth_cdeg, 1000 + 11 * 40);
  EXPECT_EQ(out.duration_ns, 24U * 55'500U);
  EXPECT_FLOAT_EQ(res->temperature_c, 31.5F);
  EXPECT_TRUE(res->tail_ok);
  for (std::size_t b = 0; b < 12; ++b) {
    for (std::size_t r = 0; r < 32; ++r) {
      const LidarPoint& p = out.points[b * 32 + r];
      // Manual Appendix A, 1-based: 55.5 us (sequence - 1) + 2.8 us (data - 1).
      const std::size_t sequence = 2 * b + r / 16;  // single return: two sequences per block
      const double t_us = 55.5 * static_cast<double>(sequence) + 2.8 * static_cast<double>(r % 16);
      EXPECT_EQ(p.time_ns, std::lround(t_us * 1000.0)) << b << "," << r;
      const double az = 1000.0 + 40.0 * t_us / 111.0;
      const double d = 0.005 * spec.distance_raw[b][r];
      const auto e = model_xyz(d, rs16::kNominalVerticalDeg[r % 16], az);
      // Last block uses the nominal 600 rpm step (39.96 cdeg): <= 0.04 cdeg off the model.
      EXPECT_NEAR(p.x, e.x, 2e-4) << b << "," << r;
      EXPECT_NEAR(p.y, e.y, 2e-4) << b << "," << r;
      EXPECT_NEAR(p.z, e.z, 1e-5) << b << "," << r;
      EXPECT_FLOAT_EQ(p.range, static_cast<float>(d));
      EXPECT_EQ(p.azimuth_cdeg, std::lround(az));
      EXPECT_FLOAT_EQ(p.intensity, spec.reflectivity[b][r]);
      EXPECT_EQ(p.ring, Rs16Calibration{}.ring(r % 16));
      EXPECT_EQ(p.return_flags, kReturnStrongest);
    }
  }
  EXPECT_FALSE(res->calibration_from_difop);
}

TEST(RobosenseMsop, DualReturnRoundTrip) {
  // Dual: one 55.5 us sequence per block; 20 cdeg per block.
  auto spec = test::rs16_spinning_spec(kStamp, 35900, 20);  // wraps through 0 at block 5
  for (std::size_t b = 0; b < 12; ++b) {
    for (std::size_t ch = 0; ch < 16; ++ch) {
      // Channels 0..3 identical returns; the others a farther second return.
      spec.distance_raw[b][ch + 16] =
          ch < 4 ? spec.distance_raw[b][ch]
                 : static_cast<std::uint16_t>(spec.distance_raw[b][ch] + 500);
      spec.reflectivity[b][ch + 16] = ch < 4 ? spec.reflectivity[b][ch] : 7;
    }
  }
  const Rs16Calibration cal = calibration_with_mode(rs16::kReturnModeDual);
  ASSERT_TRUE(cal.dual_return());
  PacketPoints out;
  const auto res = decode_rs16_msop(encode_rs16_msop(spec), cal, Rs16DecodeOptions{}, out);
  ASSERT_TRUE(res.has_value());
  EXPECT_TRUE(res->difop_seen);
  EXPECT_EQ(out.return_mode, ReturnMode::kDual);
  EXPECT_EQ(out.duration_ns, 12U * 55'500U);
  ASSERT_EQ(out.count, 12 * (4 + 2 * 12));
  std::size_t i = 0;
  for (std::size_t b = 0; b < 12; ++b) {
    for (std::size_t ch = 0; ch < 16; ++ch) {
      const double t_us = 55.5 * static_cast<double>(b) + 2.8 * static_cast<double>(ch);
      const double az = std::fmod(35900.0 + 20.0 * t_us / 55.5, 36000.0);
      const int returns = ch < 4 ? 1 : 2;
      for (int k = 0; k < returns; ++k) {
        const LidarPoint& p = out.points[i++];
        EXPECT_EQ(p.time_ns, std::lround(t_us * 1000.0));
        const std::size_t rec = ch + (k == 1 ? 16 : 0);
        const double d = 0.005 * spec.distance_raw[b][rec];
        const auto e = model_xyz(d, rs16::kNominalVerticalDeg[ch], az);
        EXPECT_NEAR(p.x, e.x, 2e-4) << b << "," << ch;
        EXPECT_NEAR(p.y, e.y, 2e-4) << b << "," << ch;
        EXPECT_NEAR(p.z, e.z, 1e-5);
        EXPECT_EQ(p.azimuth_cdeg, std::lround(az) % 36000) << b << "," << ch;
        const std::uint8_t flags = returns == 1 ? (kReturnStrongest | kReturnLast)
                                   : k == 0     ? kReturnStrongest
                                                : kReturnLast;
        EXPECT_EQ(p.return_flags, flags);
        EXPECT_FLOAT_EQ(p.intensity, spec.reflectivity[b][rec]);
      }
    }
  }
}

TEST(RobosenseMsop, FieldsAreBigEndian) {
  // Manual examples: azimuth 00 44 = 0.68 deg, distance 06 42 = 1602 = 8.01 m at 0.5 cm.
  // Read little-endian they would be 174.08 deg and 84.51 m.
  Rs16MsopSpec spec = test::rs16_spinning_spec(kStamp, 68, 40);
  spec.distance_raw[0][0] = 0x0642;
  const auto packet = encode_rs16_msop(spec);
  ASSERT_EQ(packet[42 + 2], 0x00);
  ASSERT_EQ(packet[42 + 3], 0x44);
  ASSERT_EQ(packet[42 + 4], 0x06);
  ASSERT_EQ(packet[42 + 5], 0x42);
  PacketPoints out;
  ASSERT_TRUE(decode_rs16_msop(packet, Rs16Calibration{}, Rs16DecodeOptions{}, out).has_value());
  EXPECT_EQ(out.first_azimuth_cdeg, 68);
  EXPECT_EQ(out.points[0].azimuth_cdeg, 68);
  EXPECT_FLOAT_EQ(out.points[0].range, 8.01F);
}

TEST(RobosenseMsop, OneCentimetreResolutionDoublesRange) {
  Rs16MsopSpec spec = test::rs16_spinning_spec(kStamp, 0, 40);
  spec.distance_raw[0][0] = 1602;
  Rs16Calibration cal;
  ASSERT_TRUE(cal.set_distance_resolution(0.01));
  PacketPoints out;
  ASSERT_TRUE(decode_rs16_msop(encode_rs16_msop(spec), cal, Rs16DecodeOptions{}, out).has_value());
  EXPECT_FLOAT_EQ(out.points[0].range, 16.02F);
}

TEST(RobosenseMsop, TemperatureIsSignMagnitude) {
  auto packet = encode_rs16_msop(test::rs16_spinning_spec(kStamp, 0, 40));
  PacketPoints out;
  packet[38] = 0x80;
  packet[39] = 0x01;
  auto res = decode_rs16_msop(packet, Rs16Calibration{}, Rs16DecodeOptions{}, out);
  ASSERT_TRUE(res.has_value());
  EXPECT_FLOAT_EQ(res->temperature_c, 3.0F);
  packet[38] = 0x00;
  packet[39] = 0x81;
  res = decode_rs16_msop(packet, Rs16Calibration{}, Rs16DecodeOptions{}, out);
  ASSERT_TRUE(res.has_value());
  EXPECT_FLOAT_EQ(res->temperature_c, -2.0F);
  // Encoder writes the same bytes.
  EXPECT_EQ(encode_rs16_temperature(3.0F), (std::array<std::uint8_t, 2>{0x80, 0x01}));
  EXPECT_EQ(encode_rs16_temperature(-2.0F), (std::array<std::uint8_t, 2>{0x00, 0x81}));
}

TEST(RobosenseMsop, HeaderTimestampWorkedExample) {
  auto packet = encode_rs16_msop(test::rs16_spinning_spec(0, 0, 40));
  const std::array<std::uint8_t, 10> bytes{0x13, 0x01, 0x14, 0x0D, 0x2F,
                                           0x18, 0x00, 0x79, 0x03, 0x84};
  std::copy(bytes.begin(), bytes.end(), packet.begin() + 20);
  PacketPoints out;
  ASSERT_TRUE(decode_rs16_msop(packet, Rs16Calibration{}, Rs16DecodeOptions{}, out).has_value());
  EXPECT_EQ(out.stamp.utc_ns, 1'547'992'044'121'900LL * kNsPerUs);
  // The encoder produces exactly these bytes for that time.
  const auto encoded = encode_rs16_msop(test::rs16_spinning_spec(kStamp, 0, 40));
  EXPECT_TRUE(std::equal(bytes.begin(), bytes.end(), encoded.begin() + 20));
}

TEST(RobosenseMsop, StampsIncreaseAcrossCalendarRollovers) {
  // 2019-12-31 23:59:59.995 UTC: the next packets roll second, minute, hour, day, month, year.
  const TimeNs start = (days_from_civil(2020, 1, 1) * 86'400 - 1) * kNsPerSec + 995 * kNsPerMs;
  PacketPoints out;
  TimeNs previous = 0;
  for (int i = 0; i < 8; ++i) {
    const TimeNs t = start + i * 1'332 * kNsPerUs;
    const auto packet = encode_rs16_msop(test::rs16_spinning_spec(t, 0, 40));
    ASSERT_TRUE(decode_rs16_msop(packet, Rs16Calibration{}, {}, out).has_value()) << i;
    EXPECT_EQ(out.stamp.utc_ns, t);
    EXPECT_EQ(out.stamp.us_past_hour, static_cast<std::uint32_t>((t % kNsPerHour) / kNsPerUs));
    EXPECT_GT(out.stamp.utc_ns, previous);
    previous = out.stamp.utc_ns;
  }
  EXPECT_EQ(rs16_calendar_from_utc_ns(previous).year, 2020);
}

TEST(RobosenseMsop, NominalStepFollowsDifopRpm) {
  Rs16Calibration cal;
  Rs16DifopSpec difop;
  difop.rpm = 300;
  cal.apply_difop(decode_rs16_difop(encode_rs16_difop(difop)).value());
  PacketPoints out;
  const auto packet = encode_rs16_msop(test::rs16_spinning_spec(kStamp, 1000, 20));
  ASSERT_TRUE(decode_rs16_msop(packet, cal, {}, out).has_value());
  // Last block: nominal step at 300 rpm = 19.98 cdeg per 111 us, half of it for sequence 2.
  EXPECT_EQ(out.points[11 * 32 + 16].azimuth_cdeg, std::lround(1220 + 9.99));
  EXPECT_EQ(out.points[11 * 32 + 16].azimuth_cdeg, 1230);
}

TEST(RobosenseMsop, FovGapUsesNominalStep) {
  auto spec = test::rs16_spinning_spec(kStamp, 1000, 40);
  for (std::size_t b = 6; b < 12; ++b) {
    spec.azimuth_cdeg[b] = static_cast<std::uint16_t>(spec.azimuth_cdeg[b] + 9000);  // 90 deg gap
  }
  PacketPoints out;
  ASSERT_TRUE(decode_rs16_msop(encode_rs16_msop(spec), Rs16Calibration{}, {}, out).has_value());
  // Block 5 -> 6 jumps 90 deg: block 5's second sequence is half a nominal step on.
  EXPECT_EQ(out.points[5 * 32 + 16].azimuth_cdeg, std::lround(1200 + 39.96 * 0.5));
  EXPECT_EQ(out.points[4 * 32 + 16].azimuth_cdeg, 1160 + 20);
  EXPECT_EQ(out.points[6 * 32].azimuth_cdeg, 1240 + 9000);
}

TEST(RobosenseMsop, LegacyTimingVariant) {
  const auto spec = test::rs16_spinning_spec(kStamp, 1000, 40);
  Rs16DecodeOptions opt;
  opt.timing = Rs16Timing::kLegacy;
  PacketPoints out;
  ASSERT_TRUE(decode_rs16_msop(encode_rs16_msop(spec), Rs16Calibration{}, opt, out).has_value());
  EXPECT_EQ(out.points[31].time_ns, 50'000 + 15 * 3'000);
  EXPECT_EQ(out.points[11 * 32 + 31].time_ns, 23 * 50'000 + 15 * 3'000);
  EXPECT_EQ(out.duration_ns, 24U * 50'000U);
  // Block 0 second sequence at 50/100 of the 40 cdeg step.
  EXPECT_EQ(out.points[16].azimuth_cdeg, 1020);
}

TEST(RobosenseMsop, LastReturnModeFlagsPoints) {
  const Rs16Calibration cal = calibration_with_mode(rs16::kReturnModeLast);
  PacketPoints out;
  ASSERT_TRUE(
      decode_rs16_msop(encode_rs16_msop(test::rs16_spinning_spec(kStamp, 0, 40)), cal, {}, out)
          .has_value());
  EXPECT_EQ(out.return_mode, ReturnMode::kLast);
  EXPECT_EQ(out.points[100].return_flags, kReturnLast);
  EXPECT_EQ(out.count, 384);
}

TEST(RobosenseMsop, MsopBeforeDifopDecodesWithFallback) {
  const std::vector<double> fallback_deg = {-14.9994, -12.9766, -10.9894, -8.9750, -6.9734, -4.9900,
                                -2.9946,  -0.9918,  14.9860,  12.9630, 10.9756, 8.9960,
                                6.9945,   5.0113,   2.9803,   1.0133};
  Rs16Calibration cal = Rs16Calibration::from_options(fallback_deg, 0.005);
  const auto packet = encode_rs16_msop(test::rs16_spinning_spec(kStamp, 0, 40));
  PacketPoints out;
  auto res = decode_rs16_msop(packet, cal, Rs16DecodeOptions{}, out);
  ASSERT_TRUE(res.has_value());
  EXPECT_FALSE(res->calibration_from_difop);
  EXPECT_FALSE(res->difop_seen);
  EXPECT_EQ(res->calibration_source, Rs16CalibrationSource::kConfig);
  EXPECT_EQ(out.count, 384);
  EXPECT_NEAR(
      out.points[0].z,
      static_cast<double>(out.points[0].range) * std::sin(-14.9994 * std::numbers::pi / 180), 1e-5);
  // Then the DIFOP arrives with its own table: the same packet now uses it.
  Rs16DifopSpec difop;
  difop.vertical_angles_deg[0] = -14.5;
  ASSERT_TRUE(cal.apply_difop(decode_rs16_difop(encode_rs16_difop(difop)).value()).angles);
  res = decode_rs16_msop(packet, cal, Rs16DecodeOptions{}, out);
  ASSERT_TRUE(res.has_value());
  EXPECT_TRUE(res->calibration_from_difop);
  EXPECT_EQ(res->calibration_source, Rs16CalibrationSource::kDifop);
  EXPECT_NEAR(out.points[0].z,
              static_cast<double>(out.points[0].range) * std::sin(-14.5 * std::numbers::pi / 180),
              1e-5);
}

TEST(RobosenseMsop, DecodingAllocatesNothing) {
  const auto single = encode_rs16_msop(test::rs16_spinning_spec(kStamp, 0, 40));
  const Rs16Calibration cal_single;
  const Rs16Calibration cal_dual = calibration_with_mode(rs16::kReturnModeDual);
  const auto difop = encode_rs16_difop(Rs16DifopSpec{});
  PacketPoints out;
  std::size_t points = 0;
  const test::AllocationScope scope;
  for (int i = 0; i < 50; ++i) {
    const auto a = decode_rs16_msop(single, cal_single, {}, out);
    points += a.has_value() ? out.count : 0;
    const auto b = decode_rs16_msop(single, cal_dual, {}, out);
    points += b.has_value() ? out.count : 0;
    const auto c = decode_rs16_difop(difop);
    points += c.has_value() ? 1 : 0;
  }
  EXPECT_EQ(scope.count(), 0U);
  EXPECT_EQ(points, 50U * (384 + 384 + 1));
}

TEST(RobosenseMsop, DeterministicOutput) {
  const auto packet = encode_rs16_msop(test::rs16_spinning_spec(kStamp, 35990, 40));
  PacketPoints a;
  PacketPoints b;
  ASSERT_TRUE(decode_rs16_msop(packet, Rs16Calibration{}, {}, a).has_value());
  ASSERT_TRUE(decode_rs16_msop(packet, Rs16Calibration{}, {}, b).has_value());
  ASSERT_EQ(a.count, b.count);
  EXPECT_EQ(std::memcmp(a.points.data(), b.points.data(), sizeof(LidarPoint) * a.count), 0);
  for (std::size_t i = 0; i < a.count; ++i) {
    EXPECT_LT(a.points[i].azimuth_cdeg, 36000);  // wrap handled
  }
}

}  // namespace
}  // namespace lins
