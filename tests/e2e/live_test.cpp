// Live end-to-end (issue 6): lins-sim --live plays a city drive on loopback UDP and a
// pseudo-terminal whose device end answers the Xbus configuration like an MTi; `linsd run`
// configures the device, estimates and publishes; lins-listen records the pose stream. Checks:
// one pose per IMU sample sent, sequence numbers without gaps, the live trajectory against the
// deterministic replay of what was sent, and SIGTERM -> exit 0 within 1 s with map.pcd saved.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "drivers/xsens/xbus_writer.hpp"
#include "drivers/xsens/xsens_device_configurator.hpp"
#include "lins/trajectory/tum.hpp"
#include "tests/e2e/e2e_support.hpp"
#include "tests/support/child_process.hpp"
#include "tools/lins-sim/mti_emulator.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr int kDriveSeconds = 20;
constexpr double kLeadSeconds = 5.0;  // simulation runs ahead while linsd starts

// Under ASan or TSan the daemon runs several times slower than real time, so the live run drops
// scans as live mode should and its result differs from the replay by more than the bound.
// The real-time bounds (live vs replay, SIGTERM latency) are asserted by the unsanitized
// build that CI runs; a sanitized build reports them and checks everything else.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kRealTimeBuild = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool kRealTimeBuild = false;
#else
constexpr bool kRealTimeBuild = true;
#endif
#else
constexpr bool kRealTimeBuild = true;
#endif

using lins::e2e::json_number;
using lins::e2e::slurp;

/// A counter from linsd's end-of-run summary ("  name: value"), 0 when not listed.
double summary_counter(const std::string& log, const std::string& name) {
  const auto pos = log.find("  " + name + ": ");
  if (pos == std::string::npos) return 0.0;
  return std::strtod(log.c_str() + pos + name.size() + 4, nullptr);
}

struct Pose {
  long long t_us;  // TUM time rounded to microseconds: the key shared by live and replay
  double x, y, z;
};

std::vector<Pose> read_tum(const fs::path& p) {
  std::vector<Pose> out;
  for (const auto& pose : lins::trajectory::scan_tum(p).poses) {
    out.push_back({(pose.time + 500) / 1000, pose.p.x(), pose.p.y(), pose.p.z()});
  }
  return out;
}

/// A UDP port nobody uses right now (bound to 0, then released).
std::uint16_t free_udp_port() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    if (fd >= 0) ::close(fd);
    return 0;
  }
  ::close(fd);
  return ntohs(a.sin_port);
}

using Child = lins::test::ChildProcess;

double path_length(const std::vector<Pose>& gt) {
  double d = 0;
  for (std::size_t i = 1; i < gt.size(); ++i)
    d += std::hypot(gt[i].x - gt[i - 1].x, gt[i].y - gt[i - 1].y, gt[i].z - gt[i - 1].z);
  return d;
}

// The simulator's device end against linsd's configurator, byte for byte (no I/O).
TEST(LiveDevice, ConfiguratorCompletesAgainstTheEmulatedMti) {
  const auto outputs = lins::xsens::default_imu_outputs(400);
  lins::sim::MtiEmulator device(outputs);
  lins::xsens::MtiConfiguratorSettings settings;
  settings.outputs = outputs;
  lins::xsens::MtiConfigurator host(settings);
  lins::xsens::XbusFramer replies;
  host.start(0);
  for (int step = 0; step < 10 && !host.done() && !host.failed(); ++step) {
    device.on_host_bytes(host.take_output());
    replies.push(device.take_output(),
                 [&host](const lins::xsens::XbusFrame& f) { host.on_frame(f, 0); });
    if (step == 0) {
      EXPECT_FALSE(device.measuring()) << "GoToConfig stops the data";
    }
  }
  EXPECT_TRUE(host.done()) << host.failure_reason();
  EXPECT_TRUE(device.measuring());
  EXPECT_EQ(host.commands_sent(), 3U);
  EXPECT_EQ(device.stats().output_config_mismatches, 0U);
  EXPECT_EQ(device.stats().errors_sent, 0U);
}

TEST(LiveDevice, OutputConfigurationOnlyInConfigMode) {
  lins::sim::MtiEmulator device(lins::xsens::default_imu_outputs(400));
  std::array<std::uint8_t, 256> cmd{};
  const auto entries = lins::xsens::default_imu_outputs(200);
  const std::size_t n = lins::xsens::write_set_output_configuration(entries.view(), cmd);
  device.on_host_bytes(lins::ByteSpan(cmd.data(), n));  // still measuring: refused
  lins::xsens::XbusFramer replies;
  std::vector<std::uint8_t> mids;
  replies.push(device.take_output(), [&mids](const lins::xsens::XbusFrame& f) { mids.push_back(f.mid); });
  ASSERT_EQ(mids.size(), 1U);
  EXPECT_EQ(mids[0], lins::xsens::mid::kError);
  EXPECT_EQ(device.stats().errors_sent, 1U);
}

TEST(LiveDaemon, PosePerImuSampleMatchesReplayAndStopsCleanly) {
  const fs::path dir = fs::path(LINS_E2E_WORK) / ("live_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "state");
  const std::uint16_t data_port = free_udp_port();
  const std::uint16_t aux_port = free_udp_port();
  const std::uint16_t out_port = free_udp_port();
  ASSERT_TRUE(data_port != 0 && aux_port != 0 && out_port != 0);
  ASSERT_TRUE(data_port != aux_port && aux_port != out_port && data_port != out_port);

  Child listen({LINS_LISTEN_EXE, "--listen", "127.0.0.1:" + std::to_string(out_port), "--quiet",
                "--tum", (dir / "live.tum").string(), "--report",
                (dir / "listen.json").string(), "--stats-interval", "0"},
               dir / "listen.log");
  Child sim({LINS_SIM_EXE, "--scene", "city", "--seconds", std::to_string(kDriveSeconds),
             "--seed", "5", "--live", "--live-lidar-port", std::to_string(data_port),
             "--live-aux-port", std::to_string(aux_port), "--live-lead",
             std::to_string(kLeadSeconds), "--live-config", (dir / "live.yaml").string(), "--out",
             (dir / "rec").string()},
            dir / "sim.log");
  ASSERT_TRUE(listen.started() && sim.started());
  const auto config_deadline = Clock::now() + 20s;
  while (!fs::exists(dir / "live.yaml") && Clock::now() < config_deadline)
    std::this_thread::sleep_for(20ms);
  ASSERT_TRUE(fs::exists(dir / "live.yaml")) << slurp(dir / "sim.log");
  Child linsd({LINSD_EXE, "run", "-c", (dir / "live.yaml").string(), "--set",
               "output.destination=\"127.0.0.1:" + std::to_string(out_port) + "\""},
              dir / "linsd.log", {"STATE_DIRECTORY=" + (dir / "state").string()});
  ASSERT_TRUE(linsd.started());

  ASSERT_EQ(sim.wait(std::chrono::seconds(kDriveSeconds + 60)).code, 0) << slurp(dir / "sim.log");
  std::this_thread::sleep_for(1s);  // the last samples through the output stage
  // The map on request, while running: SIGUSR1 -> $STATE_DIRECTORY/map.pcd.
  EXPECT_FALSE(fs::exists(dir / "state" / "map.pcd"));
  linsd.signal(SIGUSR1);
  const auto save_deadline = Clock::now() + 10s;
  while (!fs::exists(dir / "state" / "map.pcd") && Clock::now() < save_deadline)
    std::this_thread::sleep_for(20ms);
  EXPECT_TRUE(fs::exists(dir / "state" / "map.pcd")) << "SIGUSR1 did not save the map";
  const auto saved_on_request = fs::exists(dir / "state" / "map.pcd")
                                    ? fs::file_size(dir / "state" / "map.pcd")
                                    : std::uintmax_t{0};
  EXPECT_GT(saved_on_request, 100U);
  const auto term = Clock::now();
  linsd.signal(SIGTERM);
  const int linsd_rc = linsd.wait(10s).code;
  const double stop_s = std::chrono::duration<double>(Clock::now() - term).count();
  listen.signal(SIGINT);
  EXPECT_EQ(listen.wait(5s).code, 0);
  const std::string log = slurp(dir / "linsd.log");
  EXPECT_EQ(linsd_rc, 0) << log;
  if (kRealTimeBuild) {
    EXPECT_LT(stop_s, 1.0) << "SIGTERM to exit";
  }
  ASSERT_TRUE(fs::exists(dir / "state" / "map.pcd")) << log;
  EXPECT_NE(slurp(dir / "state" / "map.pcd").find("\nPOINTS "), std::string::npos);
  EXPECT_NE(log.find("xsens: device configured"), std::string::npos) << log;
  // Saved twice: on SIGUSR1 and at the stop.
  std::size_t saves = 0;
  for (auto at = log.find("linsd: saved "); at != std::string::npos;
       at = log.find("linsd: saved ", at + 1)) {
    ++saves;
  }
  EXPECT_EQ(saves, 2U) << log;

  // The deterministic replay of exactly what was sent.
  Child replay({LINSD_EXE, "replay", "-c", (dir / "rec" / "config.yaml").string(), "--lidar",
                (dir / "rec" / "lidar.pcap").string(), "--imu",
                (dir / "rec" / "imu.xlog").string(), "--out", (dir / "replay").string(),
                "--deterministic", "--no-progress"},
               dir / "replay.log");
  ASSERT_EQ(replay.wait(120s).code, 0) << slurp(dir / "replay.log");

  const auto live = read_tum(dir / "live.tum");
  const auto ref = read_tum(dir / "replay" / "poses.tum");  // one per IMU sample sent
  const auto gt = read_tum(dir / "rec" / "groundtruth.tum");
  ASSERT_GT(ref.size(), 1000U);
  ASSERT_FALSE(live.empty());

  // Every IMU sample -> one pose; only samples before the first pose (the port still
  // opening) may be missing.
  std::size_t before_first = 0;
  while (before_first < ref.size() && ref[before_first].t_us < live.front().t_us) ++before_first;
  const std::string listen_report = slurp(dir / "listen.json");
  std::cout << "[measured] live: " << live.size() << " poses for " << ref.size()
            << " IMU samples sent (" << before_first << " before the first pose); stop "
            << stop_s * 1e3 << " ms after SIGTERM; listener " << listen_report;
  EXPECT_EQ(live.size() + before_first, ref.size());
  EXPECT_LT(before_first, 40U) << "more than 0.1 s of samples lost at the start";
  EXPECT_EQ(json_number(listen_report, "poses"), static_cast<double>(live.size()));
  EXPECT_EQ(json_number(listen_report, "gaps"), 0.0);
  EXPECT_EQ(json_number(listen_report, "missing"), 0.0);
  EXPECT_EQ(json_number(listen_report, "reordered"), 0.0);
  EXPECT_EQ(json_number(listen_report, "errors"), 0.0);
  EXPECT_EQ(json_number(listen_report, "last_sequence") - json_number(listen_report, "first_sequence") + 1,
            static_cast<double>(live.size()));
  for (std::size_t i = 1; i < live.size(); ++i)
    ASSERT_GT(live[i].t_us, live[i - 1].t_us) << "pose times not increasing at " << i;

  // Live vs replay at the same sample times. The live run is threaded: an estimate reaches
  // the output stage a few samples later than in the replay, and a scan dropped under load
  // changes the next update, so the two are not bit-identical; both estimate the same motion,
  // and their difference must be a small fraction of the drift budget (MRO <= 1 % of the
  // distance): 10 % of it at the end point, 20 % anywhere.
  std::map<long long, const Pose*> by_time;
  for (const auto& p : ref) by_time[p.t_us] = &p;
  double max_diff = 0;
  double end_diff = 0;
  std::size_t matched = 0;
  for (const auto& p : live) {
    const auto it = by_time.find(p.t_us);
    if (it == by_time.end()) continue;
    ++matched;
    end_diff = std::hypot(p.x - it->second->x, p.y - it->second->y, p.z - it->second->z);
    max_diff = std::max(max_diff, end_diff);
  }
  const double distance = path_length(gt);
  std::cout << "[measured] live vs replay: " << matched << " matched poses, max difference "
            << max_diff << " m, end point " << end_diff << " m, distance " << distance
            << " m; scans dropped " << summary_counter(log, "ring.scans.dropped_newest")
            << ", lidar unlocked packets " << summary_counter(log, "lidar_clock.unlocked_packets")
            << '\n';
  EXPECT_EQ(matched, live.size()) << "live pose times differ from the replay's";
  if (kRealTimeBuild) {
    EXPECT_LE(end_diff, 0.001 * distance);
    EXPECT_LE(max_diff, 0.002 * distance);
  } else {
    std::cout << "[sanitized build] slower than real time: the live-vs-replay and SIGTERM "
                 "bounds are reported, not asserted (the unsanitized build asserts them)\n";
  }
  EXPECT_EQ(summary_counter(log, "lidar_clock.unlocked_packets"), 0.0);
  fs::remove_all(dir / "rec");  // 20 MB of capture: keep only the logs
}

}  // namespace
