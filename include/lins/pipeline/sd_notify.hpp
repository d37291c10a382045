// systemd notification protocol (sd_notify(3)) written directly: one datagram to the unix
// socket named by $NOTIFY_SOCKET (a path, or '@' for the abstract namespace). Without
// $NOTIFY_SOCKET (not started by systemd) every call is a no-op returning false.
#pragma once

#include <chrono>
#include <optional>
#include <string_view>

namespace lins::pipeline {

class SystemdNotifier {
 public:
  /// Reads $NOTIFY_SOCKET and $WATCHDOG_USEC once (start-up).
  SystemdNotifier();
  ~SystemdNotifier();
  SystemdNotifier(const SystemdNotifier&) = delete;
  SystemdNotifier& operator=(const SystemdNotifier&) = delete;

  [[nodiscard]] bool enabled() const noexcept { return fd_ >= 0; }
  /// The watchdog period systemd expects pings within ($WATCHDOG_USEC), if any.
  [[nodiscard]] std::optional<std::chrono::microseconds> watchdog_period() const noexcept {
    return watchdog_;
  }

  bool notify(std::string_view state) noexcept;  ///< e.g. "READY=1\nSTATUS=tracking"
  bool ready() noexcept { return notify("READY=1"); }
  bool watchdog() noexcept { return notify("WATCHDOG=1"); }
  bool stopping() noexcept { return notify("STOPPING=1"); }

 private:
  int fd_ = -1;
  std::optional<std::chrono::microseconds> watchdog_;
};

}  // namespace lins::pipeline
