// Where one output stream's bytes go: a UDP socket (unicast or multicast) or a serial device
// (raw 8N1 at the configured baud). Opened at start-up; send() never blocks: a datagram the
// socket cannot take, or a frame the serial line has no room for, is dropped and counted.
//
// A serial write can be partial (the line takes part of a frame). The rest is kept in a fixed
// buffer and goes out first on the next send, so frames on the wire stay whole; while a rest is
// pending, a new frame is dropped (counted), never queued.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "lins/common/bytes.hpp"
#include "lins/pipeline/udp_endpoint.hpp"

namespace lins::pipeline {

struct SinkStats {
  std::uint64_t would_block = 0;  ///< dropped: socket buffer / serial line full (EAGAIN)
  std::uint64_t partial = 0;      ///< serial frames written in two or more parts (not lost)
  std::uint64_t send_errors = 0;  ///< dropped: other errors (EIO of an unplugged adapter, ...)
  int last_errno = 0;
};

/// Largest frame a sink takes (a MAVLink v2 frame, the largest of the pose stream messages).
inline constexpr std::size_t kMaxSinkFrame = 280;

struct UdpSinkOptions {
  int multicast_ttl = 1;
  bool multicast_loop = true;
};

/// The termios speed constant of `baud`; throws std::invalid_argument for a non-standard one.
[[nodiscard]] unsigned serial_speed(std::uint32_t baud);

class StreamSink {
 public:
  /// UDP to `destination` (host:port); throws std::invalid_argument / std::runtime_error.
  [[nodiscard]] static StreamSink udp(const std::string& destination, const UdpSinkOptions& o = {});
  /// Serial `device` at `baud` (raw, 8N1, non-blocking); throws std::runtime_error naming it.
  [[nodiscard]] static StreamSink serial(const std::string& device, std::uint32_t baud);

  StreamSink(StreamSink&& o) noexcept;
  StreamSink& operator=(StreamSink&&) = delete;
  StreamSink(const StreamSink&) = delete;
  StreamSink& operator=(const StreamSink&) = delete;
  ~StreamSink();

  /// One whole message (size <= kMaxSinkFrame); true when handed over completely or in part
  /// (the rest follows first on the next send). Never blocks.
  bool send(ByteSpan frame) noexcept;

  [[nodiscard]] const SinkStats& stats() const noexcept { return stats_; }
  [[nodiscard]] bool is_serial() const noexcept { return serial_; }
  [[nodiscard]] const UdpEndpoint& endpoint() const noexcept { return endpoint_; }
  /// "udp 127.0.0.1:9870" / "serial /dev/ttyS1 @ 57600" for logs.
  [[nodiscard]] const std::string& description() const noexcept { return description_; }

 private:
  StreamSink() = default;
  bool send_udp(ByteSpan frame) noexcept;
  bool send_serial(ByteSpan frame) noexcept;
  /// Writes the pending rest: 0 when nothing is left, else EAGAIN or the device's errno.
  int flush_rest() noexcept;
  void count_error(int err) noexcept;

  int fd_ = -1;
  bool serial_ = false;
  UdpEndpoint endpoint_;
  std::string description_;
  std::array<std::uint8_t, kMaxSinkFrame> rest_{};
  std::size_t rest_begin_ = 0;
  std::size_t rest_end_ = 0;
  SinkStats stats_;
};

}  // namespace lins::pipeline
