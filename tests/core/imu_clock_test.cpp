// ImuClock: UtcTime, SampleTimeFine mapped with jitter and +-15 ppm drift (error bound),
// uint32 wrap, device reset, host clock steps (absorbed), anchored replay without receive times,
// fallbacks.
#include "lins/core/imu_clock.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/simulated_imu.hpp"

namespace lins {
namespace {

using test::kBaseLatency;
using test::kPeriod;
using test::kT0;
using test::SimulatedImu;

/// docs/time.md: mapping error bound once two segments (2 s) are in the fit (measured ~6 us).
constexpr TimeNs kJitterBound = 25'000;

TimeNs abs_ns(TimeNs v) {
  return v < 0 ? -v : v;
}

/// Maximum |mapped - (true event + base latency)| after `warmup_s`, over `seconds`.
TimeNs max_error(SimulatedImu& sim, double seconds, double warmup_s, ImuClock& clock) {
  TimeNs worst = 0;
  const auto n = static_cast<std::int64_t>(seconds * 400);
  for (std::int64_t i = 0; i < n; ++i) {
    const auto s = sim.at(i);
    const auto r = clock.resolve(ImuTimeFields{std::nullopt, 0, s.stf}, s.receive);
    EXPECT_TRUE(r.has_value());
    EXPECT_EQ(r->source, ImuTimeSource::kSampleTimeFine);
    EXPECT_FALSE(r->reset) << i;
    if (to_seconds(i * kPeriod) >= warmup_s) {
      worst = std::max(worst, abs_ns(r->time - (s.event + kBaseLatency)));
    }
  }
  return worst;
}

TEST(ImuClock, SampleTimeFineWithJitterAndDriftStaysWithinBound) {
  for (double ppm : {15.0, -15.0, 0.0}) {
    SimulatedImu sim;
    sim.ppm = ppm;
    ImuClock clock;
    // Before 2 s the error is the first samples' latency excess (<= 3 ms for this seed).
    EXPECT_LE(max_error(sim, 60.0, 2.0, clock), kJitterBound) << ppm << " ppm";
    EXPECT_NEAR(clock.stats().drift * 1e6, ppm, 2.0) << ppm << " ppm";
    SimulatedImu again;
    again.ppm = ppm;
    ImuClock warmup;
    EXPECT_LE(max_error(again, 2.0, 0.05, warmup), 3'000'000) << ppm << " ppm";
  }
}

TEST(ImuClock, UnwrapsTheUint32Counter) {
  SimulatedImu sim;
  sim.stf0 = 0xFFFF'FFFFU - 40'000;  // wraps after 4 s
  ImuClock clock;
  EXPECT_LE(max_error(sim, 12.0, 2.0, clock), kJitterBound);
  EXPECT_EQ(clock.stats().wraps, 1U);
  EXPECT_EQ(clock.stats().resets, 0U);
}

TEST(ImuClock, DeviceResetReinitialisesAndReports) {
  SimulatedImu sim;
  ImuClock clock;
  for (std::int64_t i = 0; i < 4000; ++i) {
    const auto s = sim.at(i);
    ASSERT_FALSE(clock.resolve(ImuTimeFields{std::nullopt, 0, s.stf}, s.receive)->reset);
  }
  // Power cycle: the counter restarts near 0 while real time goes on.
  sim.stf0 = static_cast<std::uint32_t>(sim.stf0 - sim.at(4000).stf + sim.stf0 + 17);
  int resets = 0;
  TimeNs worst = 0;
  for (std::int64_t i = 4000; i < 12000; ++i) {
    const auto s = sim.at(i);
    const auto r = clock.resolve(ImuTimeFields{std::nullopt, 0, s.stf}, s.receive);
    resets += r->reset ? 1 : 0;
    if (i >= 4000 + 800) worst = std::max(worst, abs_ns(r->time - (s.event + kBaseLatency)));
  }
  EXPECT_EQ(resets, 1);
  EXPECT_EQ(clock.stats().resets, 1U);
  EXPECT_LE(worst, kJitterBound);
}

TEST(ImuClock, HostStallBacklogIsNotAReset) {
  // The host stops reading for 0.8 s; the backlog then arrives in one burst (20 us apart).
  SimulatedImu sim;
  ImuClock clock;
  TimeNs worst = 0;
  const std::int64_t stall_begin = 4000, stall_end = 4320;
  const TimeNs burst_at = sim.at(stall_end).event;
  for (std::int64_t i = 0; i < 8000; ++i) {
    auto s = sim.at(i);
    if (i >= stall_begin && i < stall_end) s.receive = burst_at + (i - stall_begin) * 20'000;
    const auto r = clock.resolve(ImuTimeFields{std::nullopt, 0, s.stf}, s.receive);
    ASSERT_FALSE(r->reset) << i;
    if (i >= 800) worst = std::max(worst, abs_ns(r->time - (s.event + kBaseLatency)));
  }
  EXPECT_EQ(clock.stats().resets, 0U);
  EXPECT_LE(worst, kJitterBound);
}

/// Maximum mapping error after 2 s when the host clock steps by `step` at sample `at`; the
/// mapped times must stay on the pre-step receive clock (the run clock does not step).
TimeNs max_error_with_host_step(TimeNs step, std::int64_t at, ImuClock& clock) {
  SimulatedImu sim;
  TimeNs worst = 0;
  for (std::int64_t i = 0; i < 8000; ++i) {
    auto s = sim.at(i);
    if (i >= at) s.receive += step;  // NTP stepped the host clock
    const auto r = clock.resolve(ImuTimeFields{std::nullopt, 0, s.stf}, s.receive);
    EXPECT_FALSE(r->reset) << i;
    if (i >= 800) worst = std::max(worst, abs_ns(r->time - (s.event + kBaseLatency)));
  }
  return worst;
}

TEST(ImuClock, ReceiveClockStepForwardIsAbsorbed) {
  // Detected after 1 s of late samples (a shorter run is a stall); mapped on the pre-step clock
  // meanwhile, then re-anchored: the error bound holds throughout, nothing is reset.
  ImuClock clock;
  EXPECT_LE(max_error_with_host_step(2 * kNsPerSec, 2000, clock), kJitterBound);
  EXPECT_EQ(clock.stats().resets, 0U);
  EXPECT_EQ(clock.stats().receive_steps, 1U);
  EXPECT_NEAR(static_cast<double>(clock.stats().receive_correction_ns), -2e9, 25e3);
}

TEST(ImuClock, ReceiveClockStepBackIsAbsorbed) {
  ImuClock clock;
  EXPECT_LE(max_error_with_host_step(-kNsPerSec, 2000, clock), kJitterBound);
  EXPECT_EQ(clock.stats().resets, 0U);
  EXPECT_EQ(clock.stats().receive_steps, 1U);
  EXPECT_NEAR(static_cast<double>(clock.stats().receive_correction_ns), 1e9, 25e3);
}

TEST(ImuClock, ForwardDeviceJumpIsAClockStep) {
  SimulatedImu sim;
  ImuClock clock;
  int resets = 0;
  for (std::int64_t i = 0; i < 3000; ++i) {
    auto s = sim.at(i);
    if (i >= 1500) s.stf += 50'000;  // device time jumps 5 s ahead
    resets += clock.resolve(ImuTimeFields{std::nullopt, 0, s.stf}, s.receive)->reset ? 1 : 0;
  }
  EXPECT_EQ(resets, 1);
}

TEST(ImuClock, ValidUtcWinsInvalidUtcIsIgnored) {
  ImuClock clock;
  const TimeNs utc = kT0 + 123'456'789;
  auto r = clock.resolve(ImuTimeFields{utc, kUtcValidFlag, 1000U}, kT0 + 5 * kNsPerSec);
  EXPECT_EQ(r->source, ImuTimeSource::kUtc);
  EXPECT_EQ(r->time, utc);
  r = clock.resolve(ImuTimeFields{utc + kPeriod, 0x03, 1025U}, kT0 + 5 * kNsPerSec + kPeriod);
  EXPECT_EQ(r->source, ImuTimeSource::kSampleTimeFine);
  EXPECT_EQ(clock.stats().utc_samples, 1U);
  EXPECT_EQ(clock.stats().source_changes, 1U);
}

TEST(ImuClock, UtcDropoutFallsBackOntoAWarmMapping) {
  SimulatedImu sim;
  ImuClock clock;
  TimeNs worst = 0;
  for (std::int64_t i = 0; i < 8000; ++i) {
    const auto s = sim.at(i);
    const bool utc_valid = i < 4000;  // GNSS fix lost after 10 s
    const auto r = clock.resolve(
        ImuTimeFields{s.event + kBaseLatency, utc_valid ? kUtcValidFlag : std::uint8_t{0}, s.stf},
        s.receive);
    if (!utc_valid) worst = std::max(worst, abs_ns(r->time - (s.event + kBaseLatency)));
  }
  EXPECT_LE(worst, kJitterBound);  // no re-convergence transient
}

TEST(ImuClock, AnchoredReplayWithoutReceiveTimes) {
  ImuClock clock;
  EXPECT_FALSE(clock.resolve(ImuTimeFields{std::nullopt, 0, 5000U}, std::nullopt).has_value());
  EXPECT_EQ(clock.stats().untimed_samples, 1U);
  const TimeNs first_lidar = kT0 + 777;
  clock.set_replay_anchor(first_lidar);
  auto r = clock.resolve(ImuTimeFields{std::nullopt, 0, 5025U}, std::nullopt);
  EXPECT_EQ(r->source, ImuTimeSource::kAnchored);
  EXPECT_EQ(r->time, first_lidar);
  r = clock.resolve(ImuTimeFields{std::nullopt, 0, 5050U}, std::nullopt);
  EXPECT_EQ(r->time, first_lidar + kPeriod);
  // A device reset continues one nominal period later instead of jumping back.
  r = clock.resolve(ImuTimeFields{std::nullopt, 0, 3U}, std::nullopt);
  EXPECT_TRUE(r->reset);
  EXPECT_EQ(r->time, first_lidar + 2 * kPeriod);
}

TEST(ImuClock, NoDeviceTimeUsesTheReceiveTime) {
  ImuClock clock;
  const auto r = clock.resolve(ImuTimeFields{}, kT0);
  EXPECT_EQ(r->source, ImuTimeSource::kReceive);
  EXPECT_EQ(r->time, kT0);
  EXPECT_FALSE(clock.resolve(ImuTimeFields{}, std::nullopt).has_value());
}

TEST(ImuClock, SmallBackwardStepIsReordering) {
  ImuClock clock;
  for (std::uint32_t k = 0; k < 100; ++k) {
    (void)clock.resolve(ImuTimeFields{std::nullopt, 0, 1000U + 25U * k}, kT0 + k * kPeriod);
  }
  const auto r =
      clock.resolve(ImuTimeFields{std::nullopt, 0, 1000U + 25U * 90}, kT0 + 100 * kPeriod);
  EXPECT_FALSE(r->reset);
  EXPECT_EQ(clock.stats().reordered, 1U);
}

}  // namespace
}  // namespace lins
