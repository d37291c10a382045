// Blocking wait on a file descriptor with a timeout (poll(2)); no spinning.
#pragma once

#include <chrono>

namespace lins::io {

enum class WaitResult { kReady, kTimeout, kHangup, kError };

/// Waits until `fd` is readable (or writable when `for_write`) or `timeout` elapses.
WaitResult wait_fd(int fd, std::chrono::milliseconds timeout, bool for_write = false);

/// Milliseconds left until `deadline` (never negative).
std::chrono::milliseconds remaining(std::chrono::steady_clock::time_point deadline);

}  // namespace lins::io
