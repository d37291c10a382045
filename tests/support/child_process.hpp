// A tool (linsd, lins-sim, lins-listen, ...) as a child process for the end-to-end and
// reliability tests: spawned with its stdout/stderr to a log file or to a given descriptor,
// signalled, and waited for with a bound.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace lins::test {

struct ChildExit {
  bool exited = false;  ///< false: still running after the wait, or killed by a signal
  int code = -1;        ///< exit status when `exited`
  int signal = 0;       ///< the signal that killed it, 0 if none
};

class ChildProcess {
 public:
  /// `stdout_fd` < 0: stdout and stderr to `log`; otherwise stdout to `stdout_fd`, stderr to
  /// `log`. `extra_env` entries ("NAME=value") are added to the environment.
  ChildProcess(const std::vector<std::string>& args, const std::filesystem::path& log,
               const std::vector<std::string>& extra_env = {}, int stdout_fd = -1);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  [[nodiscard]] bool started() const noexcept { return pid_ > 0; }
  void signal(int sig) const;
  /// Waits up to `timeout` for the child to end.
  ChildExit wait(std::chrono::milliseconds timeout);
  [[nodiscard]] bool running();

 private:
  pid_t pid_ = -1;
  bool ended_ = false;
  ChildExit exit_;
};

}  // namespace lins::test
