// DIFOP decoding and the calibration it feeds: angle parsing (manual example 00 27 10 = 1.0 deg),
// unflashed/out-of-range tables falling back to config or nominal, rpm 0, return mode byte.
#include "drivers/robosense/rs16_difop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "drivers/robosense/rs16_calibration.hpp"
#include "drivers/robosense/rs16_encoder.hpp"

namespace lins {
namespace {

constexpr std::array<double, 16> kCalibratedDeg{
    -14.9994, -12.9766, -10.9894, -8.9750, -6.9734, -4.9900, -2.9946, -0.9918,
    14.9860,  12.9630,  10.9756,  8.9960,  6.9945,  5.0113,  2.9803,  1.0133};

std::size_t angle_offset(std::size_t ch) {
  return rs16::kDifopVerticalAngles + 3 * ch;
}

Rs16DeviceInfo decode_ok(const std::array<std::uint8_t, rs16::kPacketBytes>& p) {
  auto info = decode_rs16_difop(p);
  EXPECT_TRUE(info.has_value());
  return info.has_value() ? info.value() : Rs16DeviceInfo{};
}

TEST(RobosenseDifop, ManualAngleExampleIsOneDegree) {
  Rs16DifopSpec spec;
  auto p = encode_rs16_difop(spec);
  const std::size_t ch9 = angle_offset(8);
  p[ch9] = 0x00;
  p[ch9 + 1] = 0x27;
  p[ch9 + 2] = 0x10;
  const auto info = decode_ok(p);
  EXPECT_EQ(info.vertical_angle_raw[8], 10'000U);
  EXPECT_DOUBLE_EQ(info.vertical_angles_deg[8], 1.0);
  // The same bytes on a downward channel mean -1.0 deg (sign implied by the channel).
  p[angle_offset(7)] = 0x00;
  p[angle_offset(7) + 1] = 0x27;
  p[angle_offset(7) + 2] = 0x10;
  EXPECT_DOUBLE_EQ(decode_ok(p).vertical_angles_deg[7], -1.0);
}

TEST(RobosenseDifop, EncodedFieldsRoundTrip) {
  Rs16DifopSpec spec;
  spec.rpm = 1200;
  spec.msop_port = 6700;
  spec.difop_port = 7789;
  spec.return_mode = rs16::kReturnModeDual;
  spec.utc_ns = 1'547'992'044'121'900LL * kNsPerUs;
  spec.serial = {1, 2, 3, 4, 5, 6};
  spec.vertical_angles_deg = kCalibratedDeg;
  const auto p = encode_rs16_difop(spec);
  EXPECT_EQ(p[rs16::kDifopRpm], 0x04);  // 1200 = 04 B0, big-endian
  EXPECT_EQ(p[rs16::kDifopRpm + 1], 0xB0);
  const auto info = decode_ok(p);
  EXPECT_EQ(info.rpm, 1200);
  EXPECT_EQ(info.lidar_ip, 0xC0A801C8U);
  EXPECT_EQ(info.dest_ip, 0xC0A80166U);
  EXPECT_EQ(info.mac, spec.mac);
  EXPECT_EQ(info.msop_src_port, 6700);
  EXPECT_EQ(info.msop_dst_port, 6700);
  EXPECT_EQ(info.difop_src_port, 7789);
  EXPECT_EQ(info.difop_dst_port, 7789);
  EXPECT_EQ(info.top_firmware, spec.top_firmware);
  EXPECT_EQ(info.bottom_firmware, spec.bottom_firmware);
  EXPECT_EQ(info.serial, spec.serial);
  EXPECT_EQ(info.return_mode, ReturnMode::kDual);
  EXPECT_TRUE(info.utc_valid);
  EXPECT_EQ(info.utc_ns, spec.utc_ns);
  EXPECT_TRUE(info.tail_ok);
  EXPECT_EQ(info.angle_status, Rs16AngleTableStatus::kValid);
  for (std::size_t ch = 0; ch < 16; ++ch) {
    EXPECT_NEAR(info.vertical_angles_deg[ch], kCalibratedDeg[ch], 0.5e-4) << ch;
  }
}

TEST(RobosenseDifop, ReturnModeCodes) {
  Rs16DifopSpec spec;
  const std::array<std::pair<std::uint8_t, ReturnMode>, 4> codes{{{0x00, ReturnMode::kDual},
                                                                  {0x01, ReturnMode::kStrongest},
                                                                  {0x02, ReturnMode::kLast},
                                                                  {0x07, ReturnMode::kUnknown}}};
  for (const auto& [code, mode] : codes) {
    spec.return_mode = code;
    EXPECT_EQ(decode_ok(encode_rs16_difop(spec)).return_mode, mode) << int{code};
  }
}

TEST(RobosenseDifop, RejectsWrongSizeAndHeader) {
  const auto p = encode_rs16_difop(Rs16DifopSpec{});
  EXPECT_EQ(decode_rs16_difop(ByteSpan(p).first(1247)).error(), Rs16Error::kWrongSize);
  EXPECT_EQ(decode_rs16_difop(ByteSpan{}).error(), Rs16Error::kWrongSize);
  auto bad = p;
  bad[3] = 0x5B;
  EXPECT_EQ(decode_rs16_difop(bad).error(), Rs16Error::kWrongMagic);
  // An MSOP packet on the DIFOP decoder is not a DIFOP.
  EXPECT_EQ(decode_rs16_difop(encode_rs16_msop(Rs16MsopSpec{})).error(), Rs16Error::kWrongMagic);
}

TEST(RobosenseDifop, CorruptUtcIsReportedNotFatal) {
  auto p = encode_rs16_difop(Rs16DifopSpec{});
  p[rs16::kDifopUtcTime + 1] = 0;  // month 0
  const auto info = decode_ok(p);
  EXPECT_FALSE(info.utc_valid);
  EXPECT_EQ(info.angle_status, Rs16AngleTableStatus::kValid);
}

TEST(RobosenseDifop, UnflashedAndOutOfRangeTablesAreClassified) {
  const auto good = encode_rs16_difop(Rs16DifopSpec{});
  auto fill = [&](std::uint8_t v) {
    auto p = good;
    std::fill_n(p.begin() + rs16::kDifopVerticalAngles, 48, v);
    return p;
  };
  EXPECT_EQ(decode_ok(fill(0x00)).angle_status, Rs16AngleTableStatus::kUnflashed);
  EXPECT_EQ(decode_ok(fill(0xFF)).angle_status, Rs16AngleTableStatus::kUnflashed);
  auto one_ff = good;
  one_ff[angle_offset(5)] = 0xFF;  // an entry starting with 0xFF
  EXPECT_EQ(decode_ok(one_ff).angle_status, Rs16AngleTableStatus::kUnflashed);
  auto too_big = good;  // 0x0F4241 = 1'000'001 -> 100.0001 deg
  too_big[angle_offset(12)] = 0x0F;
  too_big[angle_offset(12) + 1] = 0x42;
  too_big[angle_offset(12) + 2] = 0x41;
  EXPECT_EQ(decode_ok(too_big).angle_status, Rs16AngleTableStatus::kOutOfRange);
}

TEST(RobosenseCalibration, NominalRingsRankByAngle) {
  const Rs16Calibration cal;
  const std::array<std::uint8_t, 16> expected{0, 1, 2, 3, 4, 5, 6, 7, 15, 14, 13, 12, 11, 10, 9, 8};
  for (std::size_t ch = 0; ch < 16; ++ch) {
    EXPECT_EQ(cal.ring(ch), expected[ch]) << ch;
  }
  EXPECT_EQ(cal.source(), Rs16CalibrationSource::kNominal);
  EXPECT_FALSE(cal.difop_seen());
  EXPECT_DOUBLE_EQ(cal.distance_resolution_m(), 0.005);
  EXPECT_EQ(cal.return_mode(), ReturnMode::kStrongest);
  const LidarGeometry g = cal.geometry();
  EXPECT_EQ(g.model, LidarModel::kRs16);
  EXPECT_EQ(g.rings, 16);
  EXPECT_NEAR(g.ring_elevation_rad[0], -15.0 * std::numbers::pi / 180.0, 1e-6);
  EXPECT_NEAR(g.ring_elevation_rad[15], 15.0 * std::numbers::pi / 180.0, 1e-6);
  for (std::size_t r = 1; r < 16; ++r) {
    EXPECT_LT(g.ring_elevation_rad[r - 1], g.ring_elevation_rad[r]);
  }
  EXPECT_NEAR(g.firing_period_s, 55.5e-6, 1e-9);
  EXPECT_NEAR(cal.geometry(Rs16Timing::kLegacy).firing_period_s, 50e-6, 1e-9);
}

TEST(RobosenseCalibration, ValidDifopReplacesAnglesAndRings) {
  Rs16Calibration cal;
  Rs16DifopSpec spec;
  // An ascending upward half (the manual's register example order): ring = channel.
  spec.vertical_angles_deg = {-15, -13, -11, -9, -7, -5, -3, -1, 1, 3, 5, 7, 9, 11, 13, 15};
  spec.rpm = 0;
  const auto applied = cal.apply_difop(decode_ok(encode_rs16_difop(spec)));
  EXPECT_TRUE(applied.angles);
  EXPECT_TRUE(applied.return_mode);
  EXPECT_EQ(cal.source(), Rs16CalibrationSource::kDifop);
  EXPECT_TRUE(cal.difop_seen());
  EXPECT_DOUBLE_EQ(cal.rpm(), 600.0);  // 0 rpm -> 600
  for (std::size_t ch = 0; ch < 16; ++ch) {
    EXPECT_EQ(cal.ring(ch), ch);
  }
  spec.rpm = 300;
  cal.apply_difop(decode_ok(encode_rs16_difop(spec)));
  EXPECT_DOUBLE_EQ(cal.rpm(), 300.0);
  EXPECT_FLOAT_EQ(cal.geometry().nominal_rpm, 300.F);
}

TEST(RobosenseCalibration, UnflashedDifopFallsBackToConfigAngles) {
  Rs16Calibration cal = Rs16Calibration::from_options(kCalibratedDeg, 0.005);
  EXPECT_EQ(cal.source(), Rs16CalibrationSource::kConfig);
  auto p = encode_rs16_difop(Rs16DifopSpec{});
  std::fill_n(p.begin() + rs16::kDifopVerticalAngles, 48, 0xFF);
  const auto applied = cal.apply_difop(decode_ok(p));
  EXPECT_FALSE(applied.angles);
  EXPECT_EQ(cal.source(), Rs16CalibrationSource::kConfig);
  EXPECT_TRUE(cal.difop_seen());
  for (std::size_t ch = 0; ch < 16; ++ch) {
    EXPECT_DOUBLE_EQ(cal.vertical_angle_deg(ch), kCalibratedDeg[ch]);
  }
}

TEST(RobosenseCalibration, UnflashedDifopWithoutConfigKeepsNominal) {
  Rs16Calibration cal = Rs16Calibration::from_options({}, 0.005);
  auto p = encode_rs16_difop(Rs16DifopSpec{});
  std::fill_n(p.begin() + rs16::kDifopVerticalAngles, 48, 0x00);
  EXPECT_FALSE(cal.apply_difop(decode_ok(p)).angles);
  EXPECT_EQ(cal.source(), Rs16CalibrationSource::kNominal);
  for (std::size_t ch = 0; ch < 16; ++ch) {
    EXPECT_DOUBLE_EQ(cal.vertical_angle_deg(ch), rs16::kNominalVerticalDeg[ch]);
  }
}

TEST(RobosenseCalibration, ConfigIsValidatedAtStartUp) {
  std::vector<double> angles = {1.0, 2.0};
  EXPECT_THROW((void)Rs16Calibration::from_options(angles, 0.005), std::invalid_argument);
  angles.assign(16, 0.0);
  angles[3] = 95.0;
  EXPECT_THROW((void)Rs16Calibration::from_options(angles, 0.005), std::invalid_argument);
  // 0.0025 m is the Helios resolution, not the RS-16's.
  EXPECT_THROW((void)Rs16Calibration::from_options({}, 0.0025), std::invalid_argument);
  EXPECT_DOUBLE_EQ(Rs16Calibration::from_options({}, 0.01).distance_resolution_m(), 0.01);
}

}  // namespace
}  // namespace lins
