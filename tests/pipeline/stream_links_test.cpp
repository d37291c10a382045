// Every kind of output stream at once, decoded by an independent MAVLink implementation
// (node-mavlink): MAVLink over UDP and over a serial link (a pseudo-terminal: the daemon's side
// is configured with termios like a real UART), linsd over UDP. 10 s of 400 Hz poses; each
// stream must arrive at its configured rate (within 2 %) with the configured system and
// component ids, a HEARTBEAT per second, and no corrupt frame. A serial line that is not read
// fills up: its messages are dropped and counted, never delaying the other streams.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "lins/pipeline/pose_publisher.hpp"
#include "loopback_receiver.hpp"
#include "node_mavlink.hpp"

namespace lins::pipeline {
namespace {

using test::json_number;
using test::LoopbackReceiver;

/// The controller side of a pseudo-terminal; the daemon opens slave_path() as its serial port.
class PseudoTerminal {
 public:
  PseudoTerminal() {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    EXPECT_GE(master_, 0);
    EXPECT_EQ(::grantpt(master_), 0);
    EXPECT_EQ(::unlockpt(master_), 0);
    slave_ = ::ptsname(master_);
  }
  ~PseudoTerminal() { ::close(master_); }
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;
  [[nodiscard]] const std::string& slave_path() const { return slave_; }
  /// Everything readable now, appended to `out`.
  void drain(std::vector<std::uint8_t>& out) const {
    std::uint8_t buf[4096];
    for (;;) {
      const ssize_t n = ::read(master_, buf, sizeof buf);
      if (n <= 0) return;
      out.insert(out.end(), buf, buf + n);
    }
  }

 private:
  int master_ = -1;
  std::string slave_;
};

PoseSample pose_at(int i) {
  PoseSample p;
  p.time = 1'700'000'000LL * kNsPerSec + i * 2'500'000LL;  // 400 Hz
  p.status = PoseStatus::kTracking;
  p.position = {0.01 * i, 0.0, 0.0};
  p.covariance_valid = true;
  p.covariance[0] = 0.01F;
  return p;
}

void append(std::vector<std::uint8_t>& bytes, const std::vector<std::uint8_t>& d) {
  bytes.insert(bytes.end(), d.begin(), d.end());
}

std::filesystem::path write_bytes(const std::string& name, const std::vector<std::uint8_t>& b) {
  const auto file = std::filesystem::temp_directory_path() / name;
  std::ofstream os(file, std::ios::binary);
  os.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  return file;
}

struct Decoded {
  int odometry = 0;
  int heartbeats = 0;
  int wrong_ids = 0;
  double invalid = -1;
  double first_time_usec = 0;
  double last_time_usec = 0;
};

Decoded decode(const std::string& name, const std::vector<std::uint8_t>& bytes, int sysid,
               int compid) {
  const auto file = write_bytes(name, bytes);
  Decoded d;
  for (const std::string& line : test::node_mavlink_decode(file)) {
    if (line.find("\"invalid\"") != std::string::npos) {
      d.invalid = json_number(line, "invalid");
      continue;
    }
    if (json_number(line, "sysid") != sysid || json_number(line, "compid") != compid) ++d.wrong_ids;
    if (json_number(line, "msgid") == 0) ++d.heartbeats;
    if (json_number(line, "msgid") != 331) continue;
    if (d.odometry++ == 0) d.first_time_usec = json_number(line, "time_usec");
    d.last_time_usec = json_number(line, "time_usec");
  }
  std::filesystem::remove(file);
  return d;
}

TEST(StreamLinks, EveryStreamDecodesAtItsRateWithTheConfiguredIds) {
  if (const std::string why = test::node_mavlink_missing(); !why.empty()) GTEST_SKIP() << why;
  LoopbackReceiver mav_udp;
  LoopbackReceiver linsd_udp;
  PseudoTerminal pty;
  StreamConfig a;
  a.destination = "127.0.0.1:" + std::to_string(mav_udp.port());
  a.format = PoseFormat::kMavlink;
  a.rate_hz = 50.0;
  a.system_id = 42;
  a.component_id = 191;
  StreamConfig b = a;  // the same vehicle over a UART
  b.serial = pty.slave_path();
  b.baud = 115200;
  b.rate_hz = 20.0;
  StreamConfig c;
  c.destination = "127.0.0.1:" + std::to_string(linsd_udp.port());
  c.rate_hz = 0.0;
  PosePublisher pub(PublisherConfig{{a, b, c}});

  constexpr int kSamples = 4000;  // 10 s at 400 Hz
  std::vector<std::uint8_t> udp_bytes;
  std::vector<std::uint8_t> serial_bytes;
  int linsd = 0;
  for (int i = 0; i < kSamples; ++i) {
    const PoseSample p = pose_at(i);
    pub.publish(p, p.time);  // steady clock = sample clock: 1 Hz heartbeats over the 10 s
    while (const auto d = mav_udp.receive(0)) append(udp_bytes, *d);
    while (const auto d = linsd_udp.receive(0)) linsd += decode_pose_message(*d).has_value();
    pty.drain(serial_bytes);
  }
  ::usleep(50'000);
  pty.drain(serial_bytes);

  const Decoded u = decode("stream_links_udp.bin", udp_bytes, 42, 191);
  const Decoded s = decode("stream_links_serial.bin", serial_bytes, 42, 191);
  EXPECT_EQ(u.invalid, 0.0);
  EXPECT_EQ(s.invalid, 0.0) << "no corrupt frame on the serial line";
  EXPECT_NEAR(u.odometry, 500, 10) << "50 Hz for 10 s within 2 %";
  EXPECT_NEAR(s.odometry, 200, 4) << "20 Hz for 10 s within 2 %";
  // The rate measured from the messages' own time_usec, first to last.
  EXPECT_NEAR((u.odometry - 1) / ((u.last_time_usec - u.first_time_usec) * 1e-6), 50.0, 1.0);
  EXPECT_NEAR((s.odometry - 1) / ((s.last_time_usec - s.first_time_usec) * 1e-6), 20.0, 0.4);
  EXPECT_EQ(u.heartbeats, 10) << "one HEARTBEAT per second per MAVLink stream";
  EXPECT_EQ(s.heartbeats, 10);
  EXPECT_EQ(u.wrong_ids + s.wrong_ids, 0) << "system id 42, component id 191 on every message";
  EXPECT_EQ(linsd, kSamples) << "rate_hz 0: every IMU sample";
  for (std::size_t k = 0; k < pub.size(); ++k) {
    EXPECT_EQ(pub.stream(k).stats().sink.would_block + pub.stream(k).stats().sink.send_errors, 0U);
  }
  EXPECT_EQ(pub.stream(1).stats().sent, static_cast<std::uint64_t>(s.odometry));
}

TEST(StreamLinks, AFullSerialLineDropsAndCountsWithoutDelayingOtherStreams) {
  LoopbackReceiver udp;
  PseudoTerminal pty;  // never read until the end: the line fills up
  StreamConfig serial;
  serial.serial = pty.slave_path();
  serial.baud = 57600;
  serial.format = PoseFormat::kMavlink;
  StreamConfig fast;
  fast.destination = "127.0.0.1:" + std::to_string(udp.port());
  PosePublisher pub(PublisherConfig{{serial, fast}});

  constexpr int kSamples = 20000;  // 4.9 MB of ODOMETRY: far more than a tty buffer holds
  int received = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kSamples; ++i) {
    const PoseSample p = pose_at(i);
    pub.publish(p, p.time);
    while (const auto d = udp.receive(0)) received += decode_pose_message(*d).has_value();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const StreamStats st = pub.stream(0).stats();
  EXPECT_GT(st.sink.would_block, 0U) << "the full line drops";
  EXPECT_EQ(st.sent + st.heartbeats + st.sink.would_block, kSamples + 50U)
      << "every ODOMETRY and HEARTBEAT (50 s of samples) either sent or counted as dropped";
  EXPECT_EQ(received, kSamples) << "the UDP stream lost nothing";
  EXPECT_EQ(pub.stream(1).stats().sent, static_cast<std::uint64_t>(kSamples));
  EXPECT_LT(seconds, 10.0) << "never waits for the serial line";

  // What the line took is whole frames only (a partial write is completed, never cut): read
  // it, then one more pose lets a pending rest go out before its own frame.
  std::vector<std::uint8_t> bytes;
  pty.drain(bytes);
  const PoseSample last = pose_at(kSamples);
  EXPECT_TRUE(pub.publish(last, last.time));
  ::usleep(20'000);
  pty.drain(bytes);
  const StreamStats end = pub.stream(0).stats();
  std::size_t at = 0;
  std::uint64_t frames = 0;
  while (at < bytes.size()) {
    const auto f = parse_mavlink_frame(ByteSpan(bytes.data() + at, bytes.size() - at));
    ASSERT_TRUE(f.has_value()) << "corrupt frame at byte " << at << ": " << to_string(f.error());
    at += f->frame_size;
    ++frames;
  }
  EXPECT_EQ(frames, end.sent + end.heartbeats);
  std::cout << "[measured] full serial line: " << end.sent << " ODOMETRY + " << end.heartbeats
            << " HEARTBEAT written (" << end.sink.partial << " in parts), "
            << end.sink.would_block << " dropped; UDP beside it " << received << "/" << kSamples
            << " in " << seconds << " s\n";
}

}  // namespace
}  // namespace lins::pipeline
