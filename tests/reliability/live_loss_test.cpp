// Live sensor loss (issue 17) with `linsd run` on loopback:
// - the lidar stops after streaming: lins-sim --live plays a city drive (UDP + an emulated MTi
//   on a pseudo-terminal) with a lidar blackout; the loss is logged with its duration, the
//   published status leaves tracking (IMU-only, docs/reliability.md "Lidar blackout") and the
//   recovery is logged with the blackout's duration once the lidar comes back;
// - a serial IMU that disappears and comes back (a pseudo-terminal behind a symlink, as
//   /dev/serial/by-id/...): reconnected, and the reconnect count reaches the periodic source
//   line, the end-of-run counters and the status messages.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "lins/pipeline/pose_message.hpp"
#include "tests/reliability/daemon_process.hpp"
#include "tests/reliability/fake_imu.hpp"
#include "tests/reliability/reliability_support.hpp"

namespace lins::reliability {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr double kDriveSeconds = 10.0;
constexpr double kBlackoutStart = 5.0;  ///< s of drive time (lins-sim --lidar-blackout)
constexpr double kBlackoutLength = 2.0;
/// The simulation runs ahead this long before the data starts (lins-sim --live-lead): on a
/// loaded machine it simulates slower than real time (0.8x measured), and a late IMU frame
/// would look like an IMU loss.
constexpr double kLeadSeconds = 8.0;

/// The number after `marker` in `text` (searching from `from`), NaN when absent.
double number_after(const std::string& text, const std::string& marker, std::size_t from = 0) {
  const auto at = text.find(marker, from);
  if (at == std::string::npos) return std::nan("");
  return std::strtod(text.c_str() + at + marker.size(), nullptr);
}

struct StatusCounts {
  std::size_t tracking = 0;
  std::size_t imu_only = 0;
  std::size_t other = 0;
};

/// Poses whose stamp lies in [from, to) s of drive time.
StatusCounts statuses(const std::vector<pipeline::PoseMessage>& poses, double data_start,
                      double from, double to) {
  StatusCounts c;
  for (const auto& m : poses) {
    const double t = to_seconds(m.pose.time) - data_start;
    if (t < from || t >= to) continue;
    if (m.pose.status == PoseStatus::kTracking) {
      ++c.tracking;
    } else if (m.pose.status == PoseStatus::kImuOnly) {
      ++c.imu_only;
    } else {
      ++c.other;
    }
  }
  return c;
}

TEST(ReliabilityLiveLoss, LidarStopsAfterStreamingIsLoggedAndLeavesTracking) {
  const fs::path dir = fresh_dir("LiveLidarStops");
  const std::uint16_t data_port = free_loopback_port();
  const std::uint16_t aux_port = free_loopback_port();
  LoopbackUdpSocket sink;
  ASSERT_TRUE(data_port != 0 && aux_port != 0 && sink.port() != 0);
  const std::string blackout =
      std::to_string(kBlackoutStart) + ":" + std::to_string(kBlackoutLength);
  ChildProcess sim(
      {LINS_SIM_EXE, "--scene", "city", "--seconds", std::to_string(kDriveSeconds), "--seed", "1",
       "--lidar-blackout", blackout, "--live", "--live-lidar-port", std::to_string(data_port),
       "--live-aux-port", std::to_string(aux_port), "--live-lead", std::to_string(kLeadSeconds),
       "--live-config", (dir / "live.yaml").string()},
      dir / "sim.log");
  ASSERT_TRUE(sim.started());
  const auto deadline = Clock::now() + 20s;
  while (!fs::exists(dir / "live.yaml") && Clock::now() < deadline)
    std::this_thread::sleep_for(20ms);
  ASSERT_TRUE(fs::exists(dir / "live.yaml")) << read_text(dir / "sim.log");
  ChildProcess linsd({LINSD_EXE, "run", "-c", (dir / "live.yaml").string(), "--set",
                      "output.destination=\"127.0.0.1:" + std::to_string(sink.port()) + "\""},
                     dir / "linsd.log");
  ASSERT_TRUE(linsd.started());
  // The data starts at the whole second after the lead; collect until the drive was played.
  const auto datagrams = sink.collect(
      std::chrono::milliseconds(static_cast<int>((kLeadSeconds + kDriveSeconds + 2.0) * 1000.0)));
  EXPECT_EQ(sim.wait(30s).code, 0) << read_text(dir / "sim.log");
  linsd.signal(SIGTERM);
  EXPECT_EQ(linsd.wait(5000ms).code, 0);
  const std::string log = read_text(dir / "linsd.log");
  const std::string sim_log = read_text(dir / "sim.log");
  const double data_start = number_after(sim_log, "data from ");
  ASSERT_FALSE(std::isnan(data_start)) << sim_log;
  // The test's premise: the IMU kept streaming on time (only the lidar stopped).
  EXPECT_LT(number_after(sim_log, "events late > 1 ms (max "), 100.0) << sim_log;

  std::vector<pipeline::PoseMessage> poses;
  for (const auto& d : datagrams) {
    if (const auto m = pipeline::decode_pose_message(ByteSpan(d))) poses.push_back(*m);
  }
  // Before the blackout the stream is tracking; 0.5 s after the last estimate the predictor
  // publishes IMU-only, never tracking, until the lidar is back; then tracking again.
  const StatusCounts before = statuses(poses, data_start, kBlackoutStart - 1.5, kBlackoutStart);
  const StatusCounts during =
      statuses(poses, data_start, kBlackoutStart + 1.0, kBlackoutStart + kBlackoutLength);
  const StatusCounts after =
      statuses(poses, data_start, kBlackoutStart + kBlackoutLength + 1.5, kDriveSeconds);
  EXPECT_GT(before.tracking, 400U) << "tracking poses in the 1.5 s before the blackout\n" << log;
  EXPECT_EQ(during.tracking, 0U) << log;
  EXPECT_GT(during.imu_only, 300U) << "IMU-only poses in the blackout's last second\n" << log;
  EXPECT_GT(after.tracking, 100U) << "tracking poses after the recovery\n" << log;

  const auto lost_at = log.find("lidar: data lost: nothing for ");
  ASSERT_NE(lost_at, std::string::npos) << log;
  const double lost_s = number_after(log, "lidar: data lost: nothing for ");
  EXPECT_GE(lost_s, 0.5) << log;
  EXPECT_LT(lost_s, 1.0) << log;
  const double again_s = number_after(log, "lidar: data again after ", lost_at);
  ASSERT_FALSE(std::isnan(again_s)) << log;
  EXPECT_GT(again_s, kBlackoutLength - 0.1) << log;
  EXPECT_LT(again_s, kBlackoutLength + 0.3) << log;
  record("LidarStopsAfterStreamingIsLoggedAndLeavesTracking",
         std::to_string(poses.size()) + " poses; tracking before " +
             std::to_string(before.tracking) + ", during tracking " +
             std::to_string(during.tracking) + " imu-only " + std::to_string(during.imu_only) +
             ", tracking after " + std::to_string(after.tracking) + "; logged lost after " +
             std::to_string(lost_s) + " s, again after " + std::to_string(again_s) + " s");
}

/// Points `link` at `target` in one rename (the daemon never sees a missing link mid-change).
void repoint(const fs::path& link, const std::string& target) {
  const fs::path tmp = link.string() + ".new";
  std::error_code ec;
  fs::remove(tmp, ec);
  fs::create_symlink(target, tmp);
  fs::rename(tmp, link);
}

TEST(ReliabilityLiveLoss, SerialImuReconnectIsCountedAndReported) {
  FakeImu imu;
  ASSERT_FALSE(imu.path().empty()) << "no pseudo-terminal";
  const fs::path dir = fresh_dir("LiveSerialReconnect");
  fs::create_directories(dir / "state");
  const fs::path device = dir / "imu-tty";  // as /dev/serial/by-id/...: follows the device
  repoint(device, imu.path());
  LoopbackUdpSocket sink;
  const fs::path cfg = write_loopback_run_config(dir, device.string(), sink.port());
  ChildProcess d({LINSD_EXE, "run", "-c", cfg.string()}, dir / "linsd.log",
                 {"STATE_DIRECTORY=" + (dir / "state").string()});
  ASSERT_TRUE(d.started());
  std::thread device_side([&] {
    std::this_thread::sleep_for(700ms);
    imu.stream(1000ms);
    imu.unplug();  // the USB adapter is pulled out
    std::this_thread::sleep_for(1200ms);
    if (imu.plug()) repoint(device, imu.path());  // and plugged in again
    std::this_thread::sleep_for(900ms);           // reopened within the 500 ms retry
    imu.stream(1000ms);
    // then silent: status messages again, now with the reconnect
  });
  const auto datagrams = sink.collect(5600ms);
  device_side.join();
  d.signal(SIGTERM);
  EXPECT_EQ(d.wait(3000ms).code, 0);
  const std::string log = read_text(dir / "linsd.log");

  EXPECT_NE(log.find("device back, reopened (1 reconnects)"), std::string::npos) << log;
  // The periodic source line at once (not a minute later), and the end-of-run counters.
  EXPECT_NE(log.find("disconnects 1, reconnects 1 (+1)"), std::string::npos) << log;
  EXPECT_NE(log.find("  source.imu.reconnects: 1\n"), std::string::npos) << log;
  const auto stats = read_stats(dir / "state" / "stats.json");
  EXPECT_EQ(stat(stats, "counters.source.imu.reconnects"), 1.0);
  EXPECT_EQ(stat(stats, "counters.source.imu.disconnects"), 1.0);

  // The status messages: IMU lost without a reconnect while unplugged, then with one.
  std::size_t poses = 0, lost_before = 0, after = 0;
  bool went_back = false;
  for (const auto& dg : datagrams) {
    if (pipeline::decode_pose_message(ByteSpan(dg))) ++poses;
    const auto m = pipeline::decode_status_message(ByteSpan(dg));
    if (!m) continue;
    if (m->imu_reconnects == 0 && m->state == pipeline::StreamState::kImuLost) ++lost_before;
    if (m->imu_reconnects == 1) ++after;
    went_back = went_back || (after > 0 && m->imu_reconnects == 0);
  }
  EXPECT_GT(poses, 150U) << log;
  EXPECT_GE(lost_before, 9U) << "status messages while unplugged\n" << log;
  EXPECT_GE(after, 5U) << "status messages after the reconnect\n" << log;
  EXPECT_FALSE(went_back);
  record("SerialImuReconnectIsCountedAndReported",
         std::to_string(poses) + " poses; status messages: " + std::to_string(lost_before) +
             " imu-lost with 0 reconnects, " + std::to_string(after) + " with 1");
}

}  // namespace
}  // namespace lins::reliability
