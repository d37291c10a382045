// ImuSampleExtractor and the counter / sample-time unwrappers.
#include "drivers/xsens/imu_sample_extractor.hpp"

#include <gtest/gtest.h>

#include <string>

#include "drivers/xsens/xbus_framer.hpp"
#include "drivers/xsens/xbus_writer.hpp"
#include "tests/support/shared_data.hpp"

namespace lins::xsens {
namespace {

TEST(XsensImuExtractor, PacketCounterUnwrapsForwardAndToleratesSmallBackSteps) {
  PacketCounterUnwrapper u;
  EXPECT_EQ(u.unwrap(65534), 65534U);
  EXPECT_EQ(u.unwrap(65535), 65535U);
  EXPECT_EQ(u.unwrap(0), 65536U);  // wrap
  EXPECT_EQ(u.last_step(), 1);
  EXPECT_EQ(u.unwrap(10), 65546U);
  EXPECT_EQ(u.unwrap(5), 65541U);  // reordered: small step back, not a wrap
  EXPECT_EQ(u.last_step(), -5);
  EXPECT_EQ(u.unwrap(40000), 65536U + 40000U);  // +39995: forward (< 32768 back rule)
}

TEST(XsensImuExtractor, SampleTimeUnwrapsAtTwoToThe32) {
  SampleTimeUnwrapper u;
  EXPECT_EQ(u.unwrap(4294967200U), 4294967200LL);
  EXPECT_EQ(u.unwrap(4U), 4294967300LL);
  EXPECT_EQ(u.unwrap(29U), 4294967325LL);
}

MtData2Message message(std::uint16_t counter, bool imu) {
  MtData2Builder b;
  (void)b.add_u16(xdi::kPacketCounter, counter);
  (void)b.add_u32(xdi::kSampleTimeFine, 25U * counter);
  (void)b.add_u8(xdi::kStatusByte, 0x05);
  if (imu) {
    (void)b.add_vec3(xdi::kAcceleration, 0.1, 0.2, 9.8);
    (void)b.add_vec3(xdi::kRateOfTurn, 0.01, 0.02, 0.03);
  }
  return *decode_mtdata2(b.payload());
}

TEST(XsensImuExtractor, SamplesGapsAndNonImuMessages) {
  ImuSampleExtractor x;
  const auto s0 = x.process(message(65534, true), 1000);
  ASSERT_TRUE(s0.has_value());
  EXPECT_EQ(s0->time, 1000);
  EXPECT_EQ(s0->accel[2], static_cast<double>(9.8F));
  EXPECT_EQ(s0->gyro[0], static_cast<double>(0.01F));
  EXPECT_EQ(s0->status_word, 0x05U);                                 // from StatusByte
  EXPECT_FALSE(x.process(message(65535, false), 2000).has_value());  // GNSS-only message
  const auto s2 = x.process(message(3, true), 3000);                 // 0, 1, 2 lost
  ASSERT_TRUE(s2.has_value());
  EXPECT_EQ(s2->packet_counter, 65539U);
  EXPECT_EQ(x.stats().messages, 3U);
  EXPECT_EQ(x.stats().imu_samples, 2U);
  EXPECT_EQ(x.stats().without_imu, 1U);
  EXPECT_EQ(x.stats().lost_messages, 3U);
  EXPECT_EQ(x.last_sample_time_ticks(), 75);
}

TEST(XsensImuExtractor, AarondewindtCaptureGapOf7054Messages) {
  LINS_REQUIRE_SHARED_FILE(bin, "xsens/aarondewindt_mti_400hz_raw.bin");
  const std::string s = lins::test::read_file(bin);
  XbusFramer framer;
  ImuSampleExtractor x;
  std::uint64_t samples = 0;
  framer.push(ByteSpan(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()),
              [&](const XbusFrame& f) {
                const auto m = decode_mtdata2(f.payload);
                if (m && x.process(*m, 0)) ++samples;
              });
  EXPECT_EQ(samples, 4023U);
  EXPECT_EQ(x.stats().lost_messages, 7054U);  // PacketCounter jumps by 7055
  EXPECT_EQ(x.stats().counter_repeats, 0U);
}

}  // namespace
}  // namespace lins::xsens
