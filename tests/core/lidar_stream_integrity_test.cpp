// LidarStreamIntegrity on synthetic VLP-16 packet summaries (600 rpm, strongest return): a real
// stream with losses, reordering, an hour rollover, a blackout and a clock step passes; forged
// packets interleaved with it, single packets from the past, packets stamped ahead of the
// receive clock and in-grid floods are rejected, each under its own counter.
#include "lins/core/lidar_stream_integrity.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace lins {
namespace {

constexpr std::uint32_t kPeriodNs = 1'327'104;        // 12 blocks x 110.592 us
constexpr double kTurnPerPacketCdeg = 36000.0 * 10.0 * 1.327104e-3;  // 600 rpm
constexpr TimeNs kLatencyNs = 300'000;                // receive = sensor + 0.3 ms
constexpr std::uint64_t kUsPerHour = 3'600'000'000ULL;

/// The n-th packet of a real stream starting `start_us` past the hour.
PacketSummary real_packet(std::int64_t n, std::uint64_t start_us = 1'000'000'000ULL) {
  PacketSummary p;
  const std::int64_t t_ns = static_cast<std::int64_t>(start_us) * 1000 + n * kPeriodNs;
  p.stamp.kind = LidarStamp::Kind::kMicrosPastHour;
  p.stamp.us_past_hour = static_cast<std::uint32_t>(static_cast<std::uint64_t>(t_ns / 1000) %
                                                    kUsPerHour);
  const double az = static_cast<double>(n) * kTurnPerPacketCdeg;
  p.azimuth_cdeg = static_cast<std::uint16_t>(static_cast<std::int64_t>(az) % 36000);
  p.duration_ns = kPeriodNs;
  p.receive_time = 1'800'000'000'000'000'000LL + t_ns + kLatencyNs;
  return p;
}

/// Feeds packets [first, end) of the real stream; every one must be accepted.
void expect_real_accepted(LidarStreamIntegrity& g, std::int64_t first, std::int64_t end) {
  for (std::int64_t n = first; n < end; ++n) {
    ASSERT_EQ(g.check(real_packet(n)), IntegrityVerdict::kAccepted) << "packet " << n;
  }
}

std::uint32_t lcg(std::uint32_t& state) {
  state = state * 1664525U + 1013904223U;
  return state >> 8;
}

TEST(LidarStreamIntegrity, RealStreamWithLossReorderAndRolloverPasses) {
  LidarStreamIntegrity g;
  // Starts 2 s before the top of the hour: the stamps wrap to 0 inside the run.
  const std::uint64_t start = kUsPerHour - 2'000'000;
  std::int64_t fed = 0;
  for (std::int64_t n = 0; n < 5000; ++n) {
    if (n % 97 == 5) continue;  // lost
    if (n % 50 == 10) {         // swapped neighbours
      ASSERT_EQ(g.check(real_packet(n + 1, start)), IntegrityVerdict::kAccepted) << n;
      ASSERT_EQ(g.check(real_packet(n, start)), IntegrityVerdict::kAccepted) << n;
      fed += 2;
      ++n;
      continue;
    }
    ASSERT_EQ(g.check(real_packet(n, start)), IntegrityVerdict::kAccepted) << n;
    ++fed;
  }
  EXPECT_EQ(g.stats().accepted, static_cast<std::uint64_t>(fed));
  EXPECT_EQ(g.stats().rejected(), 0U);
}

TEST(LidarStreamIntegrity, BlackoutWithTheReceiveClockPasses) {
  LidarStreamIntegrity g;
  expect_real_accepted(g, 0, 200);
  // 2 s without packets (about 1507 periods): sensor and receive clocks both moved on.
  expect_real_accepted(g, 1707, 1900);
  EXPECT_EQ(g.stats().rejected(), 0U);
}

TEST(LidarStreamIntegrity, ForgedPacketsInterleavedWithTheStreamAreRejected) {
  LidarStreamIntegrity g;
  std::uint32_t seed = 7;
  std::uint64_t forged = 0;
  std::uint64_t real_rejected = 0;
  for (std::int64_t n = 0; n < 10000; ++n) {  // 13 s
    const PacketSummary real = real_packet(n);
    if (g.check(real) != IntegrityVerdict::kAccepted) ++real_rejected;
    if (n < 20) continue;
    for (int k = 0; k < 60; ++k) {  // 60 forgeries per real packet (45 000 packets/s)
      // A copy of another packet of the stream, restamped within +-50 ms of now.
      PacketSummary f = real_packet(static_cast<std::int64_t>(lcg(seed) % 10000U));
      const std::int64_t shift_us = static_cast<std::int64_t>(lcg(seed) % 100'000U) - 50'000;
      f.stamp.us_past_hour = static_cast<std::uint32_t>(
          static_cast<std::int64_t>(real.stamp.us_past_hour) + shift_us);
      f.receive_time = real.receive_time + k * 20'000;
      (void)g.check(f);
      ++forged;
    }
  }
  EXPECT_EQ(real_rejected, 0U);
  // A forgery passes only by landing on the firing grid, within the latency floor and on the
  // predicted azimuth at once (about 1e-4 of them, measured), and the real stream is never
  // lost to one that did.
  EXPECT_GE(static_cast<double>(g.stats().rejected()), 0.995 * static_cast<double>(forged));
  EXPECT_GT(g.stats().rejected_interleaved, 0U);
  EXPECT_GT(g.stats().rejected_backwards, 0U);
  EXPECT_EQ(g.stats().switches, 0U);
}

TEST(LidarStreamIntegrity, SinglePacketFromThePastIsRejectedAndTheStreamGoesOn) {
  LidarStreamIntegrity g;
  expect_real_accepted(g, 0, 100);
  PacketSummary old = real_packet(40);  // 60 periods back, received now
  old.receive_time = real_packet(99).receive_time + 1000;
  EXPECT_EQ(g.check(old), IntegrityVerdict::kRejectedBackwards);
  expect_real_accepted(g, 100, 200);
  EXPECT_EQ(g.stats().rejected_backwards, 1U);
}

TEST(LidarStreamIntegrity, AzimuthJumpingBackAndForthIsASecondStream) {
  LidarStreamIntegrity g;
  expect_real_accepted(g, 0, 100);
  // On the grid and in time, but its azimuth is 90 deg behind the rotation: another stream.
  PacketSummary other = real_packet(100);
  other.azimuth_cdeg = static_cast<std::uint16_t>((other.azimuth_cdeg + 27000) % 36000);
  EXPECT_EQ(g.check(other), IntegrityVerdict::kRejectedInterleaved);
  expect_real_accepted(g, 100, 200);
  EXPECT_EQ(g.stats().rejected_interleaved, 1U);
}

TEST(LidarStreamIntegrity, PacketStampedAheadOfTheReceiveClockIsRejected) {
  LidarStreamIntegrity g;
  expect_real_accepted(g, 0, 100);
  PacketSummary ahead = real_packet(400);  // 0.4 s ahead, on the grid and azimuth, received now
  ahead.receive_time = real_packet(99).receive_time + 1000;
  EXPECT_EQ(g.check(ahead), IntegrityVerdict::kRejectedInterleaved);
  EXPECT_EQ(g.check(real_packet(100)), IntegrityVerdict::kAccepted);
}

TEST(LidarStreamIntegrity, InGridFloodBeyondThePhysicalRateIsRejected) {
  LidarStreamIntegrity g;
  std::uint64_t real_rejected = 0;
  for (std::int64_t n = 0; n < 1000; ++n) {
    if (g.check(real_packet(n)) != IntegrityVerdict::kAccepted) ++real_rejected;
    for (int k = 0; k < 5; ++k) (void)g.check(real_packet(n));  // exact repeats: 6x the rate
  }
  EXPECT_EQ(real_rejected, 0U);
  // 1.5 packets per period allowed: of 5 repeats per period about 4.5 are beyond it.
  EXPECT_GT(g.stats().rejected_rate, 4000U);
  EXPECT_EQ(g.stats().rejected_interleaved + g.stats().rejected_backwards, 0U);
}

TEST(LidarStreamIntegrity, ClockStepIsFollowedAfterAShortRun) {
  LidarStreamIntegrity g;
  expect_real_accepted(g, 0, 200);
  // The sensor clock steps back by 0.5 s (GPS lock lost) and runs on from there.
  std::uint64_t rejected_after_step = 0;
  for (std::int64_t n = 200; n < 400; ++n) {
    PacketSummary p = real_packet(n);
    p.stamp.us_past_hour -= 500'000;
    if (g.check(p) != IntegrityVerdict::kAccepted) ++rejected_after_step;
  }
  EXPECT_EQ(g.stats().switches, 1U);
  EXPECT_EQ(rejected_after_step,
            static_cast<std::uint64_t>(LidarStreamIntegrity::kSwitchPackets - 1));
}

}  // namespace
}  // namespace lins
