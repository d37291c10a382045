// UdpSource over loopback: delivery, receive time, sender filter, oversize, timeout.
#include "lins/io/udp_source.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "lins/io/clock.hpp"
#include "test_frames.hpp"

namespace lins::io {
namespace {

using test::Bytes;
using namespace std::chrono_literals;

constexpr std::uint32_t kLoopback = 0x7F000001;   // 127.0.0.1
constexpr std::uint32_t kLoopback2 = 0x7F000002;  // 127.0.0.2, also loopback on Linux

// A plain POSIX sender bound to `from` (so the test does not share code with the source).
class Sender {
 public:
  explicit Sender(std::uint32_t from) : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(from);
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    socklen_t len = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
  }
  ~Sender() { ::close(fd_); }
  Sender(const Sender&) = delete;
  Sender& operator=(const Sender&) = delete;
  void send(std::uint16_t port, const Bytes& b) const {
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_addr.s_addr = htonl(kLoopback);
    to.sin_port = htons(port);
    ASSERT_EQ(::sendto(fd_, b.data(), b.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to),
              static_cast<ssize_t>(b.size()));
  }
  [[nodiscard]] std::uint16_t port() const { return port_; }

 private:
  int fd_;
  std::uint16_t port_ = 0;
};

UdpSourceOptions loopback_options() {
  UdpSourceOptions o;
  o.bind_address = "127.0.0.1";
  o.port = 0;
  o.accept_src_ip = kLoopback;
  o.receive_buffer_bytes = 1U << 20;
  o.max_datagram_bytes = 1248;
  return o;
}

TEST(UdpSource, DeliversDatagramsWithReceiveTime) {
  UdpSource src(loopback_options());
  ASSERT_NE(src.local_port(), 0);
  EXPECT_GT(src.granted_receive_buffer(), 0U);
  Sender s(kLoopback);
  const TimeNs before = realtime_now();
  s.send(src.local_port(), test::pattern(1206, 1));
  s.send(src.local_port(), test::pattern(512, 2));
  SourceRecord rec;
  ASSERT_EQ(src.read(rec, 1000ms), ReadStatus::kOk);
  const TimeNs after = realtime_now();
  EXPECT_EQ(Bytes(rec.data.begin(), rec.data.end()), test::pattern(1206, 1));
  EXPECT_EQ(rec.kind, SourceRecord::Kind::kDatagram);
  EXPECT_EQ(rec.src_ip, kLoopback);
  EXPECT_EQ(rec.src_port, s.port());
  EXPECT_EQ(rec.dst_port, src.local_port());
  EXPECT_GE(rec.receive_time, before);
  EXPECT_LE(rec.receive_time, after);
  ASSERT_EQ(src.read(rec, 1000ms), ReadStatus::kOk);
  EXPECT_EQ(Bytes(rec.data.begin(), rec.data.end()), test::pattern(512, 2));
  EXPECT_EQ(src.stats().records, 2U);
  EXPECT_EQ(src.stats().bytes, 1206U + 512U);
}

TEST(UdpSource, WrongSenderIsCountedAndDropped) {
  UdpSource src(loopback_options());
  Sender stranger(kLoopback2);
  Sender sensor(kLoopback);
  stranger.send(src.local_port(), test::pattern(100, 3));
  stranger.send(src.local_port(), test::pattern(100, 4));
  sensor.send(src.local_port(), test::pattern(100, 5));
  SourceRecord rec;
  ASSERT_EQ(src.read(rec, 1000ms), ReadStatus::kOk);
  EXPECT_EQ(Bytes(rec.data.begin(), rec.data.end()), test::pattern(100, 5));
  EXPECT_EQ(src.stats().filtered, 2U);
  EXPECT_EQ(src.stats().records, 1U);
}

TEST(UdpSource, OversizeDatagramIsCountedAndDropped) {
  UdpSource src(loopback_options());
  Sender s(kLoopback);
  s.send(src.local_port(), test::pattern(1249, 6));  // one byte over the limit
  s.send(src.local_port(), test::pattern(9000, 7));
  s.send(src.local_port(), test::pattern(1248, 8));  // exactly the limit: fine
  SourceRecord rec;
  ASSERT_EQ(src.read(rec, 1000ms), ReadStatus::kOk);
  EXPECT_EQ(rec.data.size(), 1248U);
  EXPECT_EQ(Bytes(rec.data.begin(), rec.data.end()), test::pattern(1248, 8));
  EXPECT_EQ(src.stats().oversize, 2U);
}

TEST(UdpSource, ReadHonoursTheTimeout) {
  UdpSource src(loopback_options());
  SourceRecord rec;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(src.read(rec, 60ms), ReadStatus::kTimeout);
  const auto waited = std::chrono::steady_clock::now() - t0;
  EXPECT_GE(waited, 59ms);
  EXPECT_LT(waited, 1000ms);
  EXPECT_EQ(src.read(rec, 0ms), ReadStatus::kTimeout);
}

TEST(UdpSource, BindFailureNamesTheAddress) {
  UdpSource first(loopback_options());
  UdpSourceOptions o = loopback_options();
  o.bind_address = "10.255.255.254";  // not a local address
  try {
    UdpSource second(o);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("10.255.255.254"), std::string::npos) << e.what();
  }
  o.bind_address = "not-an-ip";
  EXPECT_THROW(UdpSource{o}, std::runtime_error);
}

TEST(UdpSource, ParsesAndFormatsAddresses) {
  EXPECT_EQ(parse_ipv4("192.168.1.201"), std::optional<std::uint32_t>(0xC0A801C9));
  EXPECT_FALSE(parse_ipv4("").has_value());
  EXPECT_FALSE(parse_ipv4("300.1.1.1").has_value());
  EXPECT_EQ(format_ipv4(0xC0A801C9), "192.168.1.201");
}

}  // namespace
}  // namespace lins::io
