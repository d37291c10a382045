// RoboSense calendar timestamps: the worked example of wire-formats.md §2.3, range checks,
// leap years and the encoder's inverse conversion.
#include "drivers/robosense/rs16_time.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>

namespace lins {
namespace {

constexpr std::array<std::uint8_t, 10> kWorkedExample{0x13, 0x01, 0x14, 0x0D, 0x2F,
                                                      0x18, 0x00, 0x79, 0x03, 0x84};

TEST(RobosenseTime, WorkedExampleFromSpec) {
  const Rs16CalendarTime t = read_rs16_calendar(kWorkedExample, 0);
  EXPECT_EQ(t.year, 2019);
  EXPECT_EQ(t.month, 1);
  EXPECT_EQ(t.day, 20);
  EXPECT_EQ(t.hour, 13);
  EXPECT_EQ(t.minute, 47);
  EXPECT_EQ(t.second, 24);
  EXPECT_EQ(t.millisecond, 121);  // 00 79, big-endian
  EXPECT_EQ(t.microsecond, 900);  // 03 84, big-endian
  const auto ns = rs16_calendar_to_utc_ns(t);
  ASSERT_TRUE(ns.has_value());
  EXPECT_EQ(ns.value(), 1'547'992'044'121'900LL * kNsPerUs);
}

TEST(RobosenseTime, WriteReadsBackTheSameBytes) {
  std::array<std::uint8_t, 10> out{};
  write_rs16_calendar(out, 0, read_rs16_calendar(kWorkedExample, 0));
  EXPECT_EQ(out, kWorkedExample);
}

TEST(RobosenseTime, FromUtcIsTheInverse) {
  const Rs16CalendarTime t = rs16_calendar_from_utc_ns(1'547'992'044'121'900LL * kNsPerUs + 999);
  std::array<std::uint8_t, 10> out{};
  write_rs16_calendar(out, 0, t);
  EXPECT_EQ(out, kWorkedExample);  // sub-microsecond part truncated
}

TEST(RobosenseTime, RoundTripAcrossLeapDaysAndCenturies) {
  // Dates chosen around Feb 29 of leap years, the 2100 non-leap year and year/month ends.
  const std::array<std::array<unsigned, 3>, 8> dates{{{2000, 2, 29},
                                                      {2000, 12, 31},
                                                      {2019, 3, 1},
                                                      {2024, 2, 29},
                                                      {2099, 12, 31},
                                                      {2100, 2, 28},
                                                      {2100, 3, 1},
                                                      {2255, 12, 31}}};
  for (const auto& d : dates) {
    Rs16CalendarTime t;
    t.year = static_cast<std::uint16_t>(d[0]);
    t.month = static_cast<std::uint8_t>(d[1]);
    t.day = static_cast<std::uint8_t>(d[2]);
    t.hour = 23;
    t.minute = 59;
    t.second = 59;
    t.millisecond = 999;
    t.microsecond = 999;
    const auto ns = rs16_calendar_to_utc_ns(t);
    ASSERT_TRUE(ns.has_value()) << d[0] << "-" << d[1] << "-" << d[2];
    const Rs16CalendarTime back = rs16_calendar_from_utc_ns(ns.value());
    EXPECT_EQ(back.year, t.year);
    EXPECT_EQ(back.month, t.month);
    EXPECT_EQ(back.day, t.day);
    EXPECT_EQ(back.second, 59);
    // One microsecond later is the next day at midnight.
    const Rs16CalendarTime next = rs16_calendar_from_utc_ns(ns.value() + kNsPerUs);
    EXPECT_EQ(next.hour, 0);
    EXPECT_EQ(next.millisecond, 0);
    const bool month_end = d[2] == days_in_month(d[0], d[1]);
    EXPECT_EQ(next.day, month_end ? 1U : d[2] + 1);
    EXPECT_EQ(next.month, month_end ? (d[1] % 12 + 1) : d[1]);
    EXPECT_EQ(next.year, month_end && d[1] == 12 ? d[0] + 1 : d[0]);
  }
}

TEST(RobosenseTime, KnownEpochValues) {
  EXPECT_EQ(days_from_civil(1970, 1, 1), 0);
  EXPECT_EQ(days_from_civil(2000, 1, 1), 10957);
  EXPECT_EQ(days_from_civil(2100, 3, 1) - days_from_civil(2100, 2, 28), 1);  // 2100 not leap
  EXPECT_EQ(days_from_civil(2000, 3, 1) - days_from_civil(2000, 2, 28), 2);  // 2000 leap
}

TEST(RobosenseTime, EachCorruptFieldIsRejected) {
  struct Corruption {
    std::size_t offset;
    std::uint8_t value;
    const char* what;
  };
  const std::array<Corruption, 9> cases{{{1, 0, "month 0"},
                                         {1, 13, "month 13"},
                                         {2, 0, "day 0"},
                                         {2, 32, "day 32"},
                                         {3, 24, "hour 24"},
                                         {4, 60, "minute 60"},
                                         {5, 61, "second 61"},
                                         {6, 0x03, "ms 1000 (03 E8)"},
                                         {8, 0x04, "us 1024 (04 00)"}}};
  for (const auto& c : cases) {
    auto bytes = kWorkedExample;
    bytes[c.offset] = c.value;
    if (c.offset == 6) {
      bytes[7] = 0xE8;  // 03 E8 = 1000 ms
    }
    if (c.offset == 8) {
      bytes[9] = 0x00;  // 04 00 = 1024 us
    }
    const auto ns = rs16_calendar_to_utc_ns(read_rs16_calendar(bytes, 0));
    ASSERT_FALSE(ns.has_value()) << c.what;
    EXPECT_EQ(ns.error(), Rs16Error::kCorruptTimestamp);
  }
}

TEST(RobosenseTime, DayOfMonthDependsOnMonthAndLeapYear) {
  Rs16CalendarTime t;
  t.year = 2019;
  t.month = 2;
  t.day = 29;
  EXPECT_FALSE(rs16_calendar_to_utc_ns(t).has_value());
  t.year = 2020;
  EXPECT_TRUE(rs16_calendar_to_utc_ns(t).has_value());
  t.month = 4;
  t.day = 31;
  EXPECT_FALSE(rs16_calendar_to_utc_ns(t).has_value());
}

TEST(RobosenseTime, BoundaryValuesAreAccepted) {
  Rs16CalendarTime t;
  t.year = 2000;
  t.month = 12;
  t.day = 31;
  t.hour = 23;
  t.minute = 59;
  t.second = 60;  // leap second, mapped onto the next minute like timegm
  t.millisecond = 999;
  t.microsecond = 999;
  const auto ns = rs16_calendar_to_utc_ns(t);
  ASSERT_TRUE(ns.has_value());
  EXPECT_EQ(ns.value(), days_from_civil(2001, 1, 1) * 86'400 * kNsPerSec + 999'999 * kNsPerUs);
}

}  // namespace
}  // namespace lins
