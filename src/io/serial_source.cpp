#include "lins/io/serial_source.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "asio_includes.hpp"
#include "lins/io/clock.hpp"
#include "lins/io/log.hpp"
#include "wait_readable.hpp"

namespace lins::io {

namespace asio = boost::asio;
using Clock = std::chrono::steady_clock;

struct SerialSource::Impl {
  asio::io_context io;
  asio::serial_port port{io};
};

SerialSource::SerialSource(SerialSourceOptions options)
    : impl_(std::make_unique<Impl>()),
      options_(std::move(options)),
      name_("serial:" + options_.device),
      buffer_(std::max<std::size_t>(options_.chunk_bytes, 1)) {
  std::string why;
  if (try_open(&why)) return;
  if (options_.require_at_start) throw std::runtime_error("serial " + options_.device + ": " + why);
  io_logger().warn("{}: not available yet ({}); retrying every {} ms", name_, why,
                   options_.reopen_interval.count());
  next_open_attempt_ = Clock::now() + options_.reopen_interval;
}

SerialSource::~SerialSource() = default;

bool SerialSource::is_open() const noexcept {
  return impl_->port.is_open();
}

bool SerialSource::try_open(std::string* why) {
  boost::system::error_code ec;
  auto& port = impl_->port;
  port.open(options_.device, ec);
  if (!ec) port.set_option(asio::serial_port_base::baud_rate(options_.baud), ec);
  if (!ec) port.set_option(asio::serial_port_base::character_size(8), ec);
  if (!ec)
    port.set_option(asio::serial_port_base::parity(asio::serial_port_base::parity::none), ec);
  if (!ec)
    port.set_option(asio::serial_port_base::stop_bits(asio::serial_port_base::stop_bits::one), ec);
  if (!ec) {
    port.set_option(
        asio::serial_port_base::flow_control(asio::serial_port_base::flow_control::none), ec);
  }
  const int fd = port.is_open() ? port.native_handle() : -1;
  if (!ec && ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK) != 0) {
    ec.assign(errno, boost::system::system_category());
  }
  if (ec) {
    boost::system::error_code ignored;
    port.close(ignored);
    if (why != nullptr)
      *why = "cannot open at " + std::to_string(options_.baud) + " baud: " + ec.message();
    return false;
  }
  if (ever_opened_) {
    ++stats_.reconnects;
    io_logger().info("{}: device back, reopened ({} reconnects)", name_, stats_.reconnects);
  } else {
    io_logger().info("{}: opened at {} baud 8N1", name_, options_.baud);
  }
  ever_opened_ = true;
  return true;
}

void SerialSource::close_after_failure(const std::string& why) {
  boost::system::error_code ignored;
  impl_->port.close(ignored);
  ++stats_.disconnects;
  io_logger().warn("{}: device lost ({}); retrying every {} ms", name_, why,
                   options_.reopen_interval.count());
  next_open_attempt_ = Clock::now() + options_.reopen_interval;
}

// Port closed: retry opening at the reopen interval until the deadline (sleeping between).
ReadStatus SerialSource::wait_for_device(Clock::time_point deadline) {
  for (;;) {
    const auto now = Clock::now();
    if (now >= next_open_attempt_) {
      if (try_open(nullptr)) return ReadStatus::kOk;
      next_open_attempt_ = now + options_.reopen_interval;
    }
    if (now >= deadline) return ReadStatus::kTimeout;
    std::this_thread::sleep_until(std::min(deadline, next_open_attempt_));
  }
}

ReadStatus SerialSource::read(SourceRecord& out, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  bool hung_up = false;
  for (;;) {
    if (!is_open() && wait_for_device(deadline) != ReadStatus::kOk) return ReadStatus::kTimeout;
    const int fd = impl_->port.native_handle();
    const ssize_t n = ::read(fd, buffer_.data(), buffer_.size());
    const TimeNs now = realtime_now();  // right after the read
    if (n > 0) {
      out = SourceRecord{};
      out.kind = SourceRecord::Kind::kSerialBytes;
      out.receive_time = now;
      out.data = ByteSpan(buffer_.data(), static_cast<std::size_t>(n));
      ++stats_.records;
      stats_.bytes += static_cast<std::uint64_t>(n);
      return ReadStatus::kOk;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) {
      close_after_failure(std::strerror(errno));  // EIO / ENXIO: unplugged
      continue;
    }
    if (n == 0 || hung_up) {
      close_after_failure("hang-up");
      hung_up = false;
      continue;
    }
    const auto left = remaining(deadline);
    if (left.count() == 0) return ReadStatus::kTimeout;
    const WaitResult w = wait_fd(fd, left);
    if (w == WaitResult::kTimeout) return ReadStatus::kTimeout;
    // kHangup / kError: the next read reports the cause; if it has none, close anyway.
    hung_up = w != WaitResult::kReady;
  }
}

bool SerialSource::write(ByteSpan bytes, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  std::size_t done = 0;
  while (done < bytes.size()) {
    if (!is_open()) return false;
    const int fd = impl_->port.native_handle();
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) {
      close_after_failure(std::string("write: ") + std::strerror(errno));
      return false;
    }
    const auto left = remaining(deadline);
    if (left.count() == 0 || wait_fd(fd, left, true) != WaitResult::kReady) {
      ++stats_.errors;
      return false;
    }
  }
  return true;
}

}  // namespace lins::io
