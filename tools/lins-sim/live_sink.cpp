#include "tools/lins-sim/live_sink.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace lins::sim {

LiveSink::LiveSink(std::uint16_t data_port, double speed, const SimOptions& options)
    : data_port_(data_port),
      aux_port_(options.lidar_spec().aux_port),
      speed_(speed > 0.0 ? speed : 1.0),
      t0_(options.start_time),
      wall0_(std::chrono::steady_clock::now()) {
  udp_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (udp_ < 0) throw std::runtime_error(std::string("UDP socket: ") + std::strerror(errno));
  pty_master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (pty_master_ < 0 || ::grantpt(pty_master_) != 0 || ::unlockpt(pty_master_) != 0) {
    throw std::runtime_error(std::string("pseudo-terminal: ") + std::strerror(errno));
  }
  const char* name = ::ptsname(pty_master_);
  if (name == nullptr) throw std::runtime_error("ptsname failed");
  pty_path_ = name;
  // Keep the slave open in raw mode so bytes pass unchanged and writes never fail with EIO.
  pty_slave_ = ::open(pty_path_.c_str(), O_RDWR | O_NOCTTY);
  if (pty_slave_ < 0) throw std::runtime_error("cannot open " + pty_path_);
  termios tio{};
  ::tcgetattr(pty_slave_, &tio);
  ::cfmakeraw(&tio);
  ::tcsetattr(pty_slave_, TCSANOW, &tio);
  ::fcntl(pty_master_, F_SETFL, ::fcntl(pty_master_, F_GETFL) | O_NONBLOCK);
}

LiveSink::~LiveSink() {
  if (udp_ >= 0) ::close(udp_);
  if (pty_slave_ >= 0) ::close(pty_slave_);
  if (pty_master_ >= 0) ::close(pty_master_);
}

void LiveSink::wait_until(TimeNs t) {
  const auto offset =
      std::chrono::nanoseconds(static_cast<std::int64_t>(static_cast<double>(t - t0_) / speed_));
  std::this_thread::sleep_until(wall0_ + offset);
}

void LiveSink::on_datagram(const Datagram& d) {
  wait_until(d.receive_time);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  to.sin_port = htons(d.is_data ? data_port_ : aux_port_);
  (void)::sendto(udp_, d.bytes.data(), d.size, 0, reinterpret_cast<const sockaddr*>(&to),
                 sizeof to);
}

void LiveSink::on_imu(const ImuFrame& f) {
  if (f.dropped) return;
  wait_until(f.receive_time);
  const ssize_t n = ::write(pty_master_, f.bytes.data(), f.size);
  if (n < static_cast<ssize_t>(f.size))
    pty_dropped_ += f.size - static_cast<std::size_t>(std::max<ssize_t>(n, 0));
}

}  // namespace lins::sim
