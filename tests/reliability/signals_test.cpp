// Signals (issue 17): SIGHUP stops linsd cleanly with the map saved (docs/daemon.md, "systemd"),
// and a closed stdout pipe (`linsd run ... | head -3`) never kills it. The daemon runs on
// loopback with no sensor attached (the IMU device is absent: it is retried, never required).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <thread>

#include "tests/reliability/daemon_process.hpp"
#include "tests/reliability/reliability_support.hpp"

namespace lins::reliability {
namespace {

using namespace std::chrono_literals;

struct IdleDaemon {
  fs::path dir;
  fs::path state;
  fs::path log;
  std::unique_ptr<ChildProcess> child;
};

IdleDaemon start_idle_daemon(const std::string& name, int stdout_fd = -1) {
  IdleDaemon d;
  d.dir = fresh_dir(name);
  d.state = d.dir / "state";
  fs::create_directories(d.state);
  d.log = d.dir / "linsd.log";
  const fs::path cfg =
      write_loopback_run_config(d.dir, (d.dir / "no-tty").string(), free_loopback_port());
  d.child = std::make_unique<ChildProcess>(
      std::vector<std::string>{LINSD_EXE, "run", "-c", cfg.string()}, d.log,
      std::vector<std::string>{"STATE_DIRECTORY=" + d.state.string()}, stdout_fd);
  return d;
}

TEST(ReliabilitySignals, SighupStopsCleanlyAndSavesTheMap) {
  IdleDaemon d = start_idle_daemon("SighupStopsCleanly");
  ASSERT_TRUE(d.child->started());
  std::this_thread::sleep_for(1500ms);
  ASSERT_TRUE(d.child->running()) << read_text(d.log);
  d.child->signal(SIGHUP);
  const ChildExit e = d.child->wait(3000ms);
  EXPECT_TRUE(e.exited) << "killed by signal " << e.signal << "\n" << read_text(d.log);
  EXPECT_EQ(e.code, 0) << read_text(d.log);
  EXPECT_TRUE(fs::exists(d.state / "map.pcd")) << read_text(d.log);
  EXPECT_NE(read_text(d.log).find("stop requested by signal 1 (HUP)"), std::string::npos)
      << read_text(d.log);
}

TEST(ReliabilitySignals, ClosedStdoutPipeDoesNotKillTheDaemon) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ::close(fds[0]);  // the reader is gone (`| head -3` after three lines)
  IdleDaemon d = start_idle_daemon("ClosedStdoutPipe", fds[1]);
  ::close(fds[1]);
  ASSERT_TRUE(d.child->started());
  std::this_thread::sleep_for(1500ms);
  EXPECT_TRUE(d.child->running()) << "died writing to a closed pipe";
  d.child->signal(SIGTERM);
  const ChildExit e = d.child->wait(3000ms);
  EXPECT_TRUE(e.exited) << "killed by signal " << e.signal;
  EXPECT_EQ(e.code, 0);
  EXPECT_TRUE(fs::exists(d.state / "map.pcd"));
}

}  // namespace
}  // namespace lins::reliability
