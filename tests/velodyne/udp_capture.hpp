// Test-only capture readers: UDP payloads from an Ethernet pcap (libpcap), or fixed-size chunks
// of a raw packet dump. Deliberately tiny; the daemon's reader is lins::io::PcapSource.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace lins::test {

struct UdpDatagram {
  std::int64_t record_time_us = 0;  ///< pcap record stamp
  std::uint16_t dst_port = 0;
  std::vector<std::uint8_t> payload;
};

/// All IPv4/UDP datagrams (optionally one destination port) of an Ethernet/VLAN pcap.
/// Throws std::runtime_error naming the file when it cannot be opened.
std::vector<UdpDatagram> read_udp_datagrams(const std::filesystem::path& pcap,
                                            std::uint16_t dst_port = 0);

/// A raw dump cut into consecutive `chunk`-byte packets (a trailing partial chunk is dropped).
std::vector<std::vector<std::uint8_t>> read_fixed_chunks(const std::filesystem::path& file,
                                                         std::size_t chunk);

}  // namespace lins::test
