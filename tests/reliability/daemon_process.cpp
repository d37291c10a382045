#include "tests/reliability/daemon_process.hpp"

#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <fstream>
#include <thread>

extern char** environ;

namespace lins::reliability {

ChildProcess::ChildProcess(const std::vector<std::string>& args, const std::filesystem::path& log,
                           const std::vector<std::string>& extra_env, int stdout_fd) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<std::string> env_store = extra_env;
  std::vector<char*> envp;
  for (char** e = environ; *e != nullptr; ++e) envp.push_back(*e);
  for (auto& e : env_store) envp.push_back(e.data());
  envp.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (stdout_fd >= 0) {
    posix_spawn_file_actions_adddup2(&fa, stdout_fd, 1);
  } else {
    posix_spawn_file_actions_adddup2(&fa, 2, 1);
  }
  if (posix_spawn(&pid_, args[0].c_str(), &fa, nullptr, argv.data(), envp.data()) != 0) pid_ = -1;
  posix_spawn_file_actions_destroy(&fa);
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !ended_) {
    ::kill(pid_, SIGKILL);
    int st = 0;
    ::waitpid(pid_, &st, 0);
  }
}

void ChildProcess::signal(int sig) const {
  if (pid_ > 0 && !ended_) ::kill(pid_, sig);
}

bool ChildProcess::running() {
  (void)wait(std::chrono::milliseconds(0));
  return pid_ > 0 && !ended_;
}

ChildExit ChildProcess::wait(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (pid_ > 0 && !ended_) {
    int st = 0;
    if (::waitpid(pid_, &st, WNOHANG) == pid_) {
      ended_ = true;
      exit_.exited = WIFEXITED(st);
      exit_.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
      exit_.signal = WIFSIGNALED(st) ? WTERMSIG(st) : 0;
      break;
    }
    if (std::chrono::steady_clock::now() >= deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return exit_;
}

LoopbackUdpSocket::LoopbackUdpSocket() {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  if (fd_ >= 0 && ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) == 0) {
    port_ = ntohs(a.sin_port);
  }
}

LoopbackUdpSocket::~LoopbackUdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

std::vector<std::vector<std::uint8_t>> LoopbackUdpSocket::collect(std::chrono::milliseconds d) {
  std::vector<std::vector<std::uint8_t>> out;
  const auto end = std::chrono::steady_clock::now() + d;
  std::array<std::uint8_t, 2048> buf{};
  while (std::chrono::steady_clock::now() < end) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 10) <= 0) continue;
    const ssize_t n = ::recv(fd_, buf.data(), buf.size(), 0);
    if (n > 0) out.emplace_back(buf.begin(), buf.begin() + n);
  }
  return out;
}

std::uint16_t free_loopback_port() {
  return LoopbackUdpSocket().port();
}

std::filesystem::path write_loopback_run_config(const std::filesystem::path& dir,
                                                const std::string& imu_device,
                                                std::uint16_t pose_port, const std::string& format,
                                                std::uint16_t lidar_port,
                                                const std::string& sensor_address) {
  const std::filesystem::path cfg = dir / "run.yaml";
  std::ofstream(cfg) << "lidar:\n  bind_address: \"127.0.0.1\"\n  sensor_address: \""
                     << sensor_address << "\"\n  port: "
                     << (lidar_port != 0 ? lidar_port : free_loopback_port())
                     << "\n  aux_port: " << free_loopback_port() << "\nimu:\n  device: \""
                     << imu_device << "\"\n  configure_device: false\noutput:\n"
                     << "  destination: \"127.0.0.1:" << pose_port << "\"\n  format: " << format
                     << "\n";
  return cfg;
}

}  // namespace lins::reliability
