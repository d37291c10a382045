// SystemdNotifier: the datagram reaches $NOTIFY_SOCKET; without it every call is a no-op.
#include "lins/pipeline/sd_notify.hpp"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

namespace lins::pipeline {
namespace {

TEST(SdNotify, SendsReadyAndWatchdogToTheNotifySocket) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("pipeline_notify_" + std::to_string(::getpid()) + ".sock");
  std::filesystem::remove(path);
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::strncpy(a.sun_path, path.c_str(), sizeof a.sun_path - 1);
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  ::setenv("NOTIFY_SOCKET", path.c_str(), 1);
  ::setenv("WATCHDOG_USEC", "5000000", 1);
  ::unsetenv("WATCHDOG_PID");
  {
    SystemdNotifier n;
    ASSERT_TRUE(n.enabled());
    ASSERT_TRUE(n.watchdog_period().has_value());
    EXPECT_EQ(n.watchdog_period()->count(), 5'000'000);
    EXPECT_TRUE(n.ready());
    EXPECT_TRUE(n.watchdog());
  }
  char buf[64] = {};
  ASSERT_EQ(::recv(fd, buf, sizeof buf, 0), 7);
  EXPECT_EQ(std::string(buf, 7), "READY=1");
  ASSERT_EQ(::recv(fd, buf, sizeof buf, 0), 10);
  EXPECT_EQ(std::string(buf, 10), "WATCHDOG=1");
  ::close(fd);
  std::filesystem::remove(path);
  ::unsetenv("NOTIFY_SOCKET");
  ::unsetenv("WATCHDOG_USEC");
  SystemdNotifier off;
  EXPECT_FALSE(off.enabled());
  EXPECT_FALSE(off.ready());
  EXPECT_FALSE(off.watchdog_period().has_value());
}

}  // namespace
}  // namespace lins::pipeline
