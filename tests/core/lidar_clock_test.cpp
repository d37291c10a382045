// LidarClock: the top of the hour in both directions, reordering, unlocked sensors, RS-16,
// receive (host) clock steps absorbed and sensor clock steps followed.
#include "lins/core/lidar_clock.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace lins {
namespace {

constexpr TimeNs kHour0 = 1'700'002'800LL * kNsPerSec;  // a top of the hour (multiple of 3600 s)
static_assert(kHour0 % kNsPerHour == 0);

LidarStamp velodyne(TimeNs true_time) {
  LidarStamp s;
  s.kind = LidarStamp::Kind::kMicrosPastHour;
  const TimeNs past = ((true_time % kNsPerHour) + kNsPerHour) % kNsPerHour;
  s.us_past_hour = static_cast<std::uint32_t>(past / kNsPerUs);
  return s;
}

TEST(LidarClock, HourRuleBothDirections) {
  const TimeNs just_before = kHour0 - 2 * kNsPerMs;
  const TimeNs just_after = kHour0 + 2 * kNsPerMs;
  // Sensor just after the hour, host still just before it.
  EXPECT_EQ(LidarClock::resolve_hour(1'000, just_before), kHour0 + kNsPerMs);
  // Sensor just before the hour, host already just after it.
  EXPECT_EQ(LidarClock::resolve_hour(3'599'999'000U, just_after), kHour0 - kNsPerMs);
  // Both on the same side.
  EXPECT_EQ(LidarClock::resolve_hour(1'000, just_after), kHour0 + kNsPerMs);
  EXPECT_EQ(LidarClock::resolve_hour(3'599'999'000U, just_before), kHour0 - kNsPerMs);
  // Mid-hour, 29 min apart: no correction.
  EXPECT_EQ(LidarClock::resolve_hour(60'000'000U, kHour0 + 30 * 60 * kNsPerSec),
            kHour0 + 60 * kNsPerSec);
}

/// Packets every 1.327 ms across the top of the hour; the host clock is `host_bias` off UTC
/// plus 0.3-1.3 ms latency: every packet must resolve to its true time, never an hour off.
void run_across_hour(TimeNs host_bias) {
  LidarClock clock;
  const TimeNs period = 1'327'104;
  std::uint64_t n = 0;
  for (TimeNs t = kHour0 - 200 * kNsPerMs; t < kHour0 + 200 * kNsPerMs; t += period, ++n) {
    const TimeNs latency = 300'000 + static_cast<TimeNs>(n % 7) * 150'000;
    const LidarTime r = clock.resolve(velodyne(t), t + host_bias + latency);
    ASSERT_EQ(r.time, t - t % kNsPerUs) << "bias " << host_bias << " packet " << n;
    ASSERT_TRUE(r.locked);
  }
  EXPECT_EQ(clock.stats().rollovers, 1U);
  EXPECT_EQ(clock.stats().reordered, 0U);
  EXPECT_EQ(clock.stats().unlocked_packets, 0U);
}

TEST(LidarClock, TopOfHourHostBehindOrAhead) {
  run_across_hour(0);
  run_across_hour(-150 * kNsPerMs);  // host before the hour while the sensor is past it
  run_across_hour(+150 * kNsPerMs);  // host past the hour while the sensor is before it
}

TEST(LidarClock, SmallDecreaseIsReorderingNotRollover) {
  LidarClock clock;
  const TimeNs t1 = kHour0 + 10 * kNsPerMs;
  const TimeNs t0 = kHour0 - 1 * kNsPerMs;  // from before the hour, arriving after t1
  EXPECT_EQ(clock.resolve(velodyne(t1), t1 + kNsPerMs).time, t1);
  EXPECT_EQ(clock.resolve(velodyne(t0), t1 + 2 * kNsPerMs).time, t0);  // not t0 + 1 h
  const TimeNs t2 = kHour0 + 9 * kNsPerMs;                             // same hour, older than t1
  EXPECT_EQ(clock.resolve(velodyne(t2), t1 + 3 * kNsPerMs).time, t2);
  EXPECT_EQ(clock.stats().reordered, 2U);
}

TEST(LidarClock, UnlockedSensorIsMappedOntoTheReceiveClock) {
  // Free-running sensor ~29.99 min ahead of the host (the worst case for the hour rule),
  // with latency jitter: resolved times keep the sensor's spacing, never flip by an hour, and
  // sit within the latency jitter of the receive times.
  LidarClock clock(250 * kNsPerMs);
  const TimeNs sensor_offset = 30 * 60 * kNsPerSec - 5 * kNsPerMs;
  const TimeNs period = 1'327'104;
  TimeNs prev = 0;
  for (int n = 0; n < 4000; ++n) {
    const TimeNs host = kHour0 + n * period;
    const TimeNs latency = 200'000 + (n * 7919 % 13) * 300'000;  // 0.2 .. 3.8 ms
    const LidarTime r = clock.resolve(velodyne(host + sensor_offset), host + latency);
    EXPECT_FALSE(r.locked);
    EXPECT_LE(r.time, host + latency);
    EXPECT_GE(r.time, host - kNsPerMs);
    if (n > 0) {
      EXPECT_NEAR(static_cast<double>(r.time - prev), static_cast<double>(period), 1e3);
    }
    prev = r.time;
  }
  EXPECT_EQ(clock.stats().unlocked_packets, 4000U);
  EXPECT_EQ(clock.stats().clock_steps, 0U);
}

TEST(LidarClock, GpsLockGainedIsAStepThenLocked) {
  LidarClock clock(250 * kNsPerMs);
  const TimeNs period = 1'327'104;
  int n = 0;
  for (; n < 1000; ++n) {  // free-running 7 min behind
    const TimeNs host = kHour0 + n * period;
    EXPECT_FALSE(clock.resolve(velodyne(host - 7 * 60 * kNsPerSec), host + kNsPerMs).locked);
  }
  for (; n < 2000; ++n) {  // locked to UTC (= host clock here)
    const TimeNs host = kHour0 + n * period;
    const LidarTime r = clock.resolve(velodyne(host), host + kNsPerMs);
    EXPECT_TRUE(r.locked) << n;
    EXPECT_EQ(r.time, host - host % kNsPerUs);
  }
  EXPECT_EQ(clock.stats().clock_steps, 1U);
  EXPECT_EQ(clock.stats().lock_changes, 1U);
}

/// A GPS-locked VLP-16 (sensor = true time) received with `latency(n)`, host clock stepped by
/// `step` from packet `at` on. Returns the largest |resolved - true| over the packets.
TimeNs worst_error_with_host_step(LidarClock& clock, TimeNs step, int at, int packets) {
  const TimeNs period = 1'327'104;
  TimeNs worst = 0;
  for (int n = 0; n < packets; ++n) {
    const TimeNs t = kHour0 + 20 * 60 * kNsPerSec + n * period;
    const TimeNs latency = 200'000 + (n * 7919 % 13) * 100'000;
    const LidarTime r = clock.resolve(velodyne(t), t + latency + (n >= at ? step : 0));
    EXPECT_TRUE(r.locked) << n;
    const TimeNs e = r.time - (t - t % kNsPerUs);
    worst = std::max(worst, e < 0 ? -e : e);
  }
  return worst;
}

TEST(LidarClock, ReceiveClockStepBackIsAbsorbed) {
  // NTP steps the host clock back 1 s under a GPS-locked sensor: the resolved times stay on the
  // sensor's timeline (no 1 s jump back, still locked), the step is counted, not a clock step.
  LidarClock clock(250 * kNsPerMs);
  EXPECT_EQ(worst_error_with_host_step(clock, -kNsPerSec, 2000, 6000), 0);
  EXPECT_EQ(clock.stats().receive_steps, 1U);
  EXPECT_EQ(clock.stats().clock_steps, 0U);
  EXPECT_EQ(clock.stats().lock_changes, 0U);
  EXPECT_LE(std::llabs(clock.stats().receive_correction_ns - kNsPerSec), kNsPerUs);  // us stamps
  EXPECT_LE(std::llabs(clock.stats().offset_ns - 200'000), 1'000);
}

TEST(LidarClock, ReceiveClockStepForwardIsAbsorbed) {
  LidarClock clock(250 * kNsPerMs);
  EXPECT_EQ(worst_error_with_host_step(clock, 2 * kNsPerSec, 2000, 6000), 0);
  EXPECT_EQ(clock.stats().receive_steps, 1U);
  EXPECT_EQ(clock.stats().clock_steps, 0U);
  EXPECT_LE(std::llabs(clock.stats().receive_correction_ns + 2 * kNsPerSec), kNsPerUs);
}

TEST(LidarClock, UnlockedSensorKeepsItsSpacingAcrossAHostStep) {
  // Free-running sensor 7 min ahead, mapped onto the host clock; the host steps back 1 s: the
  // mapped times keep the sensor spacing (no 1 s jump back), on the pre-step receive clock.
  LidarClock clock(250 * kNsPerMs);
  const TimeNs period = 1'327'104;
  TimeNs prev = 0;
  for (int n = 0; n < 6000; ++n) {
    const TimeNs host = kHour0 + n * period;
    const TimeNs latency = 200'000 + (n * 7919 % 13) * 100'000;
    const LidarTime r = clock.resolve(velodyne(host + 7 * 60 * kNsPerSec),
                                      host + latency - (n >= 3000 ? kNsPerSec : 0));
    EXPECT_FALSE(r.locked);
    if (n > 0) {
      EXPECT_NEAR(static_cast<double>(r.time - prev), static_cast<double>(period), 1e3) << n;
    }
    EXPECT_LE(std::llabs(r.time - (host + 200'000)), 1'300'000) << n;
    prev = r.time;
  }
  EXPECT_EQ(clock.stats().receive_steps, 1U);
  EXPECT_EQ(clock.stats().clock_steps, 0U);
}

TEST(LidarClock, RoboSenseUtcPassesThroughWithTheSameCheck) {
  LidarClock clock;
  LidarStamp s;
  s.kind = LidarStamp::Kind::kUtcNs;
  s.utc_ns = 1'547'992'044'121'900'000;
  const LidarTime r = clock.resolve(s, s.utc_ns + 2 * kNsPerMs);
  EXPECT_EQ(r.time, s.utc_ns);
  EXPECT_TRUE(r.locked);
  // An unsynchronised RS-16 starting at 2000-01-01: mapped onto the receive clock.
  LidarClock unsynced;
  LidarStamp u;
  u.kind = LidarStamp::Kind::kUtcNs;
  u.utc_ns = 946'684'800LL * kNsPerSec;
  const LidarTime m = unsynced.resolve(u, s.utc_ns);
  EXPECT_FALSE(m.locked);
  EXPECT_EQ(m.time, s.utc_ns);
}

TEST(LidarClock, OutOfRangeStampIsFlagged) {
  LidarClock clock;
  LidarStamp s;
  s.us_past_hour = 3'600'000'000U;
  const LidarTime r = clock.resolve(s, kHour0);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.time, kHour0);
  EXPECT_EQ(clock.stats().invalid_stamps, 1U);
}

}  // namespace
}  // namespace lins

namespace lins {
namespace {

// Issue 17: a receive clock step of hours is absorbed like a 1 s step (the hour comes from the
// previous sensor time, so the device clock stays continuous): no packet moves by an hour.
TEST(LidarClock, ReceiveClockStepOfTwoHoursIsAbsorbed) {
  for (const TimeNs step : {2 * kNsPerHour, -2 * kNsPerHour}) {
    LidarClock clock(250 * kNsPerMs);
    EXPECT_EQ(worst_error_with_host_step(clock, step, 2000, 6000), 0) << step;
    EXPECT_EQ(clock.stats().receive_steps, 1U) << step;
    EXPECT_EQ(clock.stats().clock_steps, 0U) << step;
    EXPECT_LE(std::llabs(clock.stats().receive_correction_ns + step), kNsPerUs) << step;
  }
}

// An out-of-range stamp right after an unabsorbed receive step takes the newest packet's time,
// not the receive time hours away.
TEST(LidarClock, OutOfRangeStampAfterAReceiveStepKeepsTheNewestTime) {
  LidarClock clock(250 * kNsPerMs);
  const TimeNs period = 1'327'104;
  TimeNs last = 0;
  for (int n = 0; n < 100; ++n) {
    const TimeNs t = kHour0 + 600 * kNsPerSec + n * period;
    last = clock.resolve(velodyne(t), t + 200'000).time;
  }
  LidarStamp bad;
  bad.us_past_hour = 0xFFFFFFFFU;
  const LidarTime r = clock.resolve(bad, kHour0 + 600 * kNsPerSec + 2 * kNsPerHour);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.time, last);
}

}  // namespace
}  // namespace lins
