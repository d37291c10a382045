// SerialSource: a live serial port (Boost.Asio serial_port, 8N1, no flow control), e.g. the
// Xsens MTi. Each read() returns the bytes available (one chunk) stamped with
// CLOCK_REALTIME right after the read. When the device disappears (USB unplugged: read
// error, hang-up, ENOENT) the port is closed, a disconnect is counted and opening is retried
// every `reopen_interval`; meanwhile read() returns kTimeout. Waits use poll(), no spinning.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lins/io/source.hpp"

namespace lins::io {

struct SerialSourceOptions {
  std::string device = "/dev/ttyUSB0";
  std::uint32_t baud = 115200;
  std::chrono::milliseconds reopen_interval{500};
  std::size_t chunk_bytes = 4096;  ///< largest chunk one read() returns
  bool require_at_start = true;    ///< throw from the constructor when the device cannot be opened
};

class SerialSource final : public Source {
 public:
  /// Opens the device (throws std::runtime_error naming it when `require_at_start` and it
  /// cannot be opened or configured; otherwise keeps retrying from read()).
  explicit SerialSource(SerialSourceOptions options);
  ~SerialSource() override;
  SerialSource(const SerialSource&) = delete;
  SerialSource& operator=(const SerialSource&) = delete;

  ReadStatus read(SourceRecord& out, std::chrono::milliseconds timeout) override;
  [[nodiscard]] std::string_view name() const override { return name_; }
  [[nodiscard]] const SourceStats& stats() const override { return stats_; }

  /// Sends bytes (configuration commands); waits at most `timeout` for the port to accept
  /// them. Returns false when the port is closed or the write fails.
  bool write(ByteSpan bytes, std::chrono::milliseconds timeout = std::chrono::milliseconds(1000));
  [[nodiscard]] bool is_open() const noexcept;

 private:
  struct Impl;  // Boost.Asio objects, kept out of this header
  bool try_open(std::string* why);
  void close_after_failure(const std::string& why);
  ReadStatus wait_for_device(std::chrono::steady_clock::time_point deadline);

  std::unique_ptr<Impl> impl_;
  SerialSourceOptions options_;
  std::string name_;
  std::vector<std::uint8_t> buffer_;
  std::chrono::steady_clock::time_point next_open_attempt_{};
  bool ever_opened_ = false;
  SourceStats stats_;
};

}  // namespace lins::io
