// Writer: the worked frames of wire-formats.md §3.2 and the fixed-point examples of §3.6.
#include "drivers/xsens/xbus_writer.hpp"

#include <gtest/gtest.h>

#include <array>
#include <numeric>

#include "drivers/xsens/mtdata2_numbers.hpp"
#include "drivers/xsens/utc_time.hpp"
#include "tests/xsens/test_bytes.hpp"

namespace lins::xsens {
namespace {

using test::command;
using test::hex;

TEST(XsensWriter, WorkedCommandFramesFromSpec) {
  EXPECT_EQ(command(write_go_to_config), hex("FA FF 30 00 D1"));
  EXPECT_EQ(command(write_go_to_measurement), hex("FA FF 10 00 F1"));
  EXPECT_EQ(command(write_req_did), hex("FA FF 00 00 01"));
  EXPECT_EQ(command(write_req_fw_rev), hex("FA FF 12 00 EF"));
  EXPECT_EQ(command(write_req_product_code), hex("FA FF 1C 00 E5"));
  EXPECT_EQ(command(write_req_output_configuration), hex("FA FF C0 00 41"));
  EXPECT_EQ(command(write_wake_up_ack), hex("FA FF 3F 00 C2"));
  EXPECT_EQ(test::frame(mid::kWakeUp, {}), hex("FA FF 3E 00 C3"));
  EXPECT_EQ(test::frame(mid::kGoToConfigAck, {}), hex("FA FF 31 00 D0"));
  EXPECT_EQ(test::frame(mid::kGoToMeasurementAck, {}), hex("FA FF 11 00 F0"));
}

TEST(XsensWriter, SetOutputConfigurationWorkedFrame) {
  const std::array<OutputConfigEntry, 5> e{
      {{0x1020, 0xFFFF}, {0x1060, 0xFFFF}, {0x2010, 100}, {0x4020, 100}, {0x8020, 100}}};
  std::array<std::uint8_t, 64> out{};
  const std::size_t n = write_set_output_configuration(e, out);
  EXPECT_EQ(std::vector<std::uint8_t>(out.begin(), out.begin() + static_cast<long>(n)),
            hex("FA FF C0 14 10 20 FF FF 10 60 FF FF 20 10 00 64 40 20 00 64 80 20 00 64 35"));
}

TEST(XsensWriter, TooManyOutputEntriesRejected) {
  std::array<OutputConfigEntry, 33> e{};
  std::array<std::uint8_t, 200> out{};
  EXPECT_EQ(write_set_output_configuration(e, out), 0U);
  EXPECT_EQ(write_set_output_configuration(std::span(e).first(32), out), 5U + 128U);
}

TEST(XsensWriter, ExtendedLengthHeaders) {
  for (const auto& [n, header] : std::vector<std::pair<std::size_t, std::string>>{
           {300, "FA FF 36 FF 01 2C"}, {255, "FA FF 36 FF 00 FF"}, {254, "FA FF 36 FE"}}) {
    std::vector<std::uint8_t> payload(n);
    std::iota(payload.begin(), payload.end(), std::uint8_t{7});
    const auto f = test::frame(mid::kMtData2, payload);
    const auto h = hex(header);
    ASSERT_EQ(f.size(), n + h.size() + 1) << n;
    EXPECT_TRUE(std::equal(h.begin(), h.end(), f.begin())) << n;
    const unsigned sum = std::accumulate(f.begin() + 1, f.end(), 0U);
    EXPECT_EQ(sum % 256U, 0U) << n;
  }
  EXPECT_EQ(xbus_frame_size(255), 262U);
}

TEST(XsensWriter, OutputTooSmallWritesNothing) {
  std::array<std::uint8_t, 4> out{};
  EXPECT_EQ(write_go_to_config(out), 0U);
  std::array<std::uint8_t, 5> ok{};
  EXPECT_EQ(write_go_to_config(ok), 5U);
}

TEST(XsensWriter, FixedPointExamplesFromSpec) {
  std::array<std::uint8_t, 8> b{};
  store_mtdata2_value(b, 0, NumberFormat::kFp1220, 9.81);
  EXPECT_EQ(std::vector<std::uint8_t>(b.begin(), b.begin() + 4), hex("00 9C F5 C3"));
  store_mtdata2_value(b, 0, NumberFormat::kFp1632, -1.5);
  EXPECT_EQ(std::vector<std::uint8_t>(b.begin(), b.begin() + 6), hex("80 00 00 00 FF FE"));
  EXPECT_DOUBLE_EQ(load_mtdata2_value(b, 0, NumberFormat::kFp1632), -1.5);
}

TEST(XsensWriter, FixedPointSaturates) {
  std::array<std::uint8_t, 8> b{};
  store_mtdata2_value(b, 0, NumberFormat::kFp1220, 1e6);
  EXPECT_EQ(load_be<std::int32_t>(b, 0), INT32_MAX);
  store_mtdata2_value(b, 0, NumberFormat::kFp1632, -1e9);
  EXPECT_DOUBLE_EQ(load_mtdata2_value(b, 0, NumberFormat::kFp1632), -32768.0);
}

TEST(XsensWriter, BuilderPacketLayout) {
  MtData2Builder b;
  ASSERT_TRUE(b.add_u16(xdi::kPacketCounter, 43398));
  ASSERT_TRUE(b.add_u32(xdi::kSampleTimeFine, 51703123));
  ASSERT_TRUE(b.add_utc_time(UtcTimeFields{121900000, 2019, 1, 20, 13, 47, 24, 0x37}));
  ASSERT_TRUE(b.add_u32(xdi::kStatusWord, 0x01800007));
  const auto p = b.payload();
  EXPECT_EQ(std::vector<std::uint8_t>(p.begin(), p.end()),
            hex("10 20 02 A9 86  10 60 04 03 14 ED 53  10 10 0C 07 44 0B E0 07 E3 01 14 0D 2F 18 37"
                "  E0 20 04 01 80 00 07"));
}

TEST(XsensWriter, BuilderRefusesWhatDoesNotFit) {
  MtData2Builder b;
  std::vector<std::uint8_t> big(256);
  EXPECT_FALSE(b.add_raw(0x7020, big));
  big.resize(255);
  std::size_t added = 0;
  while (b.add_raw(0x7020, big)) ++added;
  EXPECT_EQ(added, MtData2Builder::kCapacity / 258);
  EXPECT_EQ(b.payload().size(), added * 258);
  b.clear();
  EXPECT_TRUE(b.payload().empty());
}

TEST(XsensWriter, UtcFieldsRoundTripThroughUnixTime) {
  const UtcTimeFields f{121900000, 2019, 1, 20, 13, 47, 24, 0x37};
  const auto t = utc_fields_to_time_ns(f);
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(*t, 1547992044121900000LL);  // date -u -d 2019-01-20T13:47:24Z +%s = 1547992044
  EXPECT_EQ(time_ns_to_utc_fields(*t, 0x37), f);
  const UtcTimeFields leap{0, 2024, 2, 29, 23, 59, 59, 4};
  EXPECT_EQ(time_ns_to_utc_fields(*utc_fields_to_time_ns(leap), 4), leap);
  EXPECT_FALSE(utc_fields_to_time_ns({0, 2023, 2, 29, 0, 0, 0, 4}).has_value());
  EXPECT_FALSE(utc_fields_to_time_ns({0, 2023, 13, 1, 0, 0, 0, 4}).has_value());
  EXPECT_FALSE(utc_fields_to_time_ns({1000000000, 2023, 1, 1, 0, 0, 0, 4}).has_value());
}

// Regression (fuzz_mtdata2): a UtcTime year beyond the int64 nanosecond range (the field is a
// uint16, so up to 65535) was multiplied into a signed overflow. It must be refused instead.
TEST(XsensWriter, UtcYearsOutsideTheNanosecondRangeAreRefused) {
  EXPECT_FALSE(utc_fields_to_time_ns({0, 65535, 12, 31, 23, 59, 59, 4}).has_value());
  EXPECT_FALSE(utc_fields_to_time_ns({0, 2263, 1, 1, 0, 0, 0, 4}).has_value());
  EXPECT_FALSE(utc_fields_to_time_ns({0, 1600, 1, 1, 0, 0, 0, 4}).has_value());
  // The last whole day inside the range still converts: 2262-04-10 = day 106 750 after 1970.
  const auto last = utc_fields_to_time_ns({0, 2262, 4, 10, 0, 0, 0, 4});
  ASSERT_TRUE(last.has_value());
  EXPECT_EQ(*last, 106750LL * 86400 * 1'000'000'000LL);
}

}  // namespace
}  // namespace lins::xsens
