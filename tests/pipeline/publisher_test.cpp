// PosePublisher -> a loopback socket: one datagram per pose, decodable, sequence numbers,
// MAVLink heartbeat pacing, send errors counted.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <optional>
#include <vector>

#include "lins/pipeline/pose_publisher.hpp"

namespace lins::pipeline {
namespace {

class LoopbackReceiver {
 public:
  LoopbackReceiver() {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    socklen_t len = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
  }
  ~LoopbackReceiver() { ::close(fd_); }
  [[nodiscard]] std::uint16_t port() const { return port_; }
  std::optional<std::vector<std::uint8_t>> receive(int timeout_ms = 1000) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) != 1) return std::nullopt;
    std::vector<std::uint8_t> buf(2048);
    const ssize_t n = ::recv(fd_, buf.data(), buf.size(), 0);
    if (n < 0) return std::nullopt;
    buf.resize(static_cast<std::size_t>(n));
    return buf;
  }

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
};

PoseSample sample(int i) {
  PoseSample p;
  p.time = 1'000'000'000LL * 1'700'000'000 + i * 2'500'000LL;
  p.status = PoseStatus::kTracking;
  p.position = {0.1 * i, 0.0, 0.0};
  return p;
}

TEST(pipeline_publisher, LinsdDatagramsArriveInOrder) {
  LoopbackReceiver rx;
  PublisherConfig c;
  c.destination = "127.0.0.1:" + std::to_string(rx.port());
  PosePublisher pub(c);
  EXPECT_FALSE(pub.endpoint().multicast);
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(pub.publish(sample(i), i * 2'500'000LL));
  for (std::uint32_t i = 0; i < 5; ++i) {
    const auto d = rx.receive();
    ASSERT_TRUE(d.has_value());
    ASSERT_EQ(d->size(), kPoseMessageSize) << "one pose per datagram";
    const auto m = decode_pose_message(*d);
    ASSERT_TRUE(m.has_value());
    EXPECT_EQ(m->sequence, i);
    EXPECT_DOUBLE_EQ(m->pose.position[0], 0.1 * i);
  }
  EXPECT_EQ(pub.stats().sent, 5U);
  EXPECT_EQ(pub.stats().send_errors, 0U);
}

TEST(pipeline_publisher, MavlinkSendsHeartbeatOncePerSecond) {
  LoopbackReceiver rx;
  PublisherConfig c;
  c.destination = "127.0.0.1:" + std::to_string(rx.port());
  c.format = PoseFormat::kMavlink;
  PosePublisher pub(c);
  // 0.0 s (heartbeat + pose), 0.5 s (pose), 1.0 s (heartbeat + pose).
  for (const TimeNs t : {TimeNs{0}, kNsPerSec / 2, kNsPerSec}) pub.publish(sample(1), t);
  std::vector<std::uint32_t> ids;
  std::vector<std::uint8_t> seqs;
  while (const auto d = rx.receive(200)) {
    const auto f = parse_mavlink_frame(*d);
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(f->frame_size, d->size());
    ids.push_back(f->message_id);
    seqs.push_back(f->header.sequence);
  }
  EXPECT_EQ(ids, (std::vector<std::uint32_t>{0, 331, 331, 0, 331}));
  EXPECT_EQ(seqs, (std::vector<std::uint8_t>{0, 1, 2, 3, 4})) << "one sequence per link";
  EXPECT_EQ(pub.stats().heartbeats, 2U);
  EXPECT_EQ(pub.stats().sent, 3U);
}

TEST(pipeline_publisher, SendErrorsAreCountedNotThrown) {
  PublisherConfig c;
  c.destination = "255.255.255.255:9";  // broadcast without SO_BROADCAST: EACCES
  PosePublisher pub(c);
  EXPECT_FALSE(pub.publish(sample(0), 0));
  EXPECT_FALSE(pub.publish(sample(1), 1));
  EXPECT_EQ(pub.stats().sent, 0U);
  EXPECT_EQ(pub.stats().send_errors + pub.stats().would_block, 2U);
  EXPECT_NE(pub.stats().last_errno, 0);
}

TEST(pipeline_publisher, BadDestinationsFailAtStartup) {
  PublisherConfig c;
  c.destination = "127.0.0.1";
  EXPECT_THROW(PosePublisher{c}, std::invalid_argument);
  c.destination = "127.0.0.1:0";
  EXPECT_THROW(PosePublisher{c}, std::invalid_argument);
  c.destination = "[::1:9870";
  EXPECT_THROW(PosePublisher{c}, std::invalid_argument);
  EXPECT_THROW((void)parse_pose_format("json"), std::invalid_argument);
  EXPECT_TRUE(resolve_udp_endpoint("239.1.2.3:9870").multicast);
  EXPECT_TRUE(resolve_udp_endpoint("[ff02::1]:9870").multicast);
  EXPECT_FALSE(resolve_udp_endpoint("[::1]:9870").multicast);
}

}  // namespace
}  // namespace lins::pipeline
