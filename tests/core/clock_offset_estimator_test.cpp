// ClockOffsetEstimator: lower-envelope tracking, drift, outliers, device steps (history
// cleared) and receive clock steps (re-anchored, history kept).
#include "lins/core/clock_offset_estimator.hpp"

#include <gtest/gtest.h>

namespace lins {
namespace {

TEST(ClockOffsetEstimator, TracksTheLowerEnvelope) {
  ClockOffsetEstimator e;
  const TimeNs offset = 5 * kNsPerSec;
  for (int i = 0; i < 4000; ++i) {
    const TimeNs device = i * 2'500'000LL;
    const TimeNs latency = 100'000 + (i % 10) * 200'000;  // minimum 0.1 ms
    e.add(device, device + offset + latency);
  }
  EXPECT_EQ(e.offset_at(4000 * 2'500'000LL), offset + 100'000);
  EXPECT_NEAR(e.drift(), 0.0, 1e-9);
}

TEST(ClockOffsetEstimator, EstimatesDrift) {
  ClockOffsetEstimator e;
  for (int i = 0; i < 8000; ++i) {
    const TimeNs device = i * 2'500'000LL;
    const auto drift_ns = static_cast<TimeNs>(static_cast<double>(device) * 12e-6);
    e.add(device, device + drift_ns + (i % 5) * 100'000);
  }
  EXPECT_NEAR(e.drift() * 1e6, 12.0, 0.1);
  const TimeNs t = 8000 * 2'500'000LL;
  EXPECT_NEAR(static_cast<double>(e.offset_at(t)), static_cast<double>(t) * 12e-6, 5'000);
}

TEST(ClockOffsetEstimator, IgnoresSingleSpikesAndResetsOnDeviceSteps) {
  ClockOffsetEstimator e;
  for (int i = 0; i < 400; ++i) e.add(i * 2'500'000LL, i * 2'500'000LL + 1'000);
  EXPECT_EQ(e.add(400 * 2'500'000LL, 400 * 2'500'000LL + 2 * kNsPerSec),
            ClockOffsetEstimator::Result::kOutlier);
  EXPECT_EQ(e.offset_at(401 * 2'500'000LL), 1'000);
  // The device clock jumps 3 s ahead while the receive clock runs on: a device step.
  const TimeNs jumped = 401 * 2'500'000LL + 3 * kNsPerSec;
  EXPECT_EQ(e.add(jumped, 401 * 2'500'000LL + 1'000), ClockOffsetEstimator::Result::kReset);
  EXPECT_EQ(e.offset_at(jumped), -3 * kNsPerSec + 1'000);
  EXPECT_EQ(e.resets(), 1U);
  EXPECT_EQ(e.receive_steps(), 0U);
  EXPECT_EQ(e.receive_correction(), 0);
}

TEST(ClockOffsetEstimator, ReceiveClockStepBackIsReanchoredAndRefined) {
  // Latency 1 us + (i % 7) x 0.3 ms. The receive clock steps back 3 s at sample 400, on a sample
  // with 1.2 ms of latency excess: the correction starts at 3 s - 1.2 ms and the next segment's
  // lowest residual brings it to exactly 3 s; the offset estimate never moves.
  ClockOffsetEstimator e;
  auto receive = [](int i) {
    const TimeNs device = i * 2'500'000LL;
    return device + 1'000 + (i % 7) * 300'000 - (i >= 400 ? 3 * kNsPerSec : 0);
  };
  for (int i = 0; i < 400; ++i) e.add(i * 2'500'000LL, receive(i));
  ASSERT_EQ(400 % 7, 1);
  ASSERT_EQ(e.offset_at(400 * 2'500'000LL), 1'000);
  EXPECT_EQ(e.add(400 * 2'500'000LL, receive(400) + 900'000),
            ClockOffsetEstimator::Result::kReceiveStep);
  EXPECT_EQ(e.receive_correction(), 3 * kNsPerSec - 1'200'000);
  for (int i = 401; i < 1200; ++i) {
    EXPECT_NE(e.add(i * 2'500'000LL, receive(i)), ClockOffsetEstimator::Result::kReset) << i;
    EXPECT_EQ(e.offset_at(i * 2'500'000LL), 1'000) << i;
  }
  EXPECT_EQ(e.receive_correction(), 3 * kNsPerSec);
  EXPECT_EQ(e.map(1200 * 2'500'000LL), 1200 * 2'500'000LL + 1'000);
  EXPECT_EQ(e.resets(), 0U);
  EXPECT_EQ(e.receive_steps(), 1U);
}

TEST(ClockOffsetEstimator, ReceiveClockStepForwardIsReanchoredAfterTheConfirmation) {
  ClockOffsetEstimator e;
  int steps = 0;
  for (int i = 0; i < 2000; ++i) {
    const TimeNs device = i * 2'500'000LL;
    const TimeNs rx = device + 1'000 + (i % 5) * 100'000 + (i >= 800 ? 2 * kNsPerSec : 0);
    const auto r = e.add(device, rx);
    EXPECT_NE(r, ClockOffsetEstimator::Result::kReset) << i;
    steps += r == ClockOffsetEstimator::Result::kReceiveStep ? 1 : 0;
    // Outliers for 1 s of device time (a stall could look the same), then one step.
    if (i >= 800 && i < 1200) {
      EXPECT_EQ(r, ClockOffsetEstimator::Result::kOutlier) << i;
    }
    EXPECT_EQ(e.offset_at(device), 1'000) << i;
  }
  EXPECT_EQ(steps, 1);
  EXPECT_EQ(e.receive_correction(), -2 * kNsPerSec);
}

TEST(ClockOffsetEstimator, StepAcrossAPauseIsADeviceStep) {
  // No observations for 2 s, then the offset is 1 s lower: which clock stepped is unknown, so
  // the history is cleared (as for a device step) rather than guessing a receive correction.
  ClockOffsetEstimator e;
  for (int i = 0; i < 400; ++i) e.add(i * 2'500'000LL, i * 2'500'000LL + 1'000);
  const TimeNs device = 400 * 2'500'000LL + 2 * kNsPerSec;
  EXPECT_EQ(e.add(device, device + 1'000 - kNsPerSec), ClockOffsetEstimator::Result::kReset);
  EXPECT_EQ(e.receive_correction(), 0);
}

}  // namespace
}  // namespace lins
