// Rs16Decoder: the stateful stage's counters and calibration updates over a packet sequence.
#include "drivers/robosense/rs16_decoder.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "drivers/robosense/rs16_encoder.hpp"
#include "tests/robosense/rs16_test_scene.hpp"

namespace lins {
namespace {

constexpr TimeNs kStamp = 1'600'000'000LL * kNsPerSec;

TEST(RobosenseDriver, CountsEveryOutcome) {
  Rs16Decoder dec(Rs16DecoderOptions{});
  PacketPoints out;
  const auto good = encode_rs16_msop(test::rs16_spinning_spec(kStamp, 0, 40));

  ASSERT_TRUE(dec.decode_msop(good, out).has_value());  // before any DIFOP
  auto helios = good;
  helios[3] = 0x5A;
  EXPECT_FALSE(dec.decode_msop(helios, out).has_value());
  EXPECT_FALSE(dec.decode_msop(ByteSpan(good).first(100), out).has_value());
  auto corrupt = good;
  corrupt[21] = 13;  // month
  EXPECT_FALSE(dec.decode_msop(corrupt, out).has_value());
  auto one_bad = good;
  one_bad[42] = 0;
  ASSERT_TRUE(dec.decode_msop(one_bad, out).has_value());

  auto unflashed = encode_rs16_difop(Rs16DifopSpec{});
  std::fill_n(unflashed.begin() + rs16::kDifopVerticalAngles, 48, 0xFF);
  ASSERT_TRUE(dec.process_difop(unflashed).has_value());
  EXPECT_EQ(dec.calibration().source(), Rs16CalibrationSource::kNominal);
  Rs16DifopSpec spec;
  spec.vertical_angles_deg[15] = 1.25;
  ASSERT_TRUE(dec.process_difop(encode_rs16_difop(spec)).has_value());
  ASSERT_TRUE(dec.process_difop(encode_rs16_difop(spec)).has_value());  // same table again
  EXPECT_FALSE(dec.process_difop(good).has_value());                    // MSOP on DIFOP port
  ASSERT_TRUE(dec.decode_msop(good, out).has_value());

  const Rs16Stats& s = dec.stats();
  EXPECT_EQ(s.msop_packets, 6U);
  EXPECT_EQ(s.msop_decoded, 3U);
  EXPECT_EQ(s.msop_before_difop, 2U);
  EXPECT_EQ(s.helios_packets, 1U);
  EXPECT_EQ(s.wrong_size, 1U);
  EXPECT_EQ(s.corrupt_timestamps, 1U);
  EXPECT_EQ(s.bad_blocks, 1U);
  EXPECT_EQ(s.difop_packets, 4U);
  EXPECT_EQ(s.difop_decoded, 3U);
  EXPECT_EQ(s.wrong_magic, 1U);
  EXPECT_EQ(s.difop_angle_tables_rejected, 1U);
  EXPECT_EQ(s.calibration_changes, 1U);
  EXPECT_EQ(dec.calibration().source(), Rs16CalibrationSource::kDifop);
  EXPECT_NEAR(dec.geometry().ring_elevation_rad[8], 1.25 * 3.14159265358979 / 180.0, 1e-6);
  EXPECT_EQ(dec.device_info().rpm, 600);
}

TEST(RobosenseDriver, RejectsBadConfigAtStartUp) {
  Rs16DecoderOptions options;
  options.vertical_angles_deg = {0.0};
  EXPECT_THROW(Rs16Decoder{options}, std::invalid_argument);
}

}  // namespace
}  // namespace lins
