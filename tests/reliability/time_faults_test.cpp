// Time faults: a Velodyne top-of-hour rollover inside the capture, a backwards step of the
// receive clock, and a lidar clock that is not GPS locked (stamps 17 min off).
#include <gtest/gtest.h>

#include "tests/reliability/fixtures.hpp"
#include "tests/reliability/pcap_edit.hpp"

namespace lins::reliability {
namespace {

constexpr std::int64_t kHourStart = 1767225600;  // 2026-01-01T00:00:00Z, a whole hour

struct TimeOutcome {
  Replay replay;
  std::map<std::string, double> stats;
  Metrics metrics;
};

TimeOutcome run_time_fault(const Drive& d, const fs::path& pcap, const std::string& name) {
  TimeOutcome o;
  o.replay = replay(d.config(), pcap, d.mtb(), fresh_dir(name) / "out");
  o.stats = read_stats(o.replay.stats());
  EXPECT_EQ(o.replay.result.exit_code, 0) << o.replay.result.output;
  expect_sane_outputs(o.replay);  // includes strictly increasing output stamps
  if (auto m = evaluate(d.groundtruth(), o.replay.odometry())) o.metrics = *m;
  record(name, "end drift " + fmt(o.metrics.end_drift_m) + " m (clean city " +
                   fmt(city_clean_metrics().end_drift_m) + "), ATE SE3 " +
                   fmt(o.metrics.ate_se3_m) + ", scans " +
                   fmt(stat(o.stats, "counters.assembler.scans")) + ", unlocked_packets " +
                   fmt(stat(o.stats, "counters.lidar_clock.unlocked_packets")) + ", rollovers " +
                   fmt(stat(o.stats, "counters.lidar_clock.rollovers")) + ", receive_steps " +
                   fmt(stat(o.stats, "counters.lidar_clock.receive_steps")) +
                   ", invalid_stamps " + fmt(stat(o.stats, "counters.lidar.invalid_stamps")) +
                   ", late_packets " + fmt(stat(o.stats, "counters.assembler.late_packets")) +
                   ", dropped_scans " + fmt(stat(o.stats, "counters.assembler.dropped_scans")));
  return o;
}

TEST(ReliabilityTime, TopOfHourRolloverInsideCapture) {
  require_clean_baseline();
  // Start 6 s before the hour: the Velodyne microseconds-past-the-hour wrap at t = 6 s.
  const Drive d = simulate("city", {"--start-utc", std::to_string(kHourStart - 6)});
  const TimeOutcome o = run_time_fault(d, d.pcap(), "TopOfHourRollover");
  const Tum odo = read_tum(o.replay.odometry());
  ASSERT_FALSE(odo.poses.empty());
  EXPECT_LT(odo.poses.front().t, static_cast<double>(kHourStart));
  EXPECT_GT(odo.poses.back().t, static_cast<double>(kHourStart) + 5.0);
  // No packet may be thrown an hour away: the scan count and accuracy match the clean drive.
  const auto clean = read_stats(city_clean().stats());
  EXPECT_GE(stat(o.stats, "counters.assembler.scans"), stat(clean, "counters.assembler.scans") - 1);
  EXPECT_EQ(stat(o.stats, "counters.lidar.invalid_stamps"), 0.0);
  // Reported: the wrap is counted (the clean drive, inside one hour, has none).
  EXPECT_GE(stat(o.stats, "counters.lidar_clock.rollovers"), 1.0);
  EXPECT_EQ(stat(clean, "counters.lidar_clock.rollovers"), 0.0);
  ASSERT_GT(o.metrics.pairs, 10);
  EXPECT_LE(o.metrics.end_drift_m, 2.0 * city_clean_metrics().end_drift_m);
}

// A 1 s backwards step of the receive clock: LidarClock re-anchors the receive clock and keeps
// the scans on the sensor timeline (0 unlocked packets); the replay merges lidar records by
// `receive_time + clock().receive_correction_ns`, so scans still follow their IMU data.
TEST(ReliabilityTime, ReceiveClockStepsBackwards) {
  require_clean_baseline();
  // The host clock is stepped back by 1 s at t = 8 s (NTP correction): every later pcap
  // record stamp is 1 s earlier; the sensor's own stamps are untouched.
  auto recs = read_pcap(city_drive().pcap());
  const TimeNs jump_at = recs.front().t + 8 * kNsPerSec;
  for (auto& r : recs) {
    if (r.t >= jump_at) r.t -= kNsPerSec;
  }
  const fs::path pcap = fresh_dir("ClockBackInput") / "clock_back.pcap";
  write_pcap(pcap, recs);
  const TimeOutcome o = run_time_fault(city_drive(), pcap, "ReceiveClockBackwards");
  // Poses keep coming after the step (at least 90 % of the clean run's scan estimates).
  const double after = start_time(city_drive()) + 10.0;
  EXPECT_GE(static_cast<double>(poses_after(read_tum(o.replay.odometry()), after)),
            0.9 * static_cast<double>(poses_after(read_tum(city_clean().odometry()), after)));
  // The sensor stays locked: the step is absorbed, not mapped onto the stepped host clock.
  EXPECT_EQ(stat(o.stats, "counters.lidar_clock.unlocked_packets"), 0.0);
  // Reported: one host-clock step absorbed.
  EXPECT_EQ(stat(o.stats, "counters.lidar_clock.receive_steps"), 1.0);
  ASSERT_GT(o.metrics.pairs, 10);
  EXPECT_LE(o.metrics.end_drift_m, 2.0 * city_clean_metrics().end_drift_m);
}

TEST(ReliabilityTime, LidarClockNotGpsLocked) {
  require_clean_baseline();
  // The sensor's clock runs 17 min ahead (free-running, no PPS): all stamps shifted.
  auto recs = read_pcap(city_drive().pcap());
  std::size_t data = 0;
  for (auto& r : recs) {
    shift_vlp16_stamp(r, 17LL * 60 * 1'000'000);
    data += r.is_vlp16_data() ? 1 : 0;
  }
  const fs::path pcap = fresh_dir("UnlockedInput") / "unlocked.pcap";
  write_pcap(pcap, recs);
  const TimeOutcome o = run_time_fault(city_drive(), pcap, "LidarClockUnlocked17min");
  // Reported: every data packet resolved while unlocked.
  EXPECT_GE(stat(o.stats, "counters.lidar_clock.unlocked_packets"),
            0.99 * static_cast<double>(data));
  // Handled: the sensor's spacing mapped onto the receive clock keeps the accuracy.
  ASSERT_GT(o.metrics.pairs, 10);
  EXPECT_LE(o.metrics.end_drift_m, 2.0 * city_clean_metrics().end_drift_m);
  // lins-decode says so too.
  const auto dec = run_command(std::string(LINS_DECODE_EXE) + " " + quote(pcap.string()) +
                               " --scans --no-points -c " + quote(city_drive().config().string()));
  EXPECT_EQ(dec.exit_code, 0) << dec.output;
  EXPECT_NE(dec.output.find("unlocked"), std::string::npos) << dec.output;
  const auto clean_dec =
      run_command(std::string(LINS_DECODE_EXE) + " " + quote(city_drive().pcap().string()) +
                  " --scans --no-points -c " + quote(city_drive().config().string()));
  EXPECT_NE(clean_dec.output.find("sensor clock: 0 of"), std::string::npos) << clean_dec.output;
  EXPECT_EQ(dec.output.find("sensor clock: 0 of"), std::string::npos) << dec.output;
}

}  // namespace
}  // namespace lins::reliability
