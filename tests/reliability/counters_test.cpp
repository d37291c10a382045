// Source counters (issue 17): datagrams dropped by the source filter and oversize datagrams are
// counted by the UDP source; they must reach the periodic log and the end-of-run counters
// (`source.lidar.filtered`, `source.lidar.oversize`), not stay internal.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <thread>

#include "tests/reliability/daemon_process.hpp"
#include "tests/reliability/reliability_support.hpp"

namespace lins::reliability {
namespace {

using namespace std::chrono_literals;

void send_datagrams(std::uint16_t port, std::size_t bytes, int count) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(port);
  const std::vector<std::uint8_t> payload(bytes, 0x5A);
  for (int i = 0; i < count; ++i) {
    (void)::sendto(fd, payload.data(), payload.size(), 0, reinterpret_cast<sockaddr*>(&a),
                   sizeof a);
    std::this_thread::sleep_for(5ms);
  }
  ::close(fd);
}

/// Runs linsd with the lidar on a known port, sends `count` datagrams of `bytes`, stops it and
/// returns its log.
std::string run_and_send(const std::string& name, const std::string& sensor_address,
                         std::size_t bytes, int count) {
  const fs::path dir = fresh_dir(name);
  const std::uint16_t lidar_port = free_loopback_port();
  const fs::path cfg = write_loopback_run_config(dir, (dir / "no-tty").string(),
                                                 free_loopback_port(), "linsd", lidar_port,
                                                 sensor_address);
  ChildProcess d({LINSD_EXE, "run", "-c", cfg.string()}, dir / "linsd.log");
  EXPECT_TRUE(d.started());
  std::this_thread::sleep_for(800ms);
  send_datagrams(lidar_port, bytes, count);
  std::this_thread::sleep_for(500ms);
  d.signal(SIGTERM);
  const ChildExit e = d.wait(3000ms);
  EXPECT_EQ(e.code, 0);
  return read_text(dir / "linsd.log");
}

TEST(ReliabilityCounters, SourceFilterDropsAreReported) {
  const std::string log = run_and_send("FilterDropsReported", "10.9.9.9", 1206, 7);
  EXPECT_NE(log.find("  source.lidar.filtered: 7"), std::string::npos) << log;
  // The periodic line comes at the first change (then at most once a minute): 1..7 drops.
  const auto line = log.find(": filtered ");
  ASSERT_NE(line, std::string::npos) << "periodic line\n" << log;
  EXPECT_NE(log.rfind("source ", line), std::string::npos) << log;
  const long n = std::strtol(log.c_str() + line + 11, nullptr, 10);
  EXPECT_GE(n, 1);
  EXPECT_LE(n, 7);
}

TEST(ReliabilityCounters, OversizeDatagramsAreReported) {
  const std::string log = run_and_send("OversizeReported", "", 4000, 5);
  EXPECT_NE(log.find("  source.lidar.oversize: 5"), std::string::npos) << log;
}

}  // namespace
}  // namespace lins::reliability
