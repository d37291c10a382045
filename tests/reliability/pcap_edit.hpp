// Rewriting pcap captures for fault injection the simulator does not offer: duplicated,
// reordered and burst-lost packets, receive-clock jumps, shifted sensor clocks, cut-off tails.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "lins/common/time.hpp"

namespace lins::reliability {

struct UdpRecord {
  TimeNs t = 0;  ///< pcap record stamp (receive clock)
  std::uint32_t src_ip = 0;
  std::uint16_t src_port = 0;
  std::uint32_t dst_ip = 0;
  std::uint16_t dst_port = 0;
  std::vector<std::uint8_t> data;
  [[nodiscard]] bool is_vlp16_data() const noexcept { return data.size() == 1206; }
};

/// Every UDP record of `path` (no filter), in file order, read with lins::io::PcapSource.
std::vector<UdpRecord> read_pcap(const std::filesystem::path& path);
/// Writes `records` with lins::io::PcapWriter (Ethernet/IPv4/UDP, microsecond stamps).
void write_pcap(const std::filesystem::path& path, const std::vector<UdpRecord>& records);

/// Adds `delta_us` (mod one hour) to the microseconds-past-the-hour stamp of a VLP-16
/// data (offset 1200) or position (offset 198) packet.
void shift_vlp16_stamp(UdpRecord& r, std::int64_t delta_us);
/// Overwrites the microseconds-past-the-hour stamp of a VLP-16 data packet (e.g. 0xFFFFFFFF).
void set_vlp16_stamp(UdpRecord& r, std::uint32_t raw);

}  // namespace lins::reliability
