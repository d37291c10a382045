// Silence (issue 17): while linsd has no pose to send (no IMU data, or the IMU data stopped) it
// sends a status datagram at >= 10 Hz in both formats (linsd: the LNSS status message; MAVLink:
// HEARTBEAT STANDBY / CRITICAL), and every loss and recovery of the IMU is logged with its
// duration. The daemon runs on loopback; the IMU is a pseudo-terminal the test writes MTData2
// frames into (or no device at all).
#include <gtest/gtest.h>
#include <signal.h>

#include <array>
#include <chrono>
#include <thread>

#include "lins/pipeline/mavlink_odometry.hpp"
#include "lins/pipeline/pose_message.hpp"
#include "tests/reliability/daemon_process.hpp"
#include "tests/reliability/fake_imu.hpp"
#include "tests/reliability/reliability_support.hpp"

namespace lins::reliability {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

std::vector<pipeline::StatusMessage> status_messages(
    const std::vector<std::vector<std::uint8_t>>& datagrams, std::size_t* poses = nullptr) {
  std::vector<pipeline::StatusMessage> out;
  for (const auto& d : datagrams) {
    if (const auto m = pipeline::decode_status_message(ByteSpan(d))) out.push_back(*m);
    if (poses != nullptr && pipeline::decode_pose_message(ByteSpan(d))) ++*poses;
  }
  return out;
}

struct SilentDaemon {
  fs::path dir;
  fs::path log;
  std::unique_ptr<ChildProcess> child;
};

SilentDaemon start(const std::string& name, const std::string& device, std::uint16_t port,
                   const std::string& format) {
  SilentDaemon d;
  d.dir = fresh_dir(name);
  d.log = d.dir / "linsd.log";
  const fs::path cfg = write_loopback_run_config(d.dir, device, port, format);
  d.child = std::make_unique<ChildProcess>(
      std::vector<std::string>{LINSD_EXE, "run", "-c", cfg.string()}, d.log);
  return d;
}

TEST(ReliabilitySilence, NoImuSendsLinsdStatusAtTenHertz) {
  LoopbackUdpSocket sink;
  ASSERT_NE(sink.port(), 0);
  SilentDaemon d = start("NoImuLinsdStatus", "/nonexistent/tty", sink.port(), "linsd");
  ASSERT_TRUE(d.child->started());
  (void)sink.collect(500ms);  // start-up
  const auto got = status_messages(sink.collect(2s));
  EXPECT_GE(got.size(), 18U) << "status messages in 2 s\n" << read_text(d.log);
  for (const auto& m : got) {
    EXPECT_EQ(m.state, pipeline::StreamState::kNoImuYet);
    EXPECT_EQ(m.imu_silent_ms, pipeline::kSilentNever);
    EXPECT_EQ(m.sensors, 0);
  }
  for (std::size_t i = 1; i < got.size(); ++i) EXPECT_EQ(got[i].sequence, got[i - 1].sequence + 1);
  d.child->signal(SIGTERM);
  EXPECT_EQ(d.child->wait(3000ms).code, 0);
  EXPECT_NE(read_text(d.log).find("imu: no data since the start"), std::string::npos)
      << read_text(d.log);
  record("NoImuSendsLinsdStatusAtTenHertz", std::to_string(got.size()) + " status messages in 2 s");
}

TEST(ReliabilitySilence, NoImuSendsMavlinkStandbyHeartbeatsAtTenHertz) {
  LoopbackUdpSocket sink;
  ASSERT_NE(sink.port(), 0);
  SilentDaemon d = start("NoImuMavlinkStatus", "/nonexistent/tty", sink.port(), "mavlink");
  ASSERT_TRUE(d.child->started());
  (void)sink.collect(500ms);
  std::size_t standby = 0;
  for (const auto& dg : sink.collect(2s)) {
    const auto f = pipeline::parse_mavlink_frame(ByteSpan(dg));
    if (f && f->message_id == pipeline::kMavlinkMsgIdHeartbeat && f->payload.size() > 7 &&
        f->payload[7] == pipeline::kMavStateStandby) {
      ++standby;
    }
  }
  EXPECT_GE(standby, 18U) << "STANDBY heartbeats in 2 s\n" << read_text(d.log);
  d.child->signal(SIGTERM);
  EXPECT_EQ(d.child->wait(3000ms).code, 0);
}

TEST(ReliabilitySilence, DeviceThatAcknowledgesAndSendsNothingGetsStatusAtTenHertz) {
  FakeImu imu;
  ASSERT_FALSE(imu.path().empty()) << "no pseudo-terminal";
  LoopbackUdpSocket sink;
  const fs::path dir = fresh_dir("AcksThenNothing");
  const fs::path cfg = write_loopback_run_config(dir, imu.path(), sink.port());
  ChildProcess d({LINSD_EXE, "run", "-c", cfg.string(), "--set", "imu.configure_device=true"},
                 dir / "linsd.log");
  ASSERT_TRUE(d.started());
  std::uint64_t commands = 0;
  std::thread device([&imu, &commands] { commands = imu.acknowledge_only(3000ms); });
  (void)sink.collect(800ms);  // start-up and configuration
  const auto got = status_messages(sink.collect(2s));
  device.join();
  d.signal(SIGTERM);
  EXPECT_EQ(d.wait(3000ms).code, 0);
  const std::string log = read_text(dir / "linsd.log");
  EXPECT_EQ(commands, 3U) << log;
  EXPECT_NE(log.find("xsens: device configured (3 commands)"), std::string::npos) << log;
  EXPECT_NE(log.find("imu: no data since the start"), std::string::npos) << log;
  EXPECT_GE(got.size(), 18U) << "status messages in 2 s\n" << log;
  for (const auto& m : got) EXPECT_EQ(m.state, pipeline::StreamState::kNoImuYet);
  record("DeviceThatAcknowledgesAndSendsNothingGetsStatusAtTenHertz",
         std::to_string(commands) + " commands acknowledged, " + std::to_string(got.size()) +
             " status messages in 2 s");
}

TEST(ReliabilitySilence, ImuLossAndRecoveryAreLoggedAndStatusSent) {
  FakeImu imu;
  ASSERT_FALSE(imu.path().empty()) << "no pseudo-terminal";
  LoopbackUdpSocket sink;
  SilentDaemon d = start("ImuLossRecovery", imu.path(), sink.port(), "linsd");
  ASSERT_TRUE(d.child->started());
  std::this_thread::sleep_for(700ms);
  std::thread writer([&imu] {
    imu.stream(1500ms);
    std::this_thread::sleep_for(1200ms);  // the IMU goes silent
    imu.stream(800ms);
  });
  std::size_t poses = 0;
  const auto got = status_messages(sink.collect(3800ms), &poses);
  writer.join();
  d.child->signal(SIGTERM);
  EXPECT_EQ(d.child->wait(3000ms).code, 0);
  const std::string log = read_text(d.log);
  EXPECT_GT(poses, 150U) << log;
  std::size_t lost = 0;
  for (const auto& m : got) lost += m.state == pipeline::StreamState::kImuLost ? 1 : 0;
  EXPECT_GE(lost, 9U) << "status messages while the IMU was silent\n" << log;
  const auto lost_at = log.find("imu: data lost");
  ASSERT_NE(lost_at, std::string::npos) << log;
  const auto again = log.find("imu: data again after ", lost_at);
  ASSERT_NE(again, std::string::npos) << log;
  const double gap_s = std::strtod(log.c_str() + again + 22, nullptr);
  EXPECT_GT(gap_s, 1.0) << log;
  EXPECT_LT(gap_s, 1.6) << log;
  record("ImuLossAndRecoveryAreLoggedAndStatusSent",
         std::to_string(poses) + " poses, " + std::to_string(lost) +
             " imu-lost status messages, logged gap " + std::to_string(gap_s) + " s");
}

}  // namespace
}  // namespace lins::reliability
