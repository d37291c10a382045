// decode_mtdata2: the worked message of wire-formats.md §3.12, round trips through the builder
// for every number format, malformed payloads, and earth-frame conversion.
#include "drivers/xsens/mtdata2_decoder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "drivers/xsens/earth_frames.hpp"
#include "drivers/xsens/xbus_framer.hpp"
#include "tests/xsens/test_bytes.hpp"

namespace lins::xsens {
namespace {

using F = MtData2Field;
using test::hex;

// §3.12: xsens-go testdata/1, first message, as a whole frame.
const char* const kWorkedFrame =
    "FA FF 36 62 10 20 02 A9 86 10 60 04 03 14 ED 53 10 10 0C 07 44 0B E0 07 E3 01 14 0D 2F 18 37"
    " E0 20 04 01 80 00 07 40 20 0C BC 8E 54 66 C0 E8 2F 10 BF 9A D2 9E 40 10 0C B9 35 26 9F BD 94"
    " 99 30 BC 46 23 46 80 20 0C BB 42 5C 34 3B 10 68 DF 3A E1 C7 E5 80 30 10 3F 80 00 01 B7 78 C7"
    " F0 37 38 D8 27 37 10 7F EE F7";

TEST(XsensMtData2, WorkedExampleFromSpec) {
  const auto bytes = hex(kWorkedFrame);
  XbusFramer framer;
  framer.push(bytes);
  XbusFrame f;
  ASSERT_TRUE(framer.next(f));
  EXPECT_EQ(f.mid, mid::kMtData2);
  EXPECT_EQ(f.payload.size(), 0x62U);
  const auto r = decode_mtdata2(f.payload);
  ASSERT_TRUE(r.has_value());
  const MtData2Message& m = *r;
  EXPECT_EQ(m.packets, 8);
  EXPECT_EQ(m.unknown_packets, 0);
  EXPECT_EQ(m.size_mismatch_packets, 0);
  EXPECT_EQ(m.packet_counter, 43398);
  EXPECT_EQ(m.sample_time_fine, 51703123U);
  EXPECT_EQ(m.utc, (UtcTimeFields{121900000, 2019, 1, 20, 13, 47, 24, 0x37}));
  EXPECT_EQ(m.utc_time_ns, 1547992044121900000LL);
  EXPECT_TRUE(m.utc_valid());  // 0x37 has bit 0x04
  EXPECT_EQ(m.status_word, 0x01800007U);
  // Exact float32 values (xsens-go golden prints the float32 widened to double).
  EXPECT_EQ(m.acceleration[0], -0.017374228686094284);
  EXPECT_EQ(m.acceleration[1], -7.255744934082031);
  EXPECT_EQ(m.acceleration[2], -1.209552526473999);
  EXPECT_EQ(m.delta_v[1], -0.07255780696868896);
  EXPECT_EQ(m.rate_of_turn[0], -0.002965700812637806);
  EXPECT_EQ(m.delta_q[0], 1.0000001192092896);
  EXPECT_EQ(m.delta_q[3], 8.612854799139313e-06);
  EXPECT_TRUE(m.has(F::kAcceleration) && m.has(F::kDeltaV) && m.has(F::kRateOfTurn) &&
              m.has(F::kDeltaQ) && m.has(F::kStatusWord));
  EXPECT_FALSE(m.has(F::kEulerAngles));  // configured but not yet available (§3.12)
  EXPECT_FALSE(m.has(F::kQuaternion));
}

TEST(XsensMtData2, UtcValidNeedsFlag04) {
  MtData2Builder b;
  ASSERT_TRUE(b.add_utc_time(UtcTimeFields{0, 2020, 5, 6, 7, 8, 9, 0x03}));
  auto r = decode_mtdata2(b.payload());
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(r->has(F::kUtcTime));
  EXPECT_FALSE(r->utc_valid());
  b.clear();
  ASSERT_TRUE(b.add_utc_time(UtcTimeFields{0, 2020, 0, 6, 7, 8, 9, 0x04}));  // month 0
  r = decode_mtdata2(b.payload());
  EXPECT_FALSE(r->utc_valid());
  EXPECT_FALSE(r->utc_fields_in_range);
}

class XsensMtData2Formats : public ::testing::TestWithParam<NumberFormat> {};

double tolerance(NumberFormat f, double v) {
  switch (f) {
    case NumberFormat::kFloat32:
      return std::abs(v) * 6e-8;
    case NumberFormat::kFp1220:
      return 0.5 / 1048576.0;
    case NumberFormat::kFp1632:
      return 0.5 / 4294967296.0;
    case NumberFormat::kFloat64:
      return 0.0;
  }
  return 0.0;
}

TEST_P(XsensMtData2Formats, RoundTripEveryFloatOutput) {
  const NumberFormat fmt = GetParam();
  const auto x = [fmt](std::uint16_t type) { return make_xdi(type, fmt); };
  MtData2Builder b;
  ASSERT_TRUE(b.add_u16(xdi::kPacketCounter, 65535));
  ASSERT_TRUE(b.add_u32(xdi::kSampleTimeFine, 4294967295U));
  ASSERT_TRUE(b.add_u32(xdi::kSampleTimeCoarse, 86400));
  ASSERT_TRUE(b.add_quaternion(x(xdi::kQuaternion), 0.5, -0.5, 0.5, -0.5));
  ASSERT_TRUE(b.add_vec3(x(xdi::kEulerAngles), 10.25, -45.5, 179.75));
  ASSERT_TRUE(b.add_vec3(x(xdi::kAcceleration), 0.0306, -9.80665, 1.2345678));
  ASSERT_TRUE(b.add_vec3(x(xdi::kFreeAcceleration), 0.01, -0.02, 0.03));
  ASSERT_TRUE(b.add_vec3(x(xdi::kRateOfTurn), -10.3334, 4.1657, 0.000123));
  ASSERT_TRUE(b.add_vec3(x(xdi::kDeltaV), -0.0718, 0.0713, -0.182));
  ASSERT_TRUE(b.add_quaternion(x(xdi::kDeltaQ), 0.99988699, 0.0052, -0.0129, -0.0056));
  ASSERT_TRUE(b.add_vec3(x(xdi::kMagneticField), -0.3, 1.4227, 0.5875));
  ASSERT_TRUE(b.add_scalar(x(xdi::kTemperature), 37.625));
  ASSERT_TRUE(b.add_u32(xdi::kBaroPressure, 100062));
  ASSERT_TRUE(b.add_u32(xdi::kStatusWord, 0x00481401));
  ASSERT_TRUE(b.add_u8(xdi::kStatusByte, 0x05));
  ASSERT_TRUE(b.add_vec3(x(xdi::kVelocityXyz), 1.5, -2.25, 0.125));
  ASSERT_TRUE(b.add_scalar(x(xdi::kAltitudeEllipsoid), 81.668));
  const auto r = decode_mtdata2(b.payload());
  ASSERT_TRUE(r.has_value());
  const MtData2Message& m = *r;
  EXPECT_EQ(m.size_mismatch_packets, 0);
  EXPECT_EQ(m.unknown_packets, 0);
  EXPECT_EQ(m.number_format, fmt);
  EXPECT_EQ(m.packet_counter, 65535);
  EXPECT_EQ(m.sample_time_fine, 4294967295U);
  EXPECT_EQ(m.sample_time_coarse, 86400U);
  EXPECT_EQ(m.baro_pressure_pa, 100062.0);
  EXPECT_EQ(m.status_word, 0x00481401U);
  EXPECT_EQ(m.status_byte, 0x05);
  const auto near = [fmt](double got, double want, const char* what) {
    EXPECT_NEAR(got, want, tolerance(fmt, want)) << what;
  };
  near(m.quaternion[0], 0.5, "qw");
  near(m.quaternion[3], -0.5, "qz");
  const double d2r = std::numbers::pi / 180.0;
  EXPECT_NEAR(m.euler_rad[0], 10.25 * d2r, tolerance(fmt, 10.25) * d2r + 1e-15);
  EXPECT_NEAR(m.euler_rad[1], -45.5 * d2r, tolerance(fmt, 45.5) * d2r + 1e-15);
  EXPECT_NEAR(m.euler_rad[2], 179.75 * d2r, tolerance(fmt, 179.75) * d2r + 1e-15);
  near(m.acceleration[1], -9.80665, "acc");
  near(m.acceleration[2], 1.2345678, "acc");
  near(m.free_acceleration[2], 0.03, "free acc");
  near(m.rate_of_turn[0], -10.3334, "gyro");
  near(m.rate_of_turn[2], 0.000123, "gyro");
  near(m.delta_v[2], -0.182, "dv");
  near(m.delta_q[0], 0.99988699, "dq");
  near(m.magnetic_field[1], 1.4227, "mag");
  near(m.temperature_degc, 37.625, "temp");
  near(m.velocity_xyz[1], -2.25, "vel");
  near(m.altitude_ellipsoid_m, 81.668, "alt");
}

INSTANTIATE_TEST_SUITE_P(AllFormats, XsensMtData2Formats,
                         ::testing::Values(NumberFormat::kFloat32, NumberFormat::kFp1220,
                                           NumberFormat::kFp1632, NumberFormat::kFloat64));

TEST(XsensMtData2, Fp1632NegativeFractionsExact) {
  for (double v : {-1.5, -0.25, -32768.0, 32767.75, -1.0 / 4294967296.0, 0.0}) {
    MtData2Builder b;
    ASSERT_TRUE(b.add_scalar(make_xdi(xdi::kTemperature, NumberFormat::kFp1632), v));
    const auto r = decode_mtdata2(b.payload());
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(r->temperature_degc, v);
  }
}

TEST(XsensMtData2, SizeMismatchSkipsOnlyThatPacket) {
  // Acceleration in fp16.32 needs 18 bytes; 12 bytes sent -> skipped, the rest still decoded.
  MtData2Builder b;
  ASSERT_TRUE(b.add_u16(xdi::kPacketCounter, 7));
  ASSERT_TRUE(b.add_raw(make_xdi(xdi::kAcceleration, NumberFormat::kFp1632),
                        std::vector<std::uint8_t>(12)));
  ASSERT_TRUE(b.add_raw(xdi::kSampleTimeFine, std::vector<std::uint8_t>(3)));
  ASSERT_TRUE(b.add_u32(xdi::kStatusWord, 3));
  const auto r = decode_mtdata2(b.payload());
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->size_mismatch_packets, 2);
  EXPECT_FALSE(r->has(F::kAcceleration));
  EXPECT_FALSE(r->has(F::kSampleTimeFine));
  EXPECT_EQ(r->packet_counter, 7);
  EXPECT_EQ(r->status_word, 3U);
  EXPECT_EQ(r->packets, 4);
}

TEST(XsensMtData2, UnknownXdiSkippedBySize) {
  MtData2Builder b;
  ASSERT_TRUE(b.add_raw(0xA010, std::vector<std::uint8_t>(20, 0xFA)));
  ASSERT_TRUE(b.add_raw(0x7020, {}));
  ASSERT_TRUE(b.add_u16(xdi::kPacketCounter, 9));
  const auto r = decode_mtdata2(b.payload());
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->unknown_packets, 2);
  EXPECT_EQ(r->packet_counter, 9);
}

TEST(XsensMtData2, PacketRunningPastPayloadIsAnError) {
  MtData2Builder b;
  ASSERT_TRUE(b.add_u16(xdi::kPacketCounter, 9));
  ASSERT_TRUE(b.add_u32(xdi::kStatusWord, 1));
  const ByteSpan p = b.payload();
  for (std::size_t n = 1; n < p.size(); ++n) {
    const auto r = decode_mtdata2(p.first(n));
    if (n == 5) {
      EXPECT_TRUE(r.has_value()) << n;  // exactly the first packet
      continue;
    }
    ASSERT_FALSE(r.has_value()) << n;
    const bool header_cut = n < 3 || (n > 5 && n < 8);
    EXPECT_EQ(r.error(), header_cut ? MtData2Error::kTruncatedPacketHeader
                                    : MtData2Error::kPacketOverrunsPayload)
        << n;
  }
  EXPECT_TRUE(decode_mtdata2({}).has_value());
}

TEST(XsensMtData2, NedAndNwuOrientationConvertedToEnu) {
  // A sensor at yaw 30 deg (ENU, counter-clockwise from east), pitch 10, roll -5.
  const double d2r = std::numbers::pi / 180.0;
  const std::array<double, 3> rpy_enu{-5 * d2r, 10 * d2r, 30 * d2r};
  const Mat3d r_enu = euler_to_matrix(rpy_enu);
  for (CoordinateFrame src : {CoordinateFrame::kNed, CoordinateFrame::kNwu}) {
    const Mat3d r_src = change_frame_matrix(r_enu, src, CoordinateFrame::kEnu);
    const auto rpy_src = matrix_to_euler(r_src);
    MtData2Builder b;
    const auto fmt = NumberFormat::kFloat64;
    ASSERT_TRUE(b.add_vec3(make_xdi(xdi::kEulerAngles, fmt, src), rpy_src[0] / d2r,
                           rpy_src[1] / d2r, rpy_src[2] / d2r));
    // Free acceleration of 1 m/s^2 towards north, 2 up.
    const auto fa = change_frame_vec3({0, 1, 2}, src, CoordinateFrame::kEnu);
    ASSERT_TRUE(b.add_vec3(make_xdi(xdi::kFreeAcceleration, fmt, src), fa[0], fa[1], fa[2]));
    ASSERT_TRUE(b.add_vec3(make_xdi(xdi::kAcceleration, fmt, src), 1, 2, 3));  // sensor frame
    const auto m = decode_mtdata2(b.payload());
    ASSERT_TRUE(m.has_value());
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(m->euler_rad[i], rpy_enu[i], 1e-12) << static_cast<int>(src) << " " << i;
    }
    EXPECT_NEAR(m->free_acceleration[0], 0.0, 1e-12);
    EXPECT_NEAR(m->free_acceleration[1], 1.0, 1e-12);
    EXPECT_NEAR(m->free_acceleration[2], 2.0, 1e-12);
    EXPECT_EQ(m->acceleration, (Vec3d{1, 2, 3}));
    EXPECT_EQ(m->orientation_source_frame, src);
  }
}

TEST(XsensMtData2, NedQuaternionOfLevelNorthFacingSensor) {
  // NED, sensor x north, y east, z down: identity in NED. In ENU, R_enu_sensor = R_enu_ned,
  // which maps sensor x to north (0,1,0) and z to down (0,0,-1).
  MtData2Builder b;
  ASSERT_TRUE(b.add_quaternion(
      make_xdi(xdi::kQuaternion, NumberFormat::kFloat64, CoordinateFrame::kNed), 1, 0, 0, 0));
  const auto m = decode_mtdata2(b.payload());
  ASSERT_TRUE(m.has_value());
  const double h = std::sqrt(0.5);
  EXPECT_NEAR(m->quaternion[0], 0.0, 1e-15);
  EXPECT_NEAR(std::abs(m->quaternion[1]), h, 1e-15);
  EXPECT_NEAR(std::abs(m->quaternion[2]), h, 1e-15);
  EXPECT_NEAR(m->quaternion[3], 0.0, 1e-15);
  EXPECT_GT(m->quaternion[1] * m->quaternion[2], 0.0);
  // ... and asking for NED output gives it back unchanged.
  const auto n = decode_mtdata2(b.payload(), {CoordinateFrame::kNed});
  EXPECT_EQ(n->quaternion, (Quatd{1, 0, 0, 0}));
}

TEST(XsensMtData2, KnownAnswersForLevelSensorFacingNorth) {
  // ENU yaw 90 deg (x axis to the north). The manual's RotLocal gives, for the same physical
  // pose: NWU roll 0, pitch 0, yaw 0; NED roll 180 deg, pitch 0, yaw 0 (sensor z up = -D).
  const double d2r = std::numbers::pi / 180.0;
  for (const auto& [frame, roll_deg] :
       {std::pair{CoordinateFrame::kNwu, 0.0}, std::pair{CoordinateFrame::kNed, 180.0}}) {
    MtData2Builder b;
    ASSERT_TRUE(
        b.add_vec3(make_xdi(xdi::kEulerAngles, NumberFormat::kFloat64, frame), roll_deg, 0.0, 0.0));
    const auto m = decode_mtdata2(b.payload());
    ASSERT_TRUE(m.has_value());
    EXPECT_NEAR(m->euler_rad[0], 0.0, 1e-12);
    EXPECT_NEAR(m->euler_rad[1], 0.0, 1e-12);
    EXPECT_NEAR(m->euler_rad[2], 90.0 * d2r, 1e-12);
  }
  // Velocity 1 m/s north: NED (1, 0, 0) and NWU (1, 0, 0) both become ENU (0, 1, 0); 1 m/s down
  // in NED becomes ENU z = -1.
  MtData2Builder v;
  ASSERT_TRUE(v.add_vec3(make_xdi(xdi::kVelocityXyz, NumberFormat::kFloat32, CoordinateFrame::kNed),
                         1, 0, 1));
  const auto m = decode_mtdata2(v.payload());
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->velocity_xyz, (Vec3d{0, 1, -1}));
}

TEST(XsensMtData2, ReservedCoordinateBitsSkipped) {
  MtData2Builder b;
  ASSERT_TRUE(b.add_quaternion(0x201C, 1, 0, 0, 0));  // bits 2-3 = 11
  const auto m = decode_mtdata2(b.payload());
  ASSERT_TRUE(m.has_value());
  EXPECT_FALSE(m->has(F::kQuaternion));
  EXPECT_EQ(m->bad_frame_packets, 1);
}

TEST(XsensMtData2, RotationMatrixColumnOrder) {
  // Yaw 90 deg: R = [[0 -1 0], [1 0 0], [0 0 1]], sent column by column: a b c = 0 1 0, ...
  MtData2Builder b;
  const std::array<double, 9> cols{0, 1, 0, -1, 0, 0, 0, 0, 1};
  ASSERT_TRUE(b.add_values(make_xdi(xdi::kRotationMatrix, NumberFormat::kFloat32), cols));
  const auto m = decode_mtdata2(b.payload());
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->rotation_matrix, (std::array<double, 9>{0, -1, 0, 1, 0, 0, 0, 0, 1}));
}

}  // namespace
}  // namespace lins::xsens
