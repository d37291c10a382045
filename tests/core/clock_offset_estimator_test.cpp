// ClockOffsetEstimator: lower-envelope tracking, drift, outliers and steps.
#include "lins/core/clock_offset_estimator.hpp"

#include <gtest/gtest.h>

namespace lins {
namespace {

TEST(core_clock_offset, TracksTheLowerEnvelope) {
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

TEST(core_clock_offset, EstimatesDrift) {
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

TEST(core_clock_offset, IgnoresSingleSpikesAndResetsOnSteps) {
  ClockOffsetEstimator e;
  for (int i = 0; i < 400; ++i) e.add(i * 2'500'000LL, i * 2'500'000LL + 1'000);
  EXPECT_EQ(e.add(400 * 2'500'000LL, 400 * 2'500'000LL + 2 * kNsPerSec),
            ClockOffsetEstimator::Result::kOutlier);
  EXPECT_EQ(e.offset_at(401 * 2'500'000LL), 1'000);
  EXPECT_EQ(e.add(401 * 2'500'000LL, 401 * 2'500'000LL - 3 * kNsPerSec),
            ClockOffsetEstimator::Result::kReset);
  EXPECT_EQ(e.offset_at(402 * 2'500'000LL), -3 * kNsPerSec);
  EXPECT_EQ(e.resets(), 1U);
}

}  // namespace
}  // namespace lins
