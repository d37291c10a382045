#include "lins/io/pcap_source.hpp"

#include <pcap/pcap.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <stdexcept>
#include <string_view>

#include "lins/io/log.hpp"
#include "udp_frame.hpp"

namespace lins::io {
namespace {

// DLT values as libpcap reports them (it maps LINKTYPE_* on disk to DLT_* in memory).
constexpr int kDltLinuxSll2 = 276;
constexpr int kDltRawOpenBsd = 14;
constexpr int kLinktypeRaw = 101;
constexpr int kDltIpv4 = 228;
constexpr std::uint64_t kRecordHeaderBytes = 16;  // pcap record header (ts, incl_len, orig_len)

std::optional<LinkLayer> link_layer_of(int dlt) {
  switch (dlt) {
    case DLT_EN10MB:
      return LinkLayer::kEthernet;
    case DLT_LINUX_SLL:
      return LinkLayer::kLinuxSll;
    case kDltLinuxSll2:
      return LinkLayer::kLinuxSll2;
    case DLT_RAW:
    case kDltRawOpenBsd:
    case kLinktypeRaw:
    case kDltIpv4:
      return LinkLayer::kRawIpv4;
    default:
      return std::nullopt;
  }
}

std::runtime_error open_error(const std::filesystem::path& path, std::string_view what) {
  return std::runtime_error("pcap " + path.string() + ": " + std::string(what));
}

}  // namespace

PcapSource::PcapSource(std::filesystem::path path, PcapFilter filter)
    : path_(std::move(path)), name_("pcap:" + path_.string()), filter_(std::move(filter)) {
  std::array<char, PCAP_ERRBUF_SIZE> err{};
  handle_ = pcap_open_offline_with_tstamp_precision(path_.c_str(), PCAP_TSTAMP_PRECISION_NANO,
                                                    err.data());
  if (handle_ == nullptr) throw open_error(path_, err.data());
  link_type_ = pcap_datalink(handle_);
  if (!link_layer_of(link_type_)) {
    const char* dlt_name = pcap_datalink_val_to_name(link_type_);
    pcap_close(handle_);
    handle_ = nullptr;
    throw open_error(path_, "unsupported link type " + std::to_string(link_type_) + " (" +
                                (dlt_name != nullptr ? dlt_name : "unknown") +
                                "); supported: Ethernet, Linux SLL, Linux SLL2, raw IPv4");
  }
}

PcapSource::~PcapSource() {
  if (handle_ != nullptr) pcap_close(handle_);
}

ReadStatus PcapSource::read(SourceRecord& out, std::chrono::milliseconds /*timeout*/) {
  if (done_) return ReadStatus::kEndOfStream;
  for (;;) {
    // A FIFO or pipe cannot tell its position: count the bytes of the records read instead.
    const long told = std::ftell(pcap_file(handle_));
    const long offset = told >= 0 ? told : static_cast<long>(next_offset_);
    pcap_pkthdr* header = nullptr;
    const u_char* bytes = nullptr;
    const int rc = pcap_next_ex(handle_, &header, &bytes);
    if (rc != 1) return handle_read_failure(rc, offset);
    next_offset_ = static_cast<std::uint64_t>(offset) + kRecordHeaderBytes + header->caplen;
    // Never read past the captured length.
    const ByteSpan frame(bytes, header->caplen);
    out.receive_time = static_cast<TimeNs>(header->ts.tv_sec) * kNsPerSec +
                       static_cast<TimeNs>(header->ts.tv_usec);  // ns (nano precision)
    if (parse_frame(frame, out) == Frame::kAccepted) {
      ++stats_.records;
      stats_.bytes += out.data.size();
      return ReadStatus::kOk;
    }
  }
}

ReadStatus PcapSource::handle_read_failure(int rc, long offset) {
  done_ = true;
  if (rc == PCAP_ERROR_BREAK) return ReadStatus::kEndOfStream;  // clean end of file
  const std::string_view why = pcap_geterr(handle_);
  if (why.find("truncated") != std::string_view::npos) {
    // The capture stopped mid-write: everything before this offset was delivered.
    truncated_tail_offset_ = static_cast<std::uint64_t>(offset);
    ++stats_.truncated;
    io_logger().warn("pcap {}: last record cut off at byte offset {} ({}); {} records used",
                     path_.string(), offset, why, stats_.records);
    return ReadStatus::kEndOfStream;
  }
  ++stats_.errors;
  io_logger().error("pcap {}: corrupt record at byte offset {}: {}", path_.string(), offset, why);
  return ReadStatus::kError;
}

PcapSource::Frame PcapSource::parse_frame(ByteSpan frame, SourceRecord& out) {
  UdpDatagram dgram;
  switch (parse_udp_frame(*link_layer_of(link_type_), frame, dgram)) {
    case FrameResult::kUdp:
      break;
    case FrameResult::kUnrelated:
      ++stats_.filtered;
      return Frame::kSkipped;
    case FrameResult::kFragment:
      ++stats_.fragments;
      return Frame::kSkipped;
    case FrameResult::kTruncated:
      ++stats_.truncated;
      return Frame::kSkipped;
    case FrameResult::kMalformed:
      ++stats_.malformed;
      return Frame::kSkipped;
  }
  const bool port_ok =
      filter_.dst_ports.empty() || std::find(filter_.dst_ports.begin(), filter_.dst_ports.end(),
                                             dgram.dst_port) != filter_.dst_ports.end();
  const bool src_ok = !filter_.src_ip || *filter_.src_ip == dgram.src_ip;
  if (!port_ok || !src_ok) {
    ++stats_.filtered;
    return Frame::kSkipped;
  }
  out.kind = SourceRecord::Kind::kDatagram;
  out.src_ip = dgram.src_ip;
  out.src_port = dgram.src_port;
  out.dst_ip = dgram.dst_ip;
  out.dst_port = dgram.dst_port;
  out.data = dgram.payload;
  return Frame::kAccepted;
}

}  // namespace lins::io
