// --live playback: sends each lidar datagram to 127.0.0.1 over UDP and writes each IMU frame
// into a pseudo-terminal (raw mode) at its receive time, paced by the wall clock, so the daemon
// can run against the simulator as against real sensors.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "tools/lins-sim/simulator.hpp"

namespace lins::sim {

class LiveSink final : public SimSink {
 public:
  /// Opens the UDP socket and the pseudo-terminal; throws std::runtime_error on failure.
  LiveSink(std::uint16_t data_port, double speed, const SimOptions& options);
  ~LiveSink() override;
  LiveSink(const LiveSink&) = delete;
  LiveSink& operator=(const LiveSink&) = delete;

  void on_datagram(const Datagram& d) override;
  void on_imu(const ImuFrame& frame) override;
  /// The slave side to open as the IMU serial device.
  [[nodiscard]] const std::string& pty_path() const noexcept { return pty_path_; }
  [[nodiscard]] std::uint64_t serial_bytes_dropped() const noexcept { return pty_dropped_; }

 private:
  void wait_until(TimeNs t);

  int udp_ = -1;
  int pty_master_ = -1;
  int pty_slave_ = -1;
  std::string pty_path_;
  std::uint16_t data_port_;
  std::uint16_t aux_port_;
  double speed_;
  TimeNs t0_;
  std::chrono::steady_clock::time_point wall0_;
  std::uint64_t pty_dropped_ = 0;
};

}  // namespace lins::sim
