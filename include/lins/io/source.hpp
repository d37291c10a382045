// The one input interface shared by live UDP, serial, pcap replay and serial-log replay
// (STYLE.md practice 4). A source hands out one record per read(); the bytes stay valid
// until the next read() on the same source.
#pragma once

#include <chrono>
#include <cstdint>
#include <string_view>

#include "lins/common/bytes.hpp"
#include "lins/common/time.hpp"

namespace lins::io {

/// One datagram (UDP, pcap) or one chunk of serial bytes (serial port, .mtb, .xlog).
struct SourceRecord {
  enum class Kind : std::uint8_t { kDatagram, kSerialBytes } kind = Kind::kDatagram;
  TimeNs receive_time = 0;   ///< run clock, ns; 0 when the source has no receive times (.mtb)
  std::uint32_t src_ip = 0;  ///< host order; 0 for serial bytes
  std::uint16_t src_port = 0;
  std::uint32_t dst_ip = 0;  ///< host order; 0 for serial bytes
  std::uint16_t dst_port = 0;
  ByteSpan data;  ///< valid until the next read()
};

enum class ReadStatus : std::uint8_t {
  kOk,           ///< `out` holds a record
  kTimeout,      ///< nothing arrived within the timeout (live sources, or a serial device away)
  kEndOfStream,  ///< a file source is exhausted (a cut-off last record is a warning, not an error)
  kError,        ///< an unrecoverable read error (counted in SourceStats::errors)
};

/// Counters every source keeps (STYLE.md practice 3).
struct SourceStats {
  std::uint64_t records = 0;   ///< records delivered with kOk
  std::uint64_t bytes = 0;     ///< payload bytes delivered
  std::uint64_t filtered = 0;  ///< ignored: wrong port/address, non-UDP, unrelated traffic
  std::uint64_t truncated =
      0;  ///< records shorter than they claim (caplen < UDP length, cut-off tail)
  std::uint64_t fragments = 0;    ///< IPv4 fragments (not reassembled, skipped)
  std::uint64_t malformed = 0;    ///< inconsistent headers (bad IHL, UDP length < 8, ...)
  std::uint64_t oversize = 0;     ///< datagrams larger than the receive buffer allows
  std::uint64_t errors = 0;       ///< read errors
  std::uint64_t disconnects = 0;  ///< serial device disappeared
  std::uint64_t reconnects = 0;   ///< serial device reopened after a disconnect
};

class Source {
 public:
  virtual ~Source() = default;
  /// Waits at most `timeout` for the next record (file sources never wait).
  virtual ReadStatus read(SourceRecord& out, std::chrono::milliseconds timeout) = 0;
  [[nodiscard]] virtual std::string_view name() const = 0;
  [[nodiscard]] virtual const SourceStats& stats() const = 0;
};

[[nodiscard]] constexpr std::string_view to_string(ReadStatus s) noexcept {
  switch (s) {
    case ReadStatus::kOk:
      return "ok";
    case ReadStatus::kTimeout:
      return "timeout";
    case ReadStatus::kEndOfStream:
      return "end-of-stream";
    case ReadStatus::kError:
      return "error";
  }
  return "unknown";
}

}  // namespace lins::io
