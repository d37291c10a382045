// UdpSource: live UDP datagrams from one bound socket (Boost.Asio), e.g. the lidar's data
// or position port. Waits with poll() on the socket (no spinning); stamps each datagram
// with CLOCK_REALTIME right after it is received.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lins/io/source.hpp"

namespace lins::io {

struct UdpSourceOptions {
  std::string bind_address = "0.0.0.0";           ///< local address to bind (IPv4 dotted quad)
  std::uint16_t port = 0;                         ///< local port; 0 = any free port (tests)
  std::optional<std::uint32_t> accept_src_ip;     ///< only this sender (host order); nullopt = any
  std::uint32_t receive_buffer_bytes = 4U << 20;  ///< SO_RCVBUF request; the granted size is logged
  std::size_t max_datagram_bytes = 1500;  ///< larger datagrams are counted (oversize) and dropped
};

/// Parses a dotted-quad IPv4 address into host order; nullopt when it is not one.
[[nodiscard]] std::optional<std::uint32_t> parse_ipv4(const std::string& text);
/// Formats a host-order IPv4 address as a dotted quad.
[[nodiscard]] std::string format_ipv4(std::uint32_t ip);

class UdpSource final : public Source {
 public:
  /// Binds the socket; throws std::runtime_error naming the address and port on failure.
  explicit UdpSource(const UdpSourceOptions& options);
  ~UdpSource() override;
  UdpSource(const UdpSource&) = delete;
  UdpSource& operator=(const UdpSource&) = delete;

  /// Waits at most `timeout` for an accepted datagram. Datagrams from other senders and
  /// oversize datagrams are counted and dropped without ending the wait.
  ReadStatus read(SourceRecord& out, std::chrono::milliseconds timeout) override;
  [[nodiscard]] std::string_view name() const override { return name_; }
  [[nodiscard]] const SourceStats& stats() const override { return stats_; }

  [[nodiscard]] std::uint16_t local_port() const noexcept { return local_port_; }
  /// SO_RCVBUF as reported by the kernel after the request (Linux reports twice the request).
  [[nodiscard]] std::uint32_t granted_receive_buffer() const noexcept { return granted_rcvbuf_; }

 private:
  struct Impl;  // Boost.Asio objects, kept out of this header
  ReadStatus receive_one(SourceRecord& out, bool& dropped);

  std::unique_ptr<Impl> impl_;
  UdpSourceOptions options_;
  std::string name_;
  std::uint16_t local_port_ = 0;
  std::uint32_t local_ip_ = 0;
  std::uint32_t granted_rcvbuf_ = 0;
  std::vector<std::uint8_t> buffer_;
  SourceStats stats_;
};

}  // namespace lins::io
