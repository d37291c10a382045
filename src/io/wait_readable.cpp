#include "wait_readable.hpp"

#include <poll.h>

#include <cerrno>

namespace lins::io {

WaitResult wait_fd(int fd, std::chrono::milliseconds timeout, bool for_write) {
  pollfd p{};
  p.fd = fd;
  p.events = for_write ? POLLOUT : POLLIN;
  const int rc = ::poll(&p, 1, static_cast<int>(timeout.count()));
  if (rc < 0 && errno == EINTR) return WaitResult::kTimeout;  // a signal: let the caller decide
  if (rc < 0) return WaitResult::kError;
  if (rc == 0) return WaitResult::kTimeout;
  if ((p.revents & (POLLIN | POLLOUT)) != 0) return WaitResult::kReady;
  if ((p.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0) return WaitResult::kHangup;
  return WaitResult::kReady;
}

std::chrono::milliseconds remaining(std::chrono::steady_clock::time_point deadline) {
  const auto left = deadline - std::chrono::steady_clock::now();
  if (left <= std::chrono::steady_clock::duration::zero()) return std::chrono::milliseconds(0);
  // Round up so a sub-millisecond remainder still waits instead of spinning.
  return std::chrono::ceil<std::chrono::milliseconds>(left);
}

}  // namespace lins::io
