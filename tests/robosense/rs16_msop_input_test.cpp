// MSOP bad input: truncated/oversize payloads, wrong magic (and Helios-16P), corrupt timestamp
// fields, bad blocks among good ones, and the range filter. Never a crash, good data kept.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "drivers/robosense/rs16_msop.hpp"
#include "drivers/robosense/rs16_encoder.hpp"
#include "tests/robosense/rs16_test_scene.hpp"

namespace lins {
namespace {

constexpr TimeNs kStamp = 1'547'992'044'121'900LL * kNsPerUs;

TEST(RobosenseMsop, CorruptTimestampFieldIsAnError) {
  const auto good = encode_rs16_msop(test::rs16_spinning_spec(kStamp, 0, 40));
  const std::array<std::pair<std::size_t, std::uint8_t>, 5> corruptions{
      {{21, 0x00}, {22, 0x00}, {23, 0x18}, {26, 0x04}, {28, 0x27}}};  // month, day, hour, ms, us
  for (const auto& [offset, value] : corruptions) {
    auto p = good;
    p[offset] = value;
    PacketPoints out;
    const auto res = decode_rs16_msop(p, Rs16Calibration{}, Rs16DecodeOptions{}, out);
    ASSERT_FALSE(res.has_value()) << offset;
    EXPECT_EQ(res.error(), Rs16Error::kCorruptTimestamp);
    EXPECT_EQ(out.count, 0);
  }
}

TEST(RobosenseMsop, TruncatedAndOversizePacketsAreRejected) {
  const auto p = encode_rs16_msop(test::rs16_spinning_spec(kStamp, 0, 40));
  PacketPoints out;
  for (const std::size_t n : {0UL, 8UL, 42UL, 1206UL, 1247UL}) {
    const auto res = decode_rs16_msop(ByteSpan(p).first(n), Rs16Calibration{}, {}, out);
    ASSERT_FALSE(res.has_value()) << n;
    EXPECT_EQ(res.error(), Rs16Error::kWrongSize);
  }
  std::array<std::uint8_t, 1290> longer{};
  std::copy(p.begin(), p.end(), longer.begin());
  EXPECT_EQ(decode_rs16_msop(longer, Rs16Calibration{}, {}, out).error(), Rs16Error::kWrongSize);
}

TEST(RobosenseMsop, WrongMagicAndHeliosAreRejected) {
  const auto good = encode_rs16_msop(test::rs16_spinning_spec(kStamp, 0, 40));
  PacketPoints out;
  auto helios = good;
  helios[3] = 0x5A;  // 55 AA 05 5A: RS-Helios-16P
  EXPECT_EQ(decode_rs16_msop(helios, Rs16Calibration{}, {}, out).error(),
            Rs16Error::kHelios16pPacket);
  auto wrong = good;
  wrong[7] = 0xA1;
  EXPECT_EQ(decode_rs16_msop(wrong, Rs16Calibration{}, {}, out).error(), Rs16Error::kWrongMagic);
  const auto difop = encode_rs16_difop(Rs16DifopSpec{});
  EXPECT_EQ(decode_rs16_msop(difop, Rs16Calibration{}, {}, out).error(), Rs16Error::kWrongMagic);
}

TEST(RobosenseMsop, BadBlocksAreCountedAndTheRestKept) {
  auto p = encode_rs16_msop(test::rs16_spinning_spec(kStamp, 1000, 40));
  p[42 + 100 * 3] = 0x00;      // block 3 flag
  p[42 + 100 * 7 + 2] = 0x8D;  // block 7 azimuth 0x8D.. > 35999
  PacketPoints out;
  const auto res = decode_rs16_msop(p, Rs16Calibration{}, Rs16DecodeOptions{}, out);
  ASSERT_TRUE(res.has_value());
  EXPECT_EQ(out.bad_blocks, 2);
  ASSERT_EQ(out.count, 10 * 32);
  // Block 4's first point follows block 2's 32 points and keeps its own time slot.
  EXPECT_EQ(out.points[3 * 32].time_ns, 8 * 55'500);
  EXPECT_EQ(out.points[3 * 32].azimuth_cdeg, 1000 + 4 * 40);
  // Block 2 is followed by a bad block: its interpolation uses the nominal step (39.96).
  EXPECT_EQ(out.points[2 * 32 + 16].azimuth_cdeg, std::lround(1080 + 39.96 * 0.5));
  EXPECT_EQ(out.last_azimuth_cdeg, 1000 + 11 * 40);
  for (std::size_t b = 0; b < 12; ++b) {
    p[42 + 100 * b] = 0x00;
  }
  EXPECT_EQ(decode_rs16_msop(p, Rs16Calibration{}, {}, out).error(), Rs16Error::kNoValidBlocks);
  EXPECT_EQ(out.bad_blocks, 12);
}

TEST(RobosenseMsop, RangeFilterCountsDroppedReturns) {
  auto spec = test::rs16_spinning_spec(kStamp, 0, 40, 2000);  // 10 m and beyond
  spec.distance_raw[0][0] = 0;                                // no return
  spec.distance_raw[0][1] = 79;                               // 0.395 m < 0.4
  spec.distance_raw[0][2] = 80;                               // 0.4 m: kept
  spec.distance_raw[0][3] = 26001;                            // 130.005 m > 130
  PacketPoints out;
  Rs16DecodeOptions opt;
  ASSERT_TRUE(decode_rs16_msop(encode_rs16_msop(spec), Rs16Calibration{}, opt, out).has_value());
  EXPECT_EQ(out.filtered_points, 3);
  EXPECT_EQ(out.count, 384 - 3);
  EXPECT_FLOAT_EQ(out.points[0].range, 0.4F);
  EXPECT_EQ(out.points[0].time_ns, 2 * 2'800);
  opt.max_range_m = 10.0;  // raw 2000 = 10 m exactly is kept, everything farther dropped
  ASSERT_TRUE(decode_rs16_msop(encode_rs16_msop(spec), Rs16Calibration{}, opt, out).has_value());
  EXPECT_EQ(out.count, 1);
  EXPECT_EQ(out.filtered_points, 383);
}

}  // namespace
}  // namespace lins
