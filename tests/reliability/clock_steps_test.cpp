// Large clock steps (issue 17): the receive (capture) clock stepped by +-2 h half-way, also with
// 50 packets carrying the impossible stamp 0xFFFFFFFF around the step. The step is re-anchored
// and counted (lidar_clock.receive_steps) like the 1 s step of time_faults_test.cpp: no
// estimator reset, no millions of "missing packets", accuracy as on the clean drive.
#include <gtest/gtest.h>

#include "tests/reliability/fixtures.hpp"
#include "tests/reliability/pcap_edit.hpp"

namespace lins::reliability {
namespace {

constexpr TimeNs kTwoHours = 2 * kNsPerHour;

void expect_step_absorbed(TimeNs step, int invalid_stamps, const std::string& name) {
  require_clean_baseline();
  auto recs = read_pcap(city_drive().pcap());
  const TimeNs jump_at = recs.front().t + 8 * kNsPerSec;
  int spoiled = 0;
  for (auto& r : recs) {
    if (r.t < jump_at) continue;
    r.t += step;
    if (spoiled < invalid_stamps && r.is_vlp16_data()) {
      set_vlp16_stamp(r, 0xFFFFFFFFU);
      ++spoiled;
    }
  }
  const fs::path pcap = fresh_dir(name + "Input") / "stepped.pcap";
  write_pcap(pcap, recs);
  const Replay r = replay(city_drive().config(), pcap, city_drive().mtb(), fresh_dir(name) / "out");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  expect_sane_outputs(r);
  const auto s = read_stats(r.stats());
  const auto clean = read_stats(city_clean().stats());
  EXPECT_EQ(stat(s, "counters.lidar_clock.receive_steps"), 1.0);
  EXPECT_EQ(stat(s, "counters.estimator.resets"), stat(clean, "counters.estimator.resets"));
  EXPECT_EQ(stat(s, "resets"), stat(clean, "resets"));
  // Only the packets whose stamps were spoiled may be missing from the scans.
  EXPECT_LE(stat(s, "counters.assembler.missing_packets"),
            stat(clean, "counters.assembler.missing_packets") + invalid_stamps + 2);
  // The decoder rejects a stamp past the hour (a counted decode error): nothing else is lost.
  EXPECT_EQ(stat(s, "counters.lidar.invalid_stamps") + stat(s, "counters.lidar.decode_errors"),
            invalid_stamps);
  EXPECT_GE(stat(s, "counters.assembler.scans"), stat(clean, "counters.assembler.scans") - 2);
  const auto m = evaluate(city_drive().groundtruth(), r.odometry());
  ASSERT_TRUE(m);
  EXPECT_LE(m->end_drift_m, 2.0 * city_clean_metrics().end_drift_m);
  record(name, "receive_steps " + fmt(stat(s, "counters.lidar_clock.receive_steps")) + ", resets " +
                   fmt(stat(s, "counters.estimator.resets")) + ", missing_packets " +
                   fmt(stat(s, "counters.assembler.missing_packets")) + ", end drift " +
                   fmt(m->end_drift_m) + " m (clean " + fmt(city_clean_metrics().end_drift_m) +
                   ")");
}

TEST(ReliabilityClockSteps, ReceiveClockTwoHoursBack) {
  expect_step_absorbed(-kTwoHours, 0, "ReceiveClockTwoHoursBack");
}

TEST(ReliabilityClockSteps, ReceiveClockTwoHoursForward) {
  expect_step_absorbed(kTwoHours, 0, "ReceiveClockTwoHoursForward");
}

TEST(ReliabilityClockSteps, TwoHourStepWithInvalidStamps) {
  expect_step_absorbed(kTwoHours, 50, "TwoHourStepWithInvalidStamps");
}

}  // namespace
}  // namespace lins::reliability
