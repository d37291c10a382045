// End-to-end checks of the lins-decode and lins-record executables.
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <optional>
#include <sstream>
#include <thread>

#include "drivers/robosense/rs16_encoder.hpp"
#include "drivers/velodyne/vlp16_encoder.hpp"
#include "drivers/xsens/mtdata2_decoder.hpp"
#include "drivers/xsens/xbus_framer.hpp"
#include "lins/io/mtb_source.hpp"
#include "lins/io/pcap_source.hpp"
#include "lins/io/pcap_writer.hpp"
#include "lins/io/xlog.hpp"
#include "test_frames.hpp"
#include "tests/support/shared_data.hpp"

namespace lins::io {
namespace {

using namespace std::chrono_literals;

struct ToolRun {
  int status = -1;
  std::string out;
  std::string err;
};

ToolRun run_tool(const std::string& args, const test::TempDir& dir) {
  const auto err_file = dir.file("stderr.txt");
  const std::string cmd = args + " 2>" + err_file.string();
  ToolRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[65536];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.err = lins::test::read_file(err_file);
  return r;
}

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::size_t start = 0;
    for (;;) {
      const auto comma = line.find(',', start);
      cells.push_back(line.substr(start, comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    rows.push_back(std::move(cells));
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(Tools, DecodeLidarCsvHasOneRowPerPoint) {
  LINS_REQUIRE_SHARED_FILE(path, "velodyne/rust-lidar-utils_vlp16_1rot.pcap");
  test::TempDir dir("decode_csv");
  const ToolRun r = run_tool(std::string(LINS_DECODE_BIN) + " " + path.string() + " --csv", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = parse_csv(r.out);
  ASSERT_GT(rows.size(), 1000U);
  const auto& h = rows[0];
  const std::size_t cx = column(h, "x"), cring = column(h, "ring"), ct = column(h, "time");
  (void)column(h, "y"), (void)column(h, "z"), (void)column(h, "intensity");
  // Capture span (pcap stamps), to bound the absolute point times.
  PcapSource src(path);
  SourceRecord rec;
  TimeNs first = 0, last = 0;
  while (src.read(rec, 0ms) == ReadStatus::kOk) {
    if (first == 0) first = rec.receive_time;
    last = rec.receive_time;
  }
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), h.size()) << i;
    const double t = std::stod(rows[i][ct]);
    EXPECT_GT(t, to_seconds(first) - 1.0);
    EXPECT_LT(t, to_seconds(last) + 1.0);
    EXPECT_LT(std::stoi(rows[i][cring]), 16);
    EXPECT_LT(std::abs(std::stod(rows[i][cx])), 131.0);
  }
  const std::string points = "points: " + std::to_string(rows.size() - 1);
  EXPECT_NE(r.err.find(points), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("84 data, 16 position"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("return mode: strongest"), std::string::npos) << r.err;
}

TEST(Tools, DecodeScansCountsRevolutions) {
  LINS_REQUIRE_SHARED_FILE(path, "velodyne/veloview_vlp16_1200rpm_51rot.pcap");
  test::TempDir dir("decode_scans");
  const ToolRun r =
      run_tool(std::string(LINS_DECODE_BIN) + " " + path.string() + " --scans --no-points", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("1902 data, 367 position"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("rpm: 1"), std::string::npos) << r.err;  // ~1200
  std::size_t scans = 0;
  for (std::size_t at = r.out.find("# scan "); at != std::string::npos;
       at = r.out.find("# scan ", at + 1))
    ++scans;
  EXPECT_GE(scans, 51U);
  EXPECT_LE(scans, 53U);
}

TEST(Tools, DecodeRejectsANonPcapNamingIt) {
  test::TempDir dir("decode_bad");
  const auto bad = dir.file("bad.pcap");
  test::write_bytes(bad, "definitely not a pcap file at all........");
  const ToolRun r = run_tool(std::string(LINS_DECODE_BIN) + " " + bad.string(), dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(bad.string()), std::string::npos) << r.err;
}

TEST(Tools, DecodeImuFromMtbAndXlogAgree) {
  LINS_REQUIRE_SHARED_FILE(path, "xsens/einride_mti_t1_output.bin");
  test::TempDir dir("decode_imu");
  // The same bytes as an .xlog, split into 100-byte chunks with receive times.
  const auto xlog = dir.file("t1.xlog");
  {
    XlogWriter w(xlog);
    MtbSource raw(path, 100);
    SourceRecord rec;
    TimeNs t = 1'700'000'000 * kNsPerSec;
    while (raw.read(rec, 0ms) == ReadStatus::kOk) w.write(t += kNsPerMs, rec.data);
  }
  const ToolRun a =
      run_tool(std::string(LINS_DECODE_BIN) + " --imu " + path.string() + " --csv", dir);
  const ToolRun b =
      run_tool(std::string(LINS_DECODE_BIN) + " --imu " + xlog.string() + " --csv", dir);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const auto ra = parse_csv(a.out), rb = parse_csv(b.out);
  ASSERT_EQ(ra.size(), 101U);  // header + 100 MTData2
  ASSERT_EQ(rb.size(), ra.size());
  const std::size_t cpc = column(ra[0], "packet_counter"), crx = column(ra[0], "receive_time");
  for (const char* name :
       {"sample_time_fine", "acc_x", "acc_y", "acc_z", "gyr_x", "gyr_y", "gyr_z"}) {
    (void)column(ra[0], name);
  }
  for (std::size_t i = 1; i < ra.size(); ++i) {
    EXPECT_TRUE(ra[i][crx].empty());   // .mtb: no receive times
    EXPECT_FALSE(rb[i][crx].empty());  // .xlog: receive times
    auto x = ra[i], y = rb[i];
    x[crx].clear();
    y[crx].clear();
    EXPECT_EQ(x, y) << i;
    if (i > 1) {
      EXPECT_EQ(std::stoi(ra[i][cpc]), (std::stoi(ra[i - 1][cpc]) + 1) % 65536);
    }
  }
  EXPECT_NE(a.err.find("0 gaps"), std::string::npos) << a.err;
  EXPECT_NE(a.err.find("100.0 Hz"), std::string::npos) << a.err;
}

// --csv prints every inertial value so that it reads back to the decoder's number exactly, in
// all three payload formats (float32, fixed-point 12.20, float64).
TEST(Tools, DecodeImuCsvValuesReadBackExactly) {
  for (const char* name : {"xsens/einride_mti_t1_output.bin", "xsens/einride_mti_t2_output.bin",
                           "xsens/einride_mti_t4_output.bin"}) {
    LINS_REQUIRE_SHARED_FILE(path, name);
    test::TempDir dir("decode_imu_exact");
    std::vector<std::optional<xsens::Vec3d>> acc;  // per MTData2 message (some carry none)
    std::vector<std::optional<xsens::Vec3d>> gyr;
    {
      MtbSource raw(path, 4096);
      xsens::XbusFramer framer;
      SourceRecord rec;
      while (raw.read(rec, 0ms) == ReadStatus::kOk) {
        framer.push(rec.data, [&](const xsens::XbusFrame& f) {
          const auto m = xsens::decode_mtdata2(f.payload);
          if (!m) return;
          acc.push_back(m->has(xsens::MtData2Field::kAcceleration)
                            ? std::optional<xsens::Vec3d>(m->acceleration)
                            : std::nullopt);
          gyr.push_back(m->has(xsens::MtData2Field::kRateOfTurn)
                            ? std::optional<xsens::Vec3d>(m->rate_of_turn)
                            : std::nullopt);
        });
      }
    }
    const ToolRun r =
        run_tool(std::string(LINS_DECODE_BIN) + " --imu " + path.string() + " --csv", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = parse_csv(r.out);
    ASSERT_EQ(rows.size(), acc.size() + 1) << name;
    const std::size_t ax = column(rows[0], "acc_x"), gx = column(rows[0], "gyr_x");
    std::size_t inexact_at_6_decimals = 0;
    std::size_t compared = 0;
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const auto& a = acc[i - 1];
      const auto& g = gyr[i - 1];
      for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(rows[i][ax + k].empty(), !a) << name << " " << i;
        EXPECT_EQ(rows[i][gx + k].empty(), !g) << name << " " << i;
        if (a) {
          EXPECT_EQ(std::strtod(rows[i][ax + k].c_str(), nullptr), (*a)[k]) << name << " " << i;
          char six[64];
          std::snprintf(six, sizeof six, "%.6f", (*a)[k]);
          if (std::strtod(six, nullptr) != (*a)[k]) ++inexact_at_6_decimals;
          ++compared;
        }
        if (g) {
          EXPECT_EQ(std::strtod(rows[i][gx + k].c_str(), nullptr), (*g)[k]) << name << " " << i;
        }
      }
    }
    EXPECT_GT(compared, 150U) << name;
    // The check has teeth: 6 decimals would have changed these values.
    EXPECT_GT(inexact_at_6_decimals, 0U) << name;
  }
}

// Synthetic captures through the whole decode chain: every return at 10 m.
struct Synthetic {
  std::size_t rows = 0;
  double min_range = 1e9;
  double max_range = 0.0;
  std::string err;
  int status = -1;
};

Synthetic decode_synthetic(const std::filesystem::path& pcap, const std::string& sets,
                           const test::TempDir& dir) {
  const ToolRun r =
      run_tool(std::string(LINS_DECODE_BIN) + " " + pcap.string() + " --csv " + sets, dir);
  Synthetic s;
  s.status = r.status;
  s.err = r.err;
  const auto rows = parse_csv(r.out);
  if (rows.empty()) return s;
  const std::size_t cr = column(rows[0], "range");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double range = std::stod(rows[i][cr]);
    s.min_range = std::min(s.min_range, range);
    s.max_range = std::max(s.max_range, range);
  }
  s.rows = rows.size() - 1;
  return s;
}

TEST(Tools, DecodeSyntheticVlp16OverLinuxSll2) {
  test::TempDir dir("synth_vlp");
  const auto pcap = dir.file("vlp.pcap");
  {
    PcapFileOptions opt;
    opt.link_type = kLinkTypeLinuxSll2;
    opt.nanosecond = true;
    PcapWriter w(pcap, opt);
    for (int k = 0; k < 10; ++k) {
      Vlp16PacketSpec spec;
      spec.timestamp_us = 1'000'000 + static_cast<std::uint32_t>(k) * 1327;
      for (std::size_t b = 0; b < 12; ++b) {
        spec.azimuth_cdeg[b] = static_cast<std::uint16_t>((k * 12 + b) * 20 % 36000);
        for (std::size_t r = 0; r < 32; ++r) {
          spec.distance_raw[b][r] = 5000;  // 10 m in 2 mm units
          spec.reflectivity[b][r] = 50;
        }
      }
      const auto bytes = encode_vlp16_data_packet(spec);
      const auto frame = test::linux_sll2(
          0x0800, test::ipv4_udp({}, 2368, 2368, test::Bytes(bytes.begin(), bytes.end())));
      w.write_record(1'700'000'000 * kNsPerSec + 1'000'000'000 + k * 1'327'000, frame);
    }
  }
  const Synthetic s = decode_synthetic(pcap, "", dir);
  ASSERT_EQ(s.status, 0) << s.err;
  EXPECT_EQ(s.rows, 10U * 384U) << s.err;
  EXPECT_NEAR(s.min_range, 10.0, 0.01);
  EXPECT_NEAR(s.max_range, 10.0, 0.01);
  EXPECT_NE(s.err.find("10 data, 0 position"), std::string::npos) << s.err;
}

TEST(Tools, DecodeSyntheticRs16WithDifop) {
  test::TempDir dir("synth_rs");
  const auto pcap = dir.file("rs16.pcap");
  const TimeNs t0 = 1'700'000'000 * kNsPerSec;
  {
    PcapWriter w(pcap);
    Rs16DifopSpec difop;
    difop.utc_ns = t0;
    const auto d = encode_rs16_difop(difop);
    w.write_udp(t0, 0xC0A801C8, 7788, 0xC0A80166, 7788, d);
    for (int k = 0; k < 8; ++k) {
      Rs16MsopSpec spec;
      spec.stamp_utc_ns = t0 + k * 1'200'000;
      for (std::size_t b = 0; b < rs16::kBlocks; ++b) {
        spec.azimuth_cdeg[b] = static_cast<std::uint16_t>((k * 12 + b) * 36 % 36000);
        for (std::size_t r = 0; r < rs16::kRecordsPerBlock; ++r) {
          spec.distance_raw[b][r] = 2000;  // 10 m at 0.5 cm
          spec.reflectivity[b][r] = 30;
        }
      }
      const auto m = encode_rs16_msop(spec);
      w.write_udp(spec.stamp_utc_ns, 0xC0A801C8, 6699, 0xC0A80166, 6699, m);
    }
  }
  const Synthetic s = decode_synthetic(
      pcap, "--set lidar.model=rs16 --set lidar.port=6699 --set lidar.aux_port=7788", dir);
  ASSERT_EQ(s.status, 0) << s.err;
  EXPECT_EQ(s.rows, 8U * rs16::kBlocks * rs16::kRecordsPerBlock) << s.err;
  EXPECT_NEAR(s.min_range, 10.0, 0.01);
  EXPECT_NEAR(s.max_range, 10.0, 0.01);
  EXPECT_NE(s.err.find("8 data, 1 position/difop"), std::string::npos) << s.err;
  EXPECT_NE(s.err.find("model: rs16"), std::string::npos) << s.err;
  // Decoded as the default VLP-16 (ports 2368 / 8308): nothing decodes, and the summary says
  // where the datagrams went instead.
  const Synthetic wrong = decode_synthetic(pcap, "", dir);
  EXPECT_EQ(wrong.status, 1);
  EXPECT_EQ(wrong.rows, 0U);
  EXPECT_NE(wrong.err.find("8 datagrams to UDP 6699"), std::string::npos) << wrong.err;
  EXPECT_NE(wrong.err.find("1 datagrams to UDP 7788"), std::string::npos) << wrong.err;
  // The model alone selects its standard ports (MSOP 6699, DIFOP 7788).
  const Synthetic model_only = decode_synthetic(pcap, "--set lidar.model=rs16", dir);
  ASSERT_EQ(model_only.status, 0) << model_only.err;
  EXPECT_EQ(model_only.rows, s.rows);
  // The same settings from a configuration file.
  const auto yaml = dir.file("rs16.yaml");
  test::write_bytes(yaml, "lidar:\n  model: rs16\n  port: 6699\n  aux_port: 7788\n");
  const Synthetic c = decode_synthetic(pcap, "-c " + yaml.string(), dir);
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_EQ(c.rows, s.rows);
  // A bad key in the file is an error naming the file.
  test::write_bytes(yaml, "lidar:\n  modle: rs16\n");
  const Synthetic bad = decode_synthetic(pcap, "-c " + yaml.string(), dir);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find(yaml.string()), std::string::npos) << bad.err;
}

// lins-record end to end: UDP from loopback and a pty as the IMU, stopped with SIGINT.
TEST(Tools, RecordWritesPcapAndXlogUntilSigint) {
  test::TempDir dir("record");
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  const std::string slave = ::ptsname(master);
  const auto pcap = dir.file("rec.pcap"), xlog = dir.file("rec.xlog");
  const std::vector<std::string> args = {LINS_RECORD_BIN,
                                         "--set",
                                         "lidar.bind_address=127.0.0.1",
                                         "--set",
                                         "lidar.sensor_address=127.0.0.1",
                                         "--set",
                                         "lidar.port=23790",
                                         "--set",
                                         "lidar.aux_port=23791",
                                         "--set",
                                         "imu.device=" + slave,
                                         "--pcap",
                                         pcap.string(),
                                         "--xlog",
                                         xlog.string()};
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  // Wait until it listens (the pcap file appears once the sources are open).
  for (int i = 0; i < 100 && !std::filesystem::exists(xlog); ++i) std::this_thread::sleep_for(20ms);
  std::this_thread::sleep_for(100ms);
  const int s = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = htonl(0x7F000001);
  const test::Bytes frame = {0xFA, 0xFF, 0x30, 0x00, 0xD1};
  for (int i = 0; i < 20; ++i) {
    const auto payload = test::pattern(1206, static_cast<std::uint8_t>(i));
    to.sin_port = htons(i % 5 == 0 ? 23791 : 23790);
    ::sendto(s, payload.data(), payload.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
    ASSERT_EQ(::write(master, frame.data(), frame.size()), 5);
    std::this_thread::sleep_for(5ms);
  }
  ::close(s);
  std::this_thread::sleep_for(300ms);
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ::close(master);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);

  PcapSource p(pcap);
  SourceRecord rec;
  int data = 0, aux = 0;
  while (p.read(rec, 0ms) == ReadStatus::kOk) {
    EXPECT_EQ(rec.data.size(), 1206U);
    EXPECT_EQ(rec.src_ip, 0x7F000001U);
    data += rec.dst_port == 23790 ? 1 : 0;
    aux += rec.dst_port == 23791 ? 1 : 0;
  }
  EXPECT_EQ(data, 16);
  EXPECT_EQ(aux, 4);
  XlogSource x(xlog);
  std::size_t bytes = 0;
  TimeNs last = 0;
  while (x.read(rec, 0ms) == ReadStatus::kOk) {
    bytes += rec.data.size();
    EXPECT_GE(rec.receive_time, last);
    last = rec.receive_time;
  }
  EXPECT_EQ(bytes, 20U * frame.size());
}

}  // namespace
}  // namespace lins::io
