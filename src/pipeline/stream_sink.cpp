#include "lins/pipeline/stream_sink.hpp"

#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace lins::pipeline {
namespace {

struct BaudSpeed {
  std::uint32_t baud;
  speed_t speed;
};
constexpr std::array<BaudSpeed, 15> kBaudSpeeds{{{9600, B9600},
                                                 {19200, B19200},
                                                 {38400, B38400},
                                                 {57600, B57600},
                                                 {115200, B115200},
                                                 {230400, B230400},
                                                 {460800, B460800},
                                                 {500000, B500000},
                                                 {576000, B576000},
                                                 {921600, B921600},
                                                 {1000000, B1000000},
                                                 {1500000, B1500000},
                                                 {2000000, B2000000},
                                                 {3000000, B3000000},
                                                 {4000000, B4000000}}};

std::string errno_text() { return std::string(std::strerror(errno)); }

void set_multicast_options(int fd, const UdpEndpoint& ep, const UdpSinkOptions& o) {
  const int ttl = o.multicast_ttl;
  const int loop = o.multicast_loop ? 1 : 0;
  int rc = 0;
  if (ep.family == AF_INET) {
    rc |= setsockopt(fd, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl);
    rc |= setsockopt(fd, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop);
  } else {
    rc |= setsockopt(fd, IPPROTO_IPV6, IPV6_MULTICAST_HOPS, &ttl, sizeof ttl);
    rc |= setsockopt(fd, IPPROTO_IPV6, IPV6_MULTICAST_LOOP, &loop, sizeof loop);
  }
  if (rc != 0) throw std::runtime_error("cannot set multicast options: " + errno_text());
}

/// Raw 8N1 at `speed`, no flow control, no output processing (a 0x0A stays 0x0A).
void configure_serial(int fd, speed_t speed, const std::string& device) {
  termios t{};
  if (::tcgetattr(fd, &t) != 0) {
    throw std::runtime_error("serial output " + device + ": not a terminal: " + errno_text());
  }
  ::cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS);
  if (::cfsetispeed(&t, speed) != 0 || ::cfsetospeed(&t, speed) != 0 ||
      ::tcsetattr(fd, TCSANOW, &t) != 0) {
    throw std::runtime_error("serial output " + device + ": cannot set the baud rate: " +
                             errno_text());
  }
}

}  // namespace

unsigned serial_speed(std::uint32_t baud) {
  for (const BaudSpeed& b : kBaudSpeeds) {
    if (b.baud == baud) return b.speed;
  }
  throw std::invalid_argument("serial baud " + std::to_string(baud) + " is not a standard rate");
}

StreamSink StreamSink::udp(const std::string& destination, const UdpSinkOptions& o) {
  StreamSink s;
  s.endpoint_ = resolve_udp_endpoint(destination);
  s.description_ = "udp " + destination;
  s.fd_ = ::socket(s.endpoint_.family, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (s.fd_ < 0) throw std::runtime_error("cannot open UDP socket: " + errno_text());
  if (s.endpoint_.multicast) set_multicast_options(s.fd_, s.endpoint_, o);  // ~StreamSink closes
  return s;
}

StreamSink StreamSink::serial(const std::string& device, std::uint32_t baud) {
  const auto speed = static_cast<speed_t>(serial_speed(baud));
  StreamSink s;
  s.serial_ = true;
  s.description_ = "serial " + device + " @ " + std::to_string(baud);
  s.fd_ = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (s.fd_ < 0) throw std::runtime_error("cannot open serial output " + device + ": " + errno_text());
  configure_serial(s.fd_, speed, device);
  return s;
}

StreamSink::StreamSink(StreamSink&& o) noexcept
    : fd_(std::exchange(o.fd_, -1)),
      serial_(o.serial_),
      endpoint_(std::move(o.endpoint_)),
      description_(std::move(o.description_)),
      rest_(o.rest_),
      rest_begin_(o.rest_begin_),
      rest_end_(o.rest_end_),
      stats_(o.stats_) {}

StreamSink::~StreamSink() {
  if (fd_ >= 0) ::close(fd_);
}

void StreamSink::count_error(int err) noexcept {
  stats_.last_errno = err;
  if (err == EAGAIN || err == EWOULDBLOCK) {
    ++stats_.would_block;
  } else {
    ++stats_.send_errors;
  }
}

bool StreamSink::send(ByteSpan frame) noexcept {
  if (frame.size() > kMaxSinkFrame) {
    count_error(EMSGSIZE);
    return false;
  }
  return serial_ ? send_serial(frame) : send_udp(frame);
}

bool StreamSink::send_udp(ByteSpan frame) noexcept {
  const ssize_t n = ::sendto(fd_, frame.data(), frame.size(), MSG_DONTWAIT | MSG_NOSIGNAL,
                             endpoint_.sockaddr_ptr(), endpoint_.length);
  if (n == static_cast<ssize_t>(frame.size())) return true;
  count_error(n < 0 ? errno : EMSGSIZE);
  return false;
}

int StreamSink::flush_rest() noexcept {
  while (rest_begin_ < rest_end_) {
    const ssize_t n = ::write(fd_, rest_.data() + rest_begin_, rest_end_ - rest_begin_);
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) {
      rest_begin_ = rest_end_ = 0;  // the device failed: the rest is lost with it
      return errno;
    }
    if (n <= 0) return EAGAIN;
    rest_begin_ += static_cast<std::size_t>(n);
  }
  rest_begin_ = rest_end_ = 0;
  return 0;
}

bool StreamSink::send_serial(ByteSpan frame) noexcept {
  if (const int err = flush_rest(); err != 0) {
    count_error(err);  // the line has not taken the previous frame yet (or failed): drop this one
    return false;
  }
  const ssize_t n = ::write(fd_, frame.data(), frame.size());
  if (n == static_cast<ssize_t>(frame.size())) return true;
  if (n < 0) {
    count_error(errno);
    return false;
  }
  // Part of the frame is on the line: keep the rest, it goes first next time.
  ++stats_.partial;
  const auto done = static_cast<std::size_t>(n);
  std::copy(frame.begin() + static_cast<std::ptrdiff_t>(done), frame.end(), rest_.begin());
  rest_begin_ = 0;
  rest_end_ = frame.size() - done;
  return true;
}

}  // namespace lins::pipeline
