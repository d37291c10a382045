// Loading real Velodyne captures for the golden tests (test-only, allocation is fine here).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "lins/common/lidar_types.hpp"

namespace lins::test {

struct CaptureFile {
  std::vector<std::vector<std::uint8_t>> data;      ///< 1206-byte payloads, port 2368, in order
  std::vector<std::vector<std::uint8_t>> position;  ///< 512-byte payloads, port 8308
  std::vector<std::int64_t> data_record_us;         ///< pcap record stamps (empty for raw dumps)
};

/// A `.pcap` through libpcap, or a raw dump of back-to-back 1206-byte packets (`.bin`).
CaptureFile load_velodyne_capture(const std::filesystem::path& file);

/// FNV-1a 64 over a byte sequence, continued from `h`.
constexpr std::uint64_t kFnvOffset = 1469598103934665603ULL;
std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t n);

/// Digest of decoded points: x, y, z quantized to 1 mm, intensity, ring, flags, time_ns.
std::uint64_t digest_points(std::uint64_t h, const PacketPoints& points);

}  // namespace lins::test
