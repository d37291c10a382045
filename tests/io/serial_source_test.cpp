// SerialSource over a pseudo-terminal: read, write, device disappearing and coming back.
#include "lins/io/serial_source.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <stdlib.h>
#include <unistd.h>

#include "test_frames.hpp"

namespace lins::io {
namespace {

using test::Bytes;
using namespace std::chrono_literals;

// The "device": a pty master; the slave is reached through a symlink (like a udev name),
// removed while the device is away.
class FakeDevice {
 public:
  explicit FakeDevice(std::filesystem::path link) : link_(std::move(link)) { plug(); }
  ~FakeDevice() { unplug(); }
  FakeDevice(const FakeDevice&) = delete;
  FakeDevice& operator=(const FakeDevice&) = delete;

  void plug() {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    ASSERT_GE(master_, 0);
    ASSERT_EQ(::grantpt(master_), 0);
    ASSERT_EQ(::unlockpt(master_), 0);
    std::filesystem::remove(link_);
    std::filesystem::create_symlink(::ptsname(master_), link_);
  }
  void unplug() {
    std::filesystem::remove(link_);
    if (master_ >= 0) ::close(master_);
    master_ = -1;
  }
  void send(const Bytes& b) const {
    ASSERT_EQ(::write(master_, b.data(), b.size()), static_cast<ssize_t>(b.size()));
  }
  Bytes receive(std::size_t n) const {
    Bytes out;
    while (out.size() < n) {
      pollfd p{master_, POLLIN, 0};
      if (::poll(&p, 1, 1000) <= 0) break;
      std::uint8_t buf[256];
      const ssize_t got = ::read(master_, buf, sizeof buf);
      if (got <= 0) break;
      out.insert(out.end(), buf, buf + got);
    }
    return out;
  }

 private:
  std::filesystem::path link_;
  int master_ = -1;
};

// Reads until `n` bytes arrived (chunks may split), or 2 s passed.
Bytes read_bytes(SerialSource& src, std::size_t n) {
  Bytes got;
  SourceRecord rec;
  const auto deadline = std::chrono::steady_clock::now() + 2s;
  while (got.size() < n && std::chrono::steady_clock::now() < deadline) {
    if (src.read(rec, 100ms) == ReadStatus::kOk) {
      EXPECT_EQ(rec.kind, SourceRecord::Kind::kSerialBytes);
      EXPECT_GT(rec.receive_time, 0);
      got.insert(got.end(), rec.data.begin(), rec.data.end());
    }
  }
  return got;
}

SerialSourceOptions options_for(const std::filesystem::path& link) {
  SerialSourceOptions o;
  o.device = link.string();
  o.baud = 115200;
  o.reopen_interval = 20ms;
  return o;
}

TEST(SerialSource, ReadsAndWritesThroughAPty) {
  test::TempDir dir("pty_rw");
  FakeDevice dev(dir.file("imu"));
  SerialSource src(options_for(dir.file("imu")));
  ASSERT_TRUE(src.is_open());
  const Bytes frame = {0xFA, 0xFF, 0x36, 0x00, 0xCB,
                       0x0D, 0x0A, 0x00, 0x11, 0x13};  // raw: no CR/LF mangling
  dev.send(frame);
  EXPECT_EQ(read_bytes(src, frame.size()), frame);
  const Bytes go_to_config = {0xFA, 0xFF, 0x30, 0x00, 0xD1};
  EXPECT_TRUE(src.write(go_to_config));
  EXPECT_EQ(dev.receive(go_to_config.size()), go_to_config);
  SourceRecord rec;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(src.read(rec, 50ms), ReadStatus::kTimeout);
  EXPECT_GE(std::chrono::steady_clock::now() - t0, 49ms);
}

TEST(SerialSource, SurvivesTheDeviceDisappearingAndComingBack) {
  test::TempDir dir("pty_hotplug");
  FakeDevice dev(dir.file("imu"));
  SerialSource src(options_for(dir.file("imu")));
  dev.send(test::pattern(64, 1));
  EXPECT_EQ(read_bytes(src, 64), test::pattern(64, 1));

  dev.unplug();
  SourceRecord rec;
  for (int i = 0; i < 5; ++i) EXPECT_EQ(src.read(rec, 30ms), ReadStatus::kTimeout);
  EXPECT_FALSE(src.is_open());
  EXPECT_EQ(src.stats().disconnects, 1U);
  EXPECT_EQ(src.stats().reconnects, 0U);
  EXPECT_FALSE(src.write(test::pattern(3, 1)));

  dev.plug();
  const auto deadline = std::chrono::steady_clock::now() + 2s;
  while (!src.is_open() && std::chrono::steady_clock::now() < deadline) (void)src.read(rec, 30ms);
  ASSERT_TRUE(src.is_open());
  EXPECT_EQ(src.stats().reconnects, 1U);
  dev.send(test::pattern(100, 2));
  EXPECT_EQ(read_bytes(src, 100), test::pattern(100, 2));
  EXPECT_EQ(src.stats().disconnects, 1U);
}

TEST(SerialSource, MissingDeviceAtStart) {
  test::TempDir dir("pty_missing");
  const auto link = dir.file("nothing");
  try {
    SerialSource src(options_for(link));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(link.string()), std::string::npos) << e.what();
  }
  // Not required at start: waits for it, then opens.
  auto o = options_for(link);
  o.require_at_start = false;
  SerialSource src(o);
  SourceRecord rec;
  EXPECT_EQ(src.read(rec, 30ms), ReadStatus::kTimeout);
  FakeDevice dev(link);
  const auto deadline = std::chrono::steady_clock::now() + 2s;
  while (!src.is_open() && std::chrono::steady_clock::now() < deadline) (void)src.read(rec, 30ms);
  ASSERT_TRUE(src.is_open());
  dev.send(test::pattern(10, 3));
  EXPECT_EQ(read_bytes(src, 10), test::pattern(10, 3));
}

}  // namespace
}  // namespace lins::io
