#include "tests/velodyne/udp_capture.hpp"

#include <pcap/pcap.h>

#include <memory>
#include <stdexcept>

#include "lins/common/bytes.hpp"
#include "tests/support/shared_data.hpp"

namespace lins::test {
namespace {

constexpr std::size_t kEthHeader = 14;
constexpr std::uint16_t kEtherVlan = 0x8100;
constexpr std::uint16_t kEtherIpv4 = 0x0800;
constexpr std::uint8_t kIpProtoUdp = 17;

/// UDP datagram inside one Ethernet frame, or false when the frame is not IPv4/UDP.
bool parse_frame(ByteSpan frame, std::uint16_t& dst_port, ByteSpan& payload) {
  std::size_t at = 12;
  if (frame.size() < kEthHeader) return false;
  std::uint16_t ether = load_be<std::uint16_t>(frame, at);
  at += 2;
  while (ether == kEtherVlan && frame.size() >= at + 4) {
    ether = load_be<std::uint16_t>(frame, at + 2);
    at += 4;
  }
  if (ether != kEtherIpv4 || frame.size() < at + 20) return false;
  const std::size_t ihl = static_cast<std::size_t>(frame[at] & 0x0FU) * 4;
  if (frame[at + 9] != kIpProtoUdp || ihl < 20 || frame.size() < at + ihl + 8) return false;
  const std::size_t udp = at + ihl;
  dst_port = load_be<std::uint16_t>(frame, udp + 2);
  const std::size_t udp_len = load_be<std::uint16_t>(frame, udp + 4);
  if (udp_len < 8 || frame.size() < udp + udp_len) return false;
  payload = frame.subspan(udp + 8, udp_len - 8);
  return true;
}

}  // namespace

std::vector<UdpDatagram> read_udp_datagrams(const std::filesystem::path& pcap,
                                            std::uint16_t dst_port) {
  char err[PCAP_ERRBUF_SIZE] = {};
  std::unique_ptr<pcap_t, decltype(&pcap_close)> handle(pcap_open_offline(pcap.c_str(), err),
                                                        &pcap_close);
  if (!handle) throw std::runtime_error("cannot open " + pcap.string() + ": " + err);
  if (pcap_datalink(handle.get()) != DLT_EN10MB) {
    throw std::runtime_error(pcap.string() + ": not an Ethernet capture");
  }
  std::vector<UdpDatagram> out;
  pcap_pkthdr* header = nullptr;
  const u_char* data = nullptr;
  while (pcap_next_ex(handle.get(), &header, &data) == 1) {
    std::uint16_t port = 0;
    ByteSpan payload;
    if (!parse_frame(ByteSpan(data, header->caplen), port, payload)) continue;
    if (dst_port != 0 && port != dst_port) continue;
    out.push_back({static_cast<std::int64_t>(header->ts.tv_sec) * 1'000'000 + header->ts.tv_usec,
                   port, std::vector<std::uint8_t>(payload.begin(), payload.end())});
  }
  return out;
}

std::vector<std::vector<std::uint8_t>> read_fixed_chunks(const std::filesystem::path& file,
                                                         std::size_t chunk) {
  const std::string bytes = read_file(file);
  std::vector<std::vector<std::uint8_t>> out;
  for (std::size_t at = 0; at + chunk <= bytes.size(); at += chunk) {
    out.emplace_back(bytes.begin() + static_cast<std::ptrdiff_t>(at),
                     bytes.begin() + static_cast<std::ptrdiff_t>(at + chunk));
  }
  return out;
}

}  // namespace lins::test
