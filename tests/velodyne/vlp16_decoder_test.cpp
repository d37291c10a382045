// Data-packet decoding: round trips through the encoder for every return mode and the worked
// examples of wire-formats.md §1.7 and §1.10.
#include "drivers/velodyne/vlp16_decoder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "drivers/velodyne/vlp16_encoder.hpp"
#include "tests/velodyne/vlp16_test_util.hpp"

namespace lins {
namespace {

using test::expected_point;
using test::make_single_spec;

Vlp16DecoderOptions wide_options(LidarModel model = LidarModel::kVlp16) {
  Vlp16DecoderOptions o;
  o.model = model;
  o.min_range_m = 0.1F;
  o.max_range_m = 200.F;
  return o;
}

void expect_single_round_trip(std::uint8_t mode, std::uint8_t expected_flags) {
  const auto spec = make_single_spec(1000, 40, mode);
  const auto bytes = encode_vlp16_data_packet(spec);
  const Vlp16Decoder decoder(wide_options());
  PacketPoints out;
  const auto info = decoder.decode(bytes, out);
  ASSERT_TRUE(info.has_value());
  EXPECT_EQ(out.count, 384);
  EXPECT_EQ(out.bad_blocks, 0);
  EXPECT_EQ(out.filtered_points, 0);
  EXPECT_EQ(out.stamp.kind, LidarStamp::Kind::kMicrosPastHour);
  EXPECT_EQ(out.stamp.us_past_hour, spec.timestamp_us);
  EXPECT_EQ(out.first_azimuth_cdeg, 1000);
  EXPECT_EQ(out.last_azimuth_cdeg, 1440);
  EXPECT_EQ(out.duration_ns, 1'327'104U);
  EXPECT_FALSE(info->product_mismatch);
  const auto cal = vlp16_factory_calibration(LidarModel::kVlp16);
  for (std::size_t b = 0; b < 12; ++b) {
    for (std::size_t r = 0; r < 32; ++r) {
      const LidarPoint& p = out.points[b * 32 + r];
      const auto& laser = cal.lasers[r % 16];
      const auto e = expected_point(spec.azimuth_cdeg[b], 40.0, r, spec.distance_raw[b][r],
                                    vlp16_nominal_elevation_deg(LidarModel::kVlp16, r % 16),
                                    laser.vertical_offset_m);
      EXPECT_NEAR(p.x, e.x, 1e-5);
      EXPECT_NEAR(p.y, e.y, 1e-5);
      EXPECT_NEAR(p.z, e.z, 1e-5);
      EXPECT_NEAR(p.range, spec.distance_raw[b][r] * 0.002, 1e-6);
      EXPECT_EQ(p.intensity, spec.reflectivity[b][r]);
      EXPECT_EQ(p.ring, laser.ring);
      EXPECT_EQ(p.time_ns, static_cast<std::int32_t>(std::lround(
                               (55.296 * (2 * b + r / 16) + 2.304 * (r % 16)) * 1000.0)));
      EXPECT_EQ(p.azimuth_cdeg, std::lround(e.azimuth_cdeg) % 36000);
      EXPECT_EQ(p.return_flags, expected_flags);
    }
  }
}

TEST(Vlp16Decoder, RoundTripStrongest) {
  expect_single_round_trip(vlp16_layout::kReturnStrongest, kReturnStrongest);
}

TEST(Vlp16Decoder, RoundTripLast) {
  expect_single_round_trip(vlp16_layout::kReturnLast, kReturnLast);
}

TEST(Vlp16Decoder, RoundTripDualMergesIdenticalReturns) {
  Vlp16PacketSpec spec = make_single_spec(500, 0, vlp16_layout::kReturnDual);
  for (std::size_t k = 0; k < 6; ++k) {
    spec.azimuth_cdeg[2 * k] = spec.azimuth_cdeg[2 * k + 1] =
        static_cast<std::uint16_t>(500 + 40 * k);
    for (std::size_t r = 0; r < 32; ++r) {
      const auto last = static_cast<std::uint16_t>(2000 + 10 * k + r);
      spec.distance_raw[2 * k][r] = last;
      // r % 3: 0 identical, 1 a nearer strongest return, 2 no strongest (zero) -> last only.
      spec.distance_raw[2 * k + 1][r] =
          r % 3 == 0 ? last : (r % 3 == 1 ? static_cast<std::uint16_t>(last - 500) : 0);
      spec.reflectivity[2 * k][r] = 10;
      spec.reflectivity[2 * k + 1][r] = 90;
    }
  }
  const Vlp16Decoder decoder(wide_options());
  PacketPoints out;
  ASSERT_TRUE(decoder.decode(encode_vlp16_data_packet(spec), out).has_value());
  EXPECT_EQ(out.return_mode, ReturnMode::kDual);
  EXPECT_EQ(out.duration_ns, 663'552U);
  std::size_t both = 0;
  std::size_t last_only = 0;
  std::size_t strongest_only = 0;
  std::size_t i = 0;
  const auto cal = vlp16_factory_calibration(LidarModel::kVlp16);
  for (std::size_t k = 0; k < 6; ++k) {
    for (std::size_t r = 0; r < 32; ++r) {
      const int emitted = r % 3 == 1 ? 2 : 1;
      for (int e = 0; e < emitted; ++e, ++i) {
        const LidarPoint& p = out.points[i];
        const std::size_t block = 2 * k + static_cast<std::size_t>(e);
        EXPECT_EQ(p.time_ns, kVlp16Timing.offset_ns(block, r, true));
        const auto ex = expected_point(500.0 + 40 * k, 40.0, r, spec.distance_raw[block][r],
                                       vlp16_nominal_elevation_deg(LidarModel::kVlp16, r % 16),
                                       cal.lasers[r % 16].vertical_offset_m);
        EXPECT_NEAR(p.x, ex.x, 1e-5);
        EXPECT_NEAR(p.y, ex.y, 1e-5);
        EXPECT_NEAR(p.z, ex.z, 1e-5);
        both += p.return_flags == (kReturnLast | kReturnStrongest) ? 1U : 0U;
        last_only += p.return_flags == kReturnLast ? 1U : 0U;
        strongest_only += p.return_flags == kReturnStrongest ? 1U : 0U;
        EXPECT_EQ(p.intensity, p.return_flags == kReturnStrongest ? 90.F : 10.F);
      }
    }
  }
  EXPECT_EQ(out.count, i);
  // Per column: 11 identical (r%3==0), 11 pairs, 10 last-only records.
  EXPECT_EQ(both, 6U * 11U);
  EXPECT_EQ(strongest_only, 6U * 11U);
  EXPECT_EQ(last_only, 6U * (11U + 10U));
  EXPECT_EQ(out.filtered_points, 6U * 10U);  // the zero strongest returns
}

// §1.10: laser 7, raw 51154 (102.308 m), azimuth 27742 -> ROS (13.1138, 100.6951, 12.4631) with
// z += vo. The motor is stopped (all azimuths equal), so record 7's firing azimuth is exact.
TEST(Vlp16Decoder, WorkedExampleXyz) {
  Vlp16PacketSpec spec = make_single_spec(27742, 0);
  spec.distance_raw[3][7] = 51154;
  spec.distance_raw[3][16] = 5000;  // laser 0, 10 m
  spec.distance_raw[4][31] = 5000;  // laser 15
  spec.azimuth_cdeg[4] = 27742;
  const Vlp16Decoder decoder(wide_options());
  PacketPoints out;
  ASSERT_TRUE(decoder.decode(encode_vlp16_data_packet(spec), out).has_value());
  const LidarPoint& p = out.points[3 * 32 + 7];
  EXPECT_NEAR(p.x, 13.1138, 1e-4);
  EXPECT_NEAR(p.y, 100.6951, 1e-4);
  EXPECT_NEAR(p.z, 12.4631, 1e-4);
  EXPECT_EQ(p.azimuth_cdeg, 27742);
  EXPECT_EQ(p.ring, 11);

  spec = make_single_spec(9000, 0);
  spec.distance_raw[0][0] = 5000;
  spec.distance_raw[0][15] = 5000;
  for (auto& a : spec.azimuth_cdeg) a = 9000;
  ASSERT_TRUE(decoder.decode(encode_vlp16_data_packet(spec), out).has_value());
  EXPECT_NEAR(out.points[0].x, 0.0, 1e-4);  // laser 0 at 90 deg: (0, -9.6593, -2.5770)
  EXPECT_NEAR(out.points[0].y, -9.6593, 1e-4);
  EXPECT_NEAR(out.points[0].z, -2.5770, 1e-4);
  for (auto& a : spec.azimuth_cdeg) a = 0;
  ASSERT_TRUE(decoder.decode(encode_vlp16_data_packet(spec), out).has_value());
  EXPECT_NEAR(out.points[15].x, 9.6593, 1e-4);  // laser 15 at 0 deg: (9.6593, 0, 2.5770)
  EXPECT_NEAR(out.points[15].y, 0.0, 1e-4);
  EXPECT_NEAR(out.points[15].z, 2.5770, 1e-4);
}

// §1.7: A_b = 100, A_b+1 = 140, record 20 -> 123.33 -> 123 (1.23 deg). Wrap 35980 -> 20, record
// 31 (offset 89.856 us, 0.8125 of the block): 36012.5, rounded half up (as C round()) -> 13;
// wire-formats.md rounds that tie down to 12.
TEST(Vlp16Decoder, WorkedExampleAzimuthInterpolationAndWrap) {
  const Vlp16Decoder decoder(wide_options());
  PacketPoints out;
  ASSERT_TRUE(decoder.decode(encode_vlp16_data_packet(make_single_spec(100, 40)), out));
  EXPECT_EQ(out.points[20].azimuth_cdeg, 123);
  ASSERT_TRUE(decoder.decode(encode_vlp16_data_packet(make_single_spec(35860, 40)), out));
  ASSERT_EQ(out.points[3 * 32].azimuth_cdeg, 35980);
  EXPECT_EQ(out.points[3 * 32 + 31].azimuth_cdeg, 13);
  EXPECT_EQ(out.points[4 * 32].azimuth_cdeg, 20);
  // Last block: rate from the previous block (35860 + 11*40 = 300 -> record 31 at 332.5 -> 333).
  EXPECT_EQ(out.points[11 * 32 + 31].azimuth_cdeg, 333);
  for (std::size_t i = 1; i < out.count; ++i) {  // monotonic modulo the wrap
    const int step = (out.points[i].azimuth_cdeg - out.points[i - 1].azimuth_cdeg + 36000) % 36000;
    EXPECT_LE(step, 20) << i;
  }
}

TEST(Vlp16Decoder, RangeFilterCountsDroppedReturns) {
  auto spec = make_single_spec(0, 40);
  spec.distance_raw[0][0] = 0;       // no return
  spec.distance_raw[0][1] = 150;     // 0.30 m < 0.4
  spec.distance_raw[0][2] = 200;     // 0.40 m kept (bound inclusive)
  spec.distance_raw[0][3] = 65'000;  // 130 m kept
  spec.distance_raw[0][4] = 65'001;  // 130.002 m dropped
  Vlp16DecoderOptions o;             // defaults 0.4 .. 130 m
  const Vlp16Decoder decoder(o);
  PacketPoints out;
  ASSERT_TRUE(decoder.decode(encode_vlp16_data_packet(spec), out));
  EXPECT_EQ(out.filtered_points, 3);
  EXPECT_EQ(out.count, 381);
  EXPECT_NEAR(out.points[0].range, 0.4, 1e-6);
  EXPECT_NEAR(out.points[1].range, 130.0, 1e-4);
}

TEST(Vlp16Decoder, ConfiguredModelWinsOverProductByte) {
  auto spec = make_single_spec(0, 0);
  spec.distance_raw[0][15] = 5000;
  PacketPoints out;
  struct Case {
    LidarModel configured;
    std::uint8_t product;
    bool mismatch;
    bool legacy;
  };
  const Case cases[] = {
      {LidarModel::kVlp16, 0x22, false, false},      {LidarModel::kVlp16, 0x24, true, false},
      {LidarModel::kVlp16, 0x21, false, true},       {LidarModel::kVlp16, 0x28, true, false},
      {LidarModel::kVlp16HiRes, 0x24, false, false}, {LidarModel::kVlp16HiRes, 0x22, true, false}};
  for (const auto& c : cases) {
    spec.product_id = c.product;
    const Vlp16Decoder decoder(wide_options(c.configured));
    const auto info = decoder.decode(encode_vlp16_data_packet(spec), out);
    ASSERT_TRUE(info.has_value());
    EXPECT_EQ(info->product_mismatch, c.mismatch) << int(c.product);
    EXPECT_EQ(info->legacy_product_id, c.legacy) << int(c.product);
    EXPECT_EQ(out.model, c.configured);
    // Laser 15 at 10 m: z = 10 sin(15 deg) - 11.2 mm (VLP-16) or 10 sin(10 deg) - 7.4 mm (Hi-Res).
    const double z = c.configured == LidarModel::kVlp16
                         ? 10 * std::sin(15 * std::numbers::pi / 180) - 0.0112
                         : 10 * std::sin(10 * std::numbers::pi / 180) - 0.0074;
    EXPECT_NEAR(out.points[15].z, z, 1e-5);
  }
  EXPECT_EQ(vlp16_model_from_product_id(0x24), LidarModel::kVlp16HiRes);
  EXPECT_EQ(vlp16_model_from_product_id(0x22), LidarModel::kVlp16);
  EXPECT_FALSE(vlp16_model_from_product_id(0x28).has_value());
}

TEST(Vlp16Decoder, UnknownReturnModeByteIsInferredFromAzimuthPairs) {
  auto spec = make_single_spec(0, 40, 0x00);
  const Vlp16Decoder decoder(wide_options());
  PacketPoints out;
  auto info = decoder.decode(encode_vlp16_data_packet(spec), out);
  ASSERT_TRUE(info.has_value());
  EXPECT_TRUE(info->return_mode_inferred);
  EXPECT_EQ(out.return_mode, ReturnMode::kUnknown);
  EXPECT_EQ(out.count, 384);
  for (std::size_t k = 0; k < 6; ++k) {
    spec.azimuth_cdeg[2 * k + 1] = spec.azimuth_cdeg[2 * k];
  }
  info = decoder.decode(encode_vlp16_data_packet(spec), out);
  ASSERT_TRUE(info.has_value());
  EXPECT_EQ(out.return_mode, ReturnMode::kDual);
}

}  // namespace
}  // namespace lins
