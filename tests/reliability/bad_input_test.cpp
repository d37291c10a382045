// Bad input: malformed configuration, wrong or broken capture files, an IMU log without
// MTData2, a capture whose last record is cut off. Errors must name the file and the
// problem, exit non-zero and leave no partial output; a cut-off tail is a warning only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <fstream>

#include "drivers/xsens/xbus_writer.hpp"
#include "lins/io/pcap_writer.hpp"
#include "tests/reliability/fixtures.hpp"
#include "tests/reliability/mtb_edit.hpp"

namespace lins::reliability {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

/// No trajectory / map / stats file with content: a failed start leaves nothing to misread.
void expect_no_partial_output(const fs::path& out) {
  for (const char* f : {"odometry.tum", "mapped.tum", "poses.tum", "map.pcd", "stats.json"}) {
    const fs::path p = out / f;
    if (fs::exists(p)) {
      EXPECT_EQ(fs::file_size(p), 0U) << p << " left with content";
    }
  }
}

void expect_config_error(const std::string& yaml, const std::string& key, int line,
                         const std::string& name) {
  const fs::path dir = fresh_dir(name);
  const fs::path cfg = dir / "bad.yaml";
  std::ofstream(cfg) << yaml;
  const Replay r = replay(cfg, city_drive().pcap(), city_drive().mtb(), dir / "out");
  EXPECT_NE(r.result.exit_code, 0);
  const std::string& msg = r.result.output;
  EXPECT_NE(msg.find(cfg.string()), std::string::npos) << msg;
  EXPECT_NE(msg.find(key), std::string::npos) << msg;
  EXPECT_NE(msg.find(cfg.string() + ":" + std::to_string(line)), std::string::npos) << msg;
  expect_no_partial_output(dir / "out");
  const auto check = run_command(std::string(LINSD_EXE) + " --check-config " + quote(cfg.string()));
  EXPECT_NE(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find(key), std::string::npos) << check.output;
  record(name, "exit " + std::to_string(r.result.exit_code) +
                   ", message: " + msg.substr(0, std::min<std::size_t>(msg.find('\n'), 200)));
}

TEST(ReliabilityBadInput, ConfigUnknownKey) {
  expect_config_error("lidar:\n  model: vlp16\n  bogus_key: 3\n", "lidar.bogus_key", 3,
                      "ConfigUnknownKey");
}
TEST(ReliabilityBadInput, ConfigWrongType) {
  expect_config_error("lidar:\n  model: vlp16\n  port: \"abc\"\n", "lidar.port", 3,
                      "ConfigWrongType");
}
TEST(ReliabilityBadInput, ConfigOutOfRange) {
  expect_config_error("lidar:\n  model: vlp16\n  port: 70000\n", "lidar.port", 3,
                      "ConfigOutOfRange");
}

void expect_input_error(const fs::path& pcap, const fs::path& imu, const fs::path& bad,
                        const std::string& problem, const std::string& name) {
  const fs::path out = bad.parent_path() / "out";
  const Replay r = replay(city_drive().config(), pcap, imu, out);
  EXPECT_NE(r.result.exit_code, 0) << r.result.output;
  EXPECT_NE(r.result.output.find(bad.string()), std::string::npos) << r.result.output;
  EXPECT_NE(lower(r.result.output).find(problem), std::string::npos) << r.result.output;
  expect_no_partial_output(out);
  const auto& m = r.result.output;
  record(name, "exit " + std::to_string(r.result.exit_code) +
                   ", message: " + m.substr(0, std::min<std::size_t>(m.size(), 240)));
}

TEST(ReliabilityBadInput, PcapWrongLinkType) {
  const fs::path pcap = fresh_dir("WrongLinkType") / "wifi.pcap";
  {
    io::PcapFileOptions o;
    o.link_type = 105;  // IEEE 802.11
    io::PcapWriter w(pcap, o);
    const std::vector<std::uint8_t> frame(200, 0x42);
    w.write_record(1'700'000'000LL * kNsPerSec, ByteSpan(frame));
  }
  expect_input_error(pcap, city_drive().mtb(), pcap, "link", "PcapWrongLinkType");
}

TEST(ReliabilityBadInput, FileIsNotAPcap) {
  const fs::path pcap = fresh_dir("NotAPcap") / "notes.pcap";
  std::ofstream(pcap) << "this is a text file, not a capture\n";
  expect_input_error(pcap, city_drive().mtb(), pcap, "pcap", "NotAPcap");
}

TEST(ReliabilityBadInput, MtbWithoutMtData2) {
  const fs::path mtb = fresh_dir("NoMtData2") / "config_only.mtb";
  std::vector<std::uint8_t> bytes;
  std::array<std::uint8_t, 64> frame{};
  const std::array<std::uint8_t, 4> payload{1, 2, 3, 4};
  for (int i = 0; i < 500; ++i) {  // WakeUp, GoToConfigAck, DeviceId: never MTData2 (0x36)
    for (const std::uint8_t mid : {std::uint8_t{0x3E}, std::uint8_t{0x31}, std::uint8_t{0x01}}) {
      const auto n = xsens::write_xbus_frame(0xFF, mid, ByteSpan(payload), MutableByteSpan(frame));
      bytes.insert(bytes.end(), frame.begin(), frame.begin() + static_cast<std::ptrdiff_t>(n));
    }
  }
  write_bytes(mtb, bytes);
  expect_input_error(city_drive().pcap(), mtb, mtb, "mtdata2", "MtbWithoutMtData2");
}

/// Byte offset of the last record header of a (microsecond, little-endian) pcap file.
std::uint64_t last_record_offset(const std::vector<std::uint8_t>& b) {
  std::uint64_t at = 24;
  std::uint64_t last = at;
  while (at + 16 <= b.size()) {
    const std::uint64_t incl = b[at + 8] | (b[at + 9] << 8) | (b[at + 10] << 16) |
                               (static_cast<std::uint64_t>(b[at + 11]) << 24);
    last = at;
    at += 16 + incl;
  }
  return last;
}

TEST(ReliabilityBadInput, PcapLastRecordCutOff) {
  require_clean_baseline();
  auto bytes = read_bytes(city_drive().pcap());
  const std::uint64_t last = last_record_offset(bytes);
  bytes.resize(last + 16 + 100);  // header plus 100 bytes of the last frame
  const fs::path dir = fresh_dir("CutOffTail");
  const fs::path pcap = dir / "cut.pcap";
  write_bytes(pcap, bytes);
  const Replay r = replay(city_drive().config(), pcap, city_drive().mtb(), dir / "out");
  EXPECT_EQ(r.result.exit_code, 0) << r.result.output;
  const std::string& log = r.result.output;
  EXPECT_NE(log.find(pcap.string()), std::string::npos) << log;
  EXPECT_NE(log.find("offset " + std::to_string(last)), std::string::npos) << log;
  const auto s = read_stats(r.stats());
  const auto clean = read_stats(city_clean().stats());
  // Every complete record is used: exactly one datagram fewer than the intact capture.
  EXPECT_EQ(stat(s, "counters.lidar.datagrams") + 1, stat(clean, "counters.lidar.datagrams"));
  EXPECT_EQ(stat(s, "counters.pcap.truncated"), 1.0);
  expect_sane_outputs(r);
  record("PcapLastRecordCutOff", "last record at byte " + std::to_string(last) + ", datagrams " +
                                     fmt(stat(s, "counters.lidar.datagrams")) + " (intact " +
                                     fmt(stat(clean, "counters.lidar.datagrams")) + ")");
}

}  // namespace
}  // namespace lins::reliability
