#include "lins/io/udp_source.hpp"

#include <stdexcept>

#include "asio_includes.hpp"
#include "lins/io/clock.hpp"
#include "lins/io/log.hpp"
#include "wait_readable.hpp"

namespace lins::io {

namespace asio = boost::asio;
using asio::ip::udp;

namespace {
constexpr std::size_t kMaxUdpDatagram = 65536;  // receive buffer: any datagram fits
}  // namespace

std::optional<std::uint32_t> parse_ipv4(const std::string& text) {
  boost::system::error_code ec;
  const auto addr = asio::ip::make_address_v4(text, ec);
  if (ec) return std::nullopt;
  return addr.to_uint();
}

std::string format_ipv4(std::uint32_t ip) {
  return asio::ip::address_v4(ip).to_string();
}

struct UdpSource::Impl {
  asio::io_context io;
  udp::socket socket{io};
};

UdpSource::UdpSource(const UdpSourceOptions& options)
    : impl_(std::make_unique<Impl>()),
      options_(options),
      buffer_(std::max(kMaxUdpDatagram, options.max_datagram_bytes + 1)) {
  const std::string where = options_.bind_address + ":" + std::to_string(options_.port);
  const auto bind_ip = parse_ipv4(options_.bind_address);
  if (!bind_ip) throw std::runtime_error("udp " + where + ": not an IPv4 address");
  boost::system::error_code ec;
  auto& sock = impl_->socket;
  sock.open(udp::v4(), ec);
  // No SO_REUSEADDR: a second process on the same port must fail loudly, not starve silently.
  if (!ec) sock.bind(udp::endpoint(asio::ip::address_v4(*bind_ip), options_.port), ec);
  if (ec) throw std::runtime_error("udp " + where + ": cannot bind: " + ec.message());
  sock.non_blocking(true, ec);
  if (ec) throw std::runtime_error("udp " + where + ": cannot set non-blocking: " + ec.message());
  local_port_ = sock.local_endpoint().port();
  local_ip_ = *bind_ip;
  name_ = "udp:" + options_.bind_address + ":" + std::to_string(local_port_);

  sock.set_option(
      asio::socket_base::receive_buffer_size(static_cast<int>(options_.receive_buffer_bytes)), ec);
  asio::socket_base::receive_buffer_size granted;
  sock.get_option(granted, ec);
  granted_rcvbuf_ = ec ? 0U : static_cast<std::uint32_t>(granted.value());
  // Linux reports twice the usable size; less than the request means rmem_max capped it.
  auto& log = io_logger();
  if (granted_rcvbuf_ < options_.receive_buffer_bytes) {
    log.warn("{}: SO_RCVBUF requested {} bytes, granted {} (raise net.core.rmem_max)", name_,
             options_.receive_buffer_bytes, granted_rcvbuf_);
  } else {
    log.info("{}: SO_RCVBUF requested {} bytes, granted {}", name_, options_.receive_buffer_bytes,
             granted_rcvbuf_);
  }
}

UdpSource::~UdpSource() = default;

ReadStatus UdpSource::read(SourceRecord& out, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  const int fd = impl_->socket.native_handle();
  for (;;) {
    bool dropped = false;
    const ReadStatus st = receive_one(out, dropped);
    if (st != ReadStatus::kTimeout) return st;  // kOk or kError
    const auto left = remaining(deadline);
    if (dropped) {
      if (std::chrono::steady_clock::now() >= deadline) return ReadStatus::kTimeout;
      continue;  // dropped one; look for the next at once
    }
    if (left.count() == 0) return ReadStatus::kTimeout;
    const WaitResult w = wait_fd(fd, left);
    if (w == WaitResult::kTimeout) return ReadStatus::kTimeout;
    if (w != WaitResult::kReady) {
      ++stats_.errors;
      return ReadStatus::kError;
    }
  }
}

// One non-blocking receive. kTimeout: nothing queued, or (with `dropped` set) a datagram
// was dropped (wrong sender or oversize).
ReadStatus UdpSource::receive_one(SourceRecord& out, bool& dropped) {
  udp::endpoint from;
  boost::system::error_code ec;
  const std::size_t n = impl_->socket.receive_from(asio::buffer(buffer_), from, 0, ec);
  const TimeNs now = realtime_now();  // right after the receive
  if (ec == asio::error::would_block || ec == asio::error::try_again) return ReadStatus::kTimeout;
  if (ec == asio::error::interrupted) return ReadStatus::kTimeout;
  if (ec) {
    ++stats_.errors;
    io_logger().error("{}: receive failed: {}", name_, ec.message());
    return ReadStatus::kError;
  }
  dropped = true;
  const std::uint32_t src = from.address().to_v4().to_uint();
  if (options_.accept_src_ip && *options_.accept_src_ip != src) {
    ++stats_.filtered;
    return ReadStatus::kTimeout;
  }
  if (n > options_.max_datagram_bytes) {
    ++stats_.oversize;
    return ReadStatus::kTimeout;
  }
  dropped = false;
  out = SourceRecord{};
  out.kind = SourceRecord::Kind::kDatagram;
  out.receive_time = now;
  out.src_ip = src;
  out.src_port = from.port();
  out.dst_ip = local_ip_;
  out.dst_port = local_port_;
  out.data = ByteSpan(buffer_.data(), n);
  ++stats_.records;
  stats_.bytes += n;
  return ReadStatus::kOk;
}

}  // namespace lins::io
