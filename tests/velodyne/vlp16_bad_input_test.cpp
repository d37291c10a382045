// Table-driven bad input (wire-formats.md §4.1): wrong sizes, corrupt blocks, out-of-range
// azimuths and timestamps, glitches and gaps, garbage. Never a crash; good blocks survive.
#include <gtest/gtest.h>

#include <ostream>
#include <random>
#include <vector>

#include "drivers/velodyne/vlp16_decoder.hpp"
#include "drivers/velodyne/vlp16_encoder.hpp"
#include "lins/common/bytes.hpp"
#include "tests/velodyne/vlp16_test_util.hpp"

namespace lins {
namespace {

namespace L = vlp16_layout;
using test::make_single_spec;

std::vector<std::uint8_t> good_packet() {
  const auto a = encode_vlp16_data_packet(make_single_spec(1000, 40));
  return {a.begin(), a.end()};
}

TEST(Vlp16BadInput, WrongSizesAreRejected) {
  const Vlp16Decoder decoder(Vlp16DecoderOptions{});
  PacketPoints out;
  Vlp16DecoderStats stats;
  for (const std::size_t size : {0UL, 1UL, 512UL, 1205UL, 1207UL, 1248UL}) {
    std::vector<std::uint8_t> bytes = good_packet();
    bytes.resize(size, 0);
    const auto r = decoder.decode(bytes, out);
    ASSERT_FALSE(r.has_value()) << size;
    EXPECT_EQ(r.error(), Vlp16Error::kWrongSize);
    stats.add(r, out);
  }
  EXPECT_EQ(stats.wrong_size, 6U);
  EXPECT_EQ(stats.packets, 0U);
}

struct BlockCorruption {
  const char* name;
  std::size_t block;
  std::uint16_t flag;
  std::uint16_t azimuth;
  bool rejected;
};

void PrintTo(const BlockCorruption& c, std::ostream* os) {
  *os << c.name;
}

class Vlp16BlockCorruption : public ::testing::TestWithParam<BlockCorruption> {};

TEST_P(Vlp16BlockCorruption, OnlyTheBadBlockIsDropped) {
  const auto& c = GetParam();
  auto bytes = good_packet();
  store_le<std::uint16_t>(bytes, c.block * 100, c.flag);
  store_le<std::uint16_t>(bytes, c.block * 100 + 2, c.azimuth);
  const Vlp16Decoder decoder(Vlp16DecoderOptions{});
  PacketPoints out;
  const auto r = decoder.decode(bytes, out);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(out.bad_blocks, c.rejected ? 1 : 0);
  EXPECT_EQ(out.count, c.rejected ? 352 : 384);
  // Good blocks keep their times and ranges; no point from the bad block.
  for (std::size_t i = 0; i < out.count; ++i) {
    const auto block = static_cast<std::size_t>(out.points[i].time_ns / 110'592);
    if (c.rejected) {
      EXPECT_NE(block, c.block);
    }
    EXPECT_NEAR(out.points[i].range, (1000 + 37 * block + 11 * (i % 32)) * 0.002, 1e-5);
  }
  // Neighbours of a rejected block interpolate with the packet-wide rate (40), never across it.
  if (c.rejected && c.block > 0) {
    const LidarPoint& p = out.points[(c.block - 1) * 32 + 31];
    EXPECT_EQ(p.azimuth_cdeg, 1000 + 40 * (c.block - 1) + 33);  // 40 * 89.856 / 110.592 = 32.5
  }
}

INSTANTIATE_TEST_SUITE_P(Table, Vlp16BlockCorruption,
                         ::testing::Values(BlockCorruption{"BadFlagMiddle", 5, 0xDDFF, 1200, true},
                                           BlockCorruption{"BadFlagFirst", 0, 0x0000, 1000, true},
                                           BlockCorruption{"BadFlagLast", 11, 0xEEFE, 1440, true},
                                           BlockCorruption{"Azimuth36001", 7, 0xEEFF, 36001, true},
                                           BlockCorruption{"Azimuth65535", 3, 0xEEFF, 65535, true},
                                           BlockCorruption{"GoodBlock", 4, 0xEEFF, 1160, false}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

// The VeloView capture sends exactly 36000 at the wrap (35920, 36000, 80): read it as 0.
TEST(Vlp16BadInput, Azimuth36000IsTheWrapNotAnError) {
  auto spec = make_single_spec(35800, 40);
  auto bytes = encode_vlp16_data_packet(spec);
  store_le<std::uint16_t>(bytes, 5 * 100 + 2, 36000);  // block 5 = 35800 + 200 = 36000
  const Vlp16Decoder decoder(Vlp16DecoderOptions{});
  PacketPoints out;
  ASSERT_TRUE(decoder.decode(bytes, out).has_value());
  EXPECT_EQ(out.bad_blocks, 0);
  EXPECT_EQ(out.points[5 * 32].azimuth_cdeg, 0);
  EXPECT_EQ(out.points[4 * 32 + 31].azimuth_cdeg, 35993);  // 35960 + 32.5
}

TEST(Vlp16BadInput, GlitchAndGapUseThePacketRate) {
  auto spec = make_single_spec(1000, 40);
  spec.azimuth_cdeg[6] = 700;  // backwards glitch: 5->6 and 6->7 are not interpolated
  const Vlp16Decoder decoder(Vlp16DecoderOptions{});
  PacketPoints out;
  ASSERT_TRUE(decoder.decode(encode_vlp16_data_packet(spec), out).has_value());
  EXPECT_EQ(out.points[5 * 32 + 31].azimuth_cdeg, 1200 + 33);
  EXPECT_EQ(out.points[6 * 32 + 31].azimuth_cdeg, 700 + 33);
  spec = make_single_spec(1000, 40);
  for (std::size_t b = 6; b < 12; ++b)
    spec.azimuth_cdeg[b] = static_cast<std::uint16_t>(9000 + 40 * b);
  ASSERT_TRUE(decoder.decode(encode_vlp16_data_packet(spec), out).has_value());  // FOV gap
  EXPECT_EQ(out.points[5 * 32 + 31].azimuth_cdeg, 1200 + 33);
  EXPECT_EQ(out.points[6 * 32 + 31].azimuth_cdeg, 9240 + 33);
}

TEST(Vlp16BadInput, DualPairWithOneBadBlockKeepsTheOther) {
  auto spec = make_single_spec(0, 0, L::kReturnDual);
  for (std::size_t k = 0; k < 6; ++k) {
    spec.azimuth_cdeg[2 * k] = spec.azimuth_cdeg[2 * k + 1] = static_cast<std::uint16_t>(40 * k);
    spec.distance_raw[2 * k + 1] = spec.distance_raw[2 * k];
  }
  auto bytes = encode_vlp16_data_packet(spec);
  store_le<std::uint16_t>(bytes, 2 * 100, 0x1234);  // block 2 (last return of column 1)
  const Vlp16Decoder decoder(Vlp16DecoderOptions{});
  PacketPoints out;
  ASSERT_TRUE(decoder.decode(bytes, out).has_value());
  EXPECT_EQ(out.bad_blocks, 1);
  EXPECT_EQ(out.count, 6 * 32);  // identical pairs emitted once; column 1 from block 3 alone
  for (std::size_t i = 32; i < 64; ++i) {
    EXPECT_EQ(out.points[i].return_flags, kReturnStrongest);
  }
  EXPECT_EQ(out.points[0].return_flags, kReturnLast | kReturnStrongest);
}

TEST(Vlp16BadInput, TimestampPastTheHourIsRejected) {
  auto bytes = good_packet();
  store_le<std::uint32_t>(bytes, 1200, 3'600'000'000U);
  const Vlp16Decoder decoder(Vlp16DecoderOptions{});
  PacketPoints out;
  const auto r = decoder.decode(bytes, out);
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error(), Vlp16Error::kTimestampOutOfRange);
  store_le<std::uint32_t>(bytes, 1200, 3'599'999'999U);
  EXPECT_TRUE(decoder.decode(bytes, out).has_value());
}

TEST(Vlp16BadInput, GarbageAndAllBadBlocks) {
  const Vlp16Decoder decoder(Vlp16DecoderOptions{});
  PacketPoints out;
  Vlp16DecoderStats stats;
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> byte(0, 255);
  std::size_t rejected = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::uint8_t> bytes(1206);
    for (auto& b : bytes) b = static_cast<std::uint8_t>(byte(rng));
    store_le<std::uint32_t>(bytes, 1200, 1000U);
    const auto r = decoder.decode(bytes, out);
    stats.add(r, out);
    rejected += !r.has_value() && r.error() == Vlp16Error::kNoValidBlocks ? 1U : 0U;
    if (r.has_value()) {
      EXPECT_LE(out.count, PacketPoints::kCapacity);
    }
  }
  EXPECT_EQ(rejected, 200U);  // P(FF EE somewhere) ~ 12/65536 per packet
  EXPECT_EQ(stats.no_valid_blocks, 200U);
  auto bytes = good_packet();
  for (std::size_t b = 0; b < 12; ++b) bytes[b * 100] = 0;
  const auto r = decoder.decode(bytes, out);
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error(), Vlp16Error::kNoValidBlocks);
  EXPECT_STREQ(to_string(r.error()), "no valid data block");
}

}  // namespace
}  // namespace lins
