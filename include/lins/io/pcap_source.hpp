// PcapSource: replays UDP datagrams from a pcap file (libpcap offline reader).
// Link types: Ethernet (with 802.1Q / QinQ tags), Linux cooked SLL and SLL2, raw IPv4.
// Only IPv4/UDP datagrams that pass the filter are delivered; everything else is counted.
// This is the only io piece that links libpcap (STYLE.md practice 4).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lins/io/source.hpp"

struct pcap;  // libpcap's pcap_t, kept out of this header

namespace lins::io {

struct PcapFilter {
  std::vector<std::uint16_t> dst_ports;  ///< accepted UDP destination ports; empty = any
  std::optional<std::uint32_t> src_ip;   ///< accepted IPv4 source (host order); nullopt = any
};

class PcapSource final : public Source {
 public:
  /// Opens `path` once (pcap, microsecond or nanosecond, either byte order; a FIFO or pipe
  /// works: nothing seeks). Throws
  /// std::runtime_error naming the file when it cannot be opened, is not a pcap, or
  /// has an unsupported link type.
  explicit PcapSource(std::filesystem::path path, PcapFilter filter = {});
  ~PcapSource() override;
  PcapSource(const PcapSource&) = delete;
  PcapSource& operator=(const PcapSource&) = delete;

  /// Never waits: returns the next accepted datagram, kEndOfStream at the end of the
  /// file (also after a cut-off last record, which is logged as a warning naming the
  /// byte offset), or kError once for a corrupt record header (then kEndOfStream).
  ReadStatus read(SourceRecord& out, std::chrono::milliseconds timeout) override;
  [[nodiscard]] std::string_view name() const override { return name_; }
  [[nodiscard]] const SourceStats& stats() const override { return stats_; }

  [[nodiscard]] int link_type() const noexcept { return link_type_; }
  /// Byte offset of a cut-off last record, when the file ended inside one.
  [[nodiscard]] std::optional<std::uint64_t> truncated_tail_offset() const noexcept {
    return truncated_tail_offset_;
  }

 private:
  enum class Frame : std::uint8_t { kAccepted, kSkipped };
  Frame parse_frame(ByteSpan frame, SourceRecord& out);
  ReadStatus handle_read_failure(int rc, long offset);

  std::filesystem::path path_;
  std::string name_;
  PcapFilter filter_;
  ::pcap* handle_ = nullptr;
  int link_type_ = 0;
  bool done_ = false;
  std::uint64_t next_offset_ = 24;  ///< after the file header; advanced per record read
  std::optional<std::uint64_t> truncated_tail_offset_;
  SourceStats stats_;
};

}  // namespace lins::io
