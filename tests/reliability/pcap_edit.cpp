#include "tests/reliability/pcap_edit.hpp"

#include <chrono>
#include <stdexcept>

#include "drivers/velodyne/vlp16_packet_layout.hpp"
#include "lins/common/bytes.hpp"
#include "lins/io/pcap_source.hpp"
#include "lins/io/pcap_writer.hpp"

namespace lins::reliability {

std::vector<UdpRecord> read_pcap(const std::filesystem::path& path) {
  io::PcapSource src(path);
  std::vector<UdpRecord> out;
  io::SourceRecord r;
  while (src.read(r, std::chrono::milliseconds(0)) == io::ReadStatus::kOk) {
    out.push_back(UdpRecord{r.receive_time, r.src_ip, r.src_port, r.dst_ip, r.dst_port,
                            std::vector<std::uint8_t>(r.data.begin(), r.data.end())});
  }
  return out;
}

void write_pcap(const std::filesystem::path& path, const std::vector<UdpRecord>& records) {
  io::PcapWriter w(path);
  for (const auto& r : records) {
    if (!w.write_udp(r.t, r.src_ip, r.src_port, r.dst_ip, r.dst_port, ByteSpan(r.data))) {
      throw std::runtime_error("cannot write a record to " + path.string());
    }
  }
  w.flush();
}

void shift_vlp16_stamp(UdpRecord& r, std::int64_t delta_us) {
  namespace L = vlp16_layout;
  std::size_t offset = 0;
  if (r.data.size() == L::kDataPacketSize) {
    offset = L::kTimestampOffset;
  } else if (r.data.size() == L::kPositionPacketSize) {
    offset = L::kPositionTimestampOffset;
  } else {
    return;
  }
  const auto hour = static_cast<std::int64_t>(L::kMicrosPerHour);
  const auto us = static_cast<std::int64_t>(load_le<std::uint32_t>(ByteSpan(r.data), offset));
  const auto shifted = static_cast<std::uint32_t>(((us + delta_us) % hour + hour) % hour);
  for (std::size_t i = 0; i < 4; ++i) {
    r.data[offset + i] = static_cast<std::uint8_t>((shifted >> (8 * i)) & 0xFFU);
  }
}

void set_vlp16_stamp(UdpRecord& r, std::uint32_t raw) {
  if (r.data.size() != vlp16_layout::kDataPacketSize) return;
  for (std::size_t i = 0; i < 4; ++i) {
    r.data[vlp16_layout::kTimestampOffset + i] =
        static_cast<std::uint8_t>((raw >> (8 * i)) & 0xFFU);
  }
}

}  // namespace lins::reliability
