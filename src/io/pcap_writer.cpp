#include "lins/io/pcap_writer.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace lins::io {
namespace {

constexpr std::uint32_t kMagicMicro = 0xa1b2c3d4;
constexpr std::uint32_t kMagicNano = 0xa1b23c4d;
constexpr std::size_t kFileHeader = 24;
constexpr std::size_t kRecordHeader = 16;
constexpr std::size_t kEthHeader = 14;
constexpr std::size_t kIpHeader = 20;
constexpr std::size_t kUdpHeader = 8;
constexpr std::size_t kMaxUdpPayload = 65535 - kIpHeader - kUdpHeader;

// Locally administered MACs derived from the IPv4 address (02:00:a.b.c.d).
void store_mac(MutableByteSpan buf, std::size_t offset, std::uint32_t ip) {
  buf[offset] = 0x02;
  buf[offset + 1] = 0x00;
  store_be<std::uint32_t>(buf, offset + 2, ip);
}

}  // namespace

std::uint16_t ipv4_header_checksum(ByteSpan header) noexcept {
  std::uint32_t sum = 0;
  for (std::size_t i = 0; i + 1 < header.size(); i += 2) sum += load_be<std::uint16_t>(header, i);
  if (header.size() % 2 != 0) sum += static_cast<std::uint32_t>(header.back()) << 8U;
  while ((sum >> 16U) != 0) sum = (sum & 0xFFFFU) + (sum >> 16U);
  return static_cast<std::uint16_t>(~sum & 0xFFFFU);
}

template <typename T>
void PcapWriter::store(MutableByteSpan buf, std::size_t offset, T v) const {
  if (options_.big_endian) {
    store_be<T>(buf, offset, v);
  } else {
    store_le<T>(buf, offset, v);
  }
}

PcapWriter::PcapWriter(const std::filesystem::path& path, PcapFileOptions options)
    : options_(options) {
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) {
    throw std::runtime_error("pcap " + path.string() + ": cannot create: " + std::strerror(errno));
  }
  std::array<std::uint8_t, kFileHeader> h{};
  store<std::uint32_t>(h, 0, options_.nanosecond ? kMagicNano : kMagicMicro);
  store<std::uint16_t>(h, 4, 2);  // version 2.4
  store<std::uint16_t>(h, 6, 4);
  store<std::int32_t>(h, 8, 0);    // thiszone
  store<std::uint32_t>(h, 12, 0);  // sigfigs
  store<std::uint32_t>(h, 16, options_.snaplen);
  store<std::uint32_t>(h, 20, options_.link_type);
  if (std::fwrite(h.data(), 1, h.size(), file_) != h.size()) {
    std::fclose(file_);
    file_ = nullptr;
    throw std::runtime_error("pcap " + path.string() + ": cannot write the file header");
  }
}

PcapWriter::~PcapWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void PcapWriter::flush() {
  std::fflush(file_);
}

bool PcapWriter::write_record(TimeNs t, ByteSpan frame, std::uint32_t orig_len) {
  return write_pieces(t, frame, {}, orig_len);
}

bool PcapWriter::write_pieces(TimeNs t, ByteSpan head, ByteSpan tail, std::uint32_t orig_len) {
  const TimeNs unit = options_.nanosecond ? 1 : kNsPerUs;
  TimeNs sec = t / kNsPerSec;
  TimeNs frac = t % kNsPerSec;
  if (frac < 0) {  // floor for times before the epoch
    frac += kNsPerSec;
    --sec;
  }
  const auto len = static_cast<std::uint32_t>(head.size() + tail.size());
  std::array<std::uint8_t, kRecordHeader> h{};
  store<std::uint32_t>(h, 0, static_cast<std::uint32_t>(sec));
  store<std::uint32_t>(h, 4, static_cast<std::uint32_t>(frac / unit));
  store<std::uint32_t>(h, 8, len);
  store<std::uint32_t>(h, 12, orig_len != 0 ? orig_len : len);
  const bool ok = std::fwrite(h.data(), 1, h.size(), file_) == h.size() &&
                  std::fwrite(head.data(), 1, head.size(), file_) == head.size() &&
                  (tail.empty() || std::fwrite(tail.data(), 1, tail.size(), file_) == tail.size());
  if (!ok) {
    ++write_errors_;
    return false;
  }
  ++records_;
  return true;
}

bool PcapWriter::write_udp(TimeNs t, std::uint32_t src_ip, std::uint16_t src_port,
                           std::uint32_t dst_ip, std::uint16_t dst_port, ByteSpan payload) {
  if (options_.link_type != kLinkTypeEthernet || payload.size() > kMaxUdpPayload) {
    ++write_errors_;
    return false;
  }
  constexpr std::size_t kHeaders = kEthHeader + kIpHeader + kUdpHeader;
  std::array<std::uint8_t, kHeaders> h{};
  store_mac(h, 0, dst_ip);
  store_mac(h, 6, src_ip);
  store_be<std::uint16_t>(h, 12, 0x0800);
  const MutableByteSpan ip = MutableByteSpan(h).subspan(kEthHeader, kIpHeader);
  ip[0] = 0x45;  // IPv4, IHL 5
  store_be<std::uint16_t>(ip, 2,
                          static_cast<std::uint16_t>(kIpHeader + kUdpHeader + payload.size()));
  store_be<std::uint16_t>(ip, 4, ip_id_++);
  store_be<std::uint16_t>(ip, 6, 0x4000);  // don't fragment
  ip[8] = 64;                              // TTL
  ip[9] = 17;                              // UDP
  store_be<std::uint32_t>(ip, 12, src_ip);
  store_be<std::uint32_t>(ip, 16, dst_ip);
  store_be<std::uint16_t>(ip, 10, ipv4_header_checksum(ip));
  const MutableByteSpan udp = MutableByteSpan(h).subspan(kEthHeader + kIpHeader);
  store_be<std::uint16_t>(udp, 0, src_port);
  store_be<std::uint16_t>(udp, 2, dst_port);
  store_be<std::uint16_t>(udp, 4, static_cast<std::uint16_t>(kUdpHeader + payload.size()));
  store_be<std::uint16_t>(udp, 6, 0);  // checksum not computed (allowed for IPv4)

  return write_pieces(t, h, payload, 0);
}

}  // namespace lins::io
