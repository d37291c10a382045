// A `linsd run` (or any tool) as a child process for the daemon-integrity tests: spawned with
// its stdout/stderr to a log file or to a given descriptor, signalled, waited for with a bound.
// Loopback only; the configuration helper picks free UDP ports on 127.0.0.1.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/child_process.hpp"

namespace lins::reliability {

using test::ChildExit;
using test::ChildProcess;

/// A UDP socket bound to 127.0.0.1 on a free port, collecting what the daemon sends there.
class LoopbackUdpSocket {
 public:
  LoopbackUdpSocket();
  ~LoopbackUdpSocket();
  LoopbackUdpSocket(const LoopbackUdpSocket&) = delete;
  LoopbackUdpSocket& operator=(const LoopbackUdpSocket&) = delete;
  [[nodiscard]] std::uint16_t port() const { return port_; }
  /// Every datagram that arrives within `d`.
  std::vector<std::vector<std::uint8_t>> collect(std::chrono::milliseconds d);

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
};

/// A free UDP port on 127.0.0.1 (bound, then released).
std::uint16_t free_loopback_port();

/// A `linsd run` configuration on loopback: the lidar on `lidar_port` (0: a free one; the aux
/// port is free) accepting `sensor_address` ("" = any), the IMU on `imu_device` (need not
/// exist), poses to 127.0.0.1:`pose_port`, format `format`, written to `dir`/run.yaml.
std::filesystem::path write_loopback_run_config(const std::filesystem::path& dir,
                                                const std::string& imu_device,
                                                std::uint16_t pose_port,
                                                const std::string& format = "linsd",
                                                std::uint16_t lidar_port = 0,
                                                const std::string& sensor_address = "");

}  // namespace lins::reliability
