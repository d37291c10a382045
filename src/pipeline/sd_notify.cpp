#include "lins/pipeline/sd_notify.hpp"

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace lins::pipeline {

SystemdNotifier::SystemdNotifier() {
  const char* path = std::getenv("NOTIFY_SOCKET");
  if (path != nullptr && (path[0] == '/' || path[0] == '@') &&
      std::strlen(path) < sizeof(sockaddr_un::sun_path)) {
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    if (fd_ >= 0) {
      sockaddr_un addr{};
      addr.sun_family = AF_UNIX;
      const std::size_t len = std::strlen(path);
      std::memcpy(addr.sun_path, path, len);
      if (path[0] == '@') addr.sun_path[0] = '\0';  // abstract namespace
      const auto addr_len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + len);
      if (::connect(fd_, reinterpret_cast<const sockaddr*>(&addr), addr_len) != 0) {
        ::close(fd_);
        fd_ = -1;
      }
    }
  }
  if (const char* usec = std::getenv("WATCHDOG_USEC")) {
    char* end = nullptr;
    const long long v = std::strtoll(usec, &end, 10);
    const char* pid = std::getenv("WATCHDOG_PID");
    const bool for_us = pid == nullptr || std::strtoll(pid, nullptr, 10) == ::getpid();
    if (end != usec && *end == '\0' && v > 0 && for_us) watchdog_ = std::chrono::microseconds(v);
  }
}

SystemdNotifier::~SystemdNotifier() {
  if (fd_ >= 0) ::close(fd_);
}

bool SystemdNotifier::notify(std::string_view state) noexcept {
  if (fd_ < 0) return false;
  return ::send(fd_, state.data(), state.size(), MSG_NOSIGNAL | MSG_DONTWAIT) ==
         static_cast<ssize_t>(state.size());
}

}  // namespace lins::pipeline
