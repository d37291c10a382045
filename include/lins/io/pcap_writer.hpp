// PcapWriter: writes a classic pcap file with plain file I/O (no libpcap), so recordings
// and test fixtures can be produced anywhere. write_udp() wraps a payload in
// Ethernet/IPv4/UDP with a valid IPv4 header checksum (UDP checksum 0 = "not computed").
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>

#include "lins/common/bytes.hpp"
#include "lins/common/time.hpp"

namespace lins::io {

/// pcap LINKTYPE_* values this project reads and writes.
inline constexpr std::uint32_t kLinkTypeEthernet = 1;
inline constexpr std::uint32_t kLinkTypeRaw = 101;
inline constexpr std::uint32_t kLinkTypeLinuxSll = 113;
inline constexpr std::uint32_t kLinkTypeLinuxSll2 = 276;

struct PcapFileOptions {
  std::uint32_t link_type = kLinkTypeEthernet;
  bool nanosecond = false;         ///< magic 0xa1b23c4d and ns fractions instead of 0xa1b2c3d4 / us
  bool big_endian = false;         ///< write the headers big-endian (readers must swap)
  std::uint32_t snaplen = 262144;  ///< libpcap's maximum
};

class PcapWriter {
 public:
  /// Creates (truncates) `path` and writes the file header; throws std::runtime_error
  /// naming the file on failure.
  explicit PcapWriter(const std::filesystem::path& path, PcapFileOptions options = {});
  ~PcapWriter();
  PcapWriter(const PcapWriter&) = delete;
  PcapWriter& operator=(const PcapWriter&) = delete;

  /// Writes one Ethernet/IPv4/UDP frame (link type must be Ethernet). Addresses are host
  /// order. Returns false (and counts) when the write fails or the payload is too large.
  bool write_udp(TimeNs t, std::uint32_t src_ip, std::uint16_t src_port, std::uint32_t dst_ip,
                 std::uint16_t dst_port, ByteSpan payload);
  /// Writes one record holding `frame` as is (any link type). `orig_len` 0 = frame size.
  bool write_record(TimeNs t, ByteSpan frame, std::uint32_t orig_len = 0);

  void flush();
  [[nodiscard]] std::uint64_t records() const noexcept { return records_; }
  [[nodiscard]] std::uint64_t write_errors() const noexcept { return write_errors_; }

 private:
  bool write_pieces(TimeNs t, ByteSpan head, ByteSpan tail, std::uint32_t orig_len);
  template <typename T>
  void store(MutableByteSpan buf, std::size_t offset, T v) const;

  std::FILE* file_ = nullptr;
  PcapFileOptions options_;
  std::uint16_t ip_id_ = 0;
  std::uint64_t records_ = 0;
  std::uint64_t write_errors_ = 0;
};

/// The IPv4 header checksum (RFC 791 one's complement) of `header` with its checksum
/// field as given; writing the result into a zeroed field makes the header verify.
[[nodiscard]] std::uint16_t ipv4_header_checksum(ByteSpan header) noexcept;

}  // namespace lins::io
