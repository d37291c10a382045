#include "tests/reliability/daemon_process.hpp"

#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <fstream>
#include <thread>

namespace lins::reliability {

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
