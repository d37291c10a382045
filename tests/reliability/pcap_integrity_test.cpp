// Capture integrity (issue 17): a corrupt record in the middle of a pcap (incl_len 0xFFFFFFFF)
// ends the replay with an error naming the file and the byte offset and a non-zero exit, never
// a silent half replay; and each input is opened once, so a pcap and an IMU log read through
// FIFOs replay exactly like the files.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "tests/reliability/fixtures.hpp"
#include "tests/reliability/mtb_edit.hpp"

namespace lins::reliability {
namespace {

/// Byte offsets of the record headers of a (little-endian, microsecond) pcap file.
std::vector<std::uint64_t> record_offsets(const std::vector<std::uint8_t>& b) {
  std::vector<std::uint64_t> at;
  std::uint64_t p = 24;
  while (p + 16 <= b.size()) {
    at.push_back(p);
    const std::uint64_t incl = b[p + 8] | (b[p + 9] << 8) | (b[p + 10] << 16) |
                               (static_cast<std::uint64_t>(b[p + 11]) << 24);
    p += 16 + incl;
  }
  return at;
}

TEST(ReliabilityPcap, CorruptRecordMidCaptureFailsTheReplay) {
  require_clean_baseline();
  auto bytes = read_bytes(city_drive().pcap());
  const auto offsets = record_offsets(bytes);
  ASSERT_GT(offsets.size(), 100U);
  const std::uint64_t bad = offsets[offsets.size() / 2];
  for (int i = 8; i < 12; ++i) bytes[bad + i] = 0xFF;  // incl_len = 0xFFFFFFFF
  const fs::path dir = fresh_dir("CorruptRecordMid");
  const fs::path pcap = dir / "corrupt.pcap";
  write_bytes(pcap, bytes);
  const Replay r = replay(city_drive().config(), pcap, city_drive().mtb(), dir / "out");
  EXPECT_EQ(r.result.exit_code, 1) << r.result.output;
  EXPECT_NE(r.result.output.find(pcap.string()), std::string::npos) << r.result.output;
  EXPECT_NE(r.result.output.find("offset " + std::to_string(bad)), std::string::npos)
      << r.result.output;
  for (const char* f : {"odometry.tum", "mapped.tum", "poses.tum", "map.pcd", "stats.json"}) {
    EXPECT_FALSE(fs::exists(dir / "out" / f)) << f << " written from half a capture";
  }
}

TEST(ReliabilityPcap, InputsThroughFifosReplayLikeFiles) {
  require_clean_baseline();
  const fs::path dir = fresh_dir("InputsThroughFifos");
  const fs::path lidar = dir / "lidar.fifo";
  const fs::path imu = dir / "imu.fifo";
  ASSERT_EQ(::mkfifo(lidar.c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo(imu.c_str(), 0600), 0);
  const fs::path out = dir / "out";
  const CommandResult r =
      run_command("cat " + quote(city_drive().pcap().string()) + " > " + quote(lidar.string()) +
                  " & cat " + quote(city_drive().mtb().string()) + " > " + quote(imu.string()) +
                  " & timeout 120 " + LINSD_EXE + " replay --deterministic --no-progress -c " +
                  quote(city_drive().config().string()) + " --lidar " + quote(lidar.string()) +
                  " --imu " + quote(imu.string()) + " --out " + quote(out.string()) +
                  "; rc=$?; kill %1 %2 2>/dev/null;" + " exit $rc");
  ASSERT_EQ(r.exit_code, 0) << r.output;  // 124: timed out (an input opened twice blocks)
  for (const char* f : {"odometry.tum", "mapped.tum", "poses.tum", "map.pcd"}) {
    EXPECT_EQ(read_bytes(out / f), read_bytes(city_clean().dir / f)) << f;
  }
}

}  // namespace
}  // namespace lins::reliability
