// PosePublisher / PoseStream -> loopback sockets: one datagram per pose, decodable, sequence
// numbers, MAVLink heartbeat pacing, send errors counted; the rate decimator.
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
#include "loopback_receiver.hpp"

namespace lins::pipeline {
namespace {

using test::LoopbackReceiver;

PoseSample sample(int i) {
  PoseSample p;
  p.time = 1'000'000'000LL * 1'700'000'000 + i * 2'500'000LL;
  p.status = PoseStatus::kTracking;
  p.position = {0.1 * i, 0.0, 0.0};
  return p;
}

StreamConfig udp_to(const LoopbackReceiver& rx, PoseFormat f = PoseFormat::kLinsd) {
  StreamConfig c;
  c.destination = "127.0.0.1:" + std::to_string(rx.port());
  c.format = f;
  return c;
}

TEST(PosePublisher, LinsdDatagramsArriveInOrder) {
  LoopbackReceiver rx;
  PosePublisher pub(udp_to(rx));
  EXPECT_FALSE(pub.stream(0).sink().endpoint().multicast);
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

TEST(PosePublisher, MavlinkSendsHeartbeatOncePerSecond) {
  LoopbackReceiver rx;
  PosePublisher pub(udp_to(rx, PoseFormat::kMavlink));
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

TEST(PosePublisher, SendErrorsAreCountedNotThrown) {
  StreamConfig c;
  c.destination = "255.255.255.255:9";  // broadcast without SO_BROADCAST: EACCES
  PosePublisher pub(c);
  EXPECT_FALSE(pub.publish(sample(0), 0));
  EXPECT_FALSE(pub.publish(sample(1), 1));
  EXPECT_EQ(pub.stats().sent, 0U);
  EXPECT_EQ(pub.stats().send_errors + pub.stats().would_block, 2U);
  EXPECT_NE(pub.stats().last_errno, 0);
}

TEST(PosePublisher, BadDestinationsFailAtStartup) {
  StreamConfig c;
  c.destination = "127.0.0.1";
  EXPECT_THROW(PosePublisher{c}, std::runtime_error);
  c.destination = "127.0.0.1:0";
  EXPECT_THROW(PosePublisher{c}, std::runtime_error);
  c.destination = "[::1:9870";
  EXPECT_THROW(PosePublisher{c}, std::runtime_error);
  c.destination = "127.0.0.1:9870";
  c.serial = "/nonexistent/ttyLINS";
  try {
    PosePublisher pub(c);
    ADD_FAILURE() << "a missing serial device must fail at start-up";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/ttyLINS"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("output stream 0"), std::string::npos) << e.what();
  }
  c.serial = "/dev/null";  // not a terminal: no baud rate to set
  EXPECT_THROW(PosePublisher{c}, std::runtime_error);
  EXPECT_THROW((void)parse_pose_format("json"), std::invalid_argument);
  EXPECT_THROW((void)serial_speed(12345), std::invalid_argument);
  EXPECT_TRUE(resolve_udp_endpoint("239.1.2.3:9870").multicast);
  EXPECT_TRUE(resolve_udp_endpoint("[ff02::1]:9870").multicast);
  EXPECT_FALSE(resolve_udp_endpoint("[::1]:9870").multicast);
}

TEST(PosePublisher, StreamsKeepTheirOwnSequencesAndRates) {
  LoopbackReceiver a;
  LoopbackReceiver b;
  StreamConfig every = udp_to(a);
  StreamConfig decimated = udp_to(b);
  decimated.rate_hz = 100.0;  // 400 Hz samples -> every 4th
  PosePublisher pub(PublisherConfig{{every, decimated}});
  for (int i = 0; i < 40; ++i) pub.publish(sample(i), 0);
  std::vector<std::uint32_t> seq_b;
  std::vector<double> x_b;
  while (const auto d = b.receive(100)) {
    const auto m = decode_pose_message(*d);
    ASSERT_TRUE(m.has_value());
    seq_b.push_back(m->sequence);
    x_b.push_back(m->pose.position[0]);
  }
  ASSERT_EQ(seq_b.size(), 10U);
  for (std::size_t k = 0; k < seq_b.size(); ++k) {
    EXPECT_EQ(seq_b[k], k) << "the decimated stream counts its own messages";
    EXPECT_NEAR(x_b[k], 0.4 * static_cast<double>(k), 1e-12) << "every 4th sample, evenly";
  }
  EXPECT_EQ(pub.stream(0).stats().sent, 40U);
  EXPECT_EQ(pub.stream(1).stats().sent, 10U);
  EXPECT_EQ(pub.stream(1).stats().decimated, 30U);
}

// ---- RateDecimator ---------------------------------------------------------------------------

/// Times of the samples (400 Hz, `seconds` long, optional gap) the decimator lets through.
std::vector<TimeNs> decimate(double rate_hz, double seconds, TimeNs gap_at = -1, TimeNs gap = 0) {
  RateDecimator d(rate_hz);
  std::vector<TimeNs> out;
  const TimeNs t0 = 1'700'000'000LL * kNsPerSec + 123'456;
  const auto n = static_cast<int>(seconds * 400.0);
  for (int i = 0; i < n; ++i) {
    TimeNs t = t0 + i * 2'500'000LL;
    if (gap_at >= 0 && t - t0 >= gap_at) t += gap;
    if (d.due(t)) out.push_back(t);
  }
  return out;
}

TEST(RateDecimator, EvenlySpacedAtTheConfiguredRate) {
  for (const double rate : {1.0, 7.0, 30.0, 50.0, 133.0, 200.0}) {
    const auto sent = decimate(rate, 20.0);
    const double expected = 20.0 * rate;
    EXPECT_NEAR(static_cast<double>(sent.size()), expected, 0.02 * expected) << rate << " Hz";
    const auto period = static_cast<TimeNs>(1e9 / rate);
    for (std::size_t k = 1; k < sent.size(); ++k) {
      const TimeNs dt = sent[k] - sent[k - 1];
      // Each message is at most one IMU period late for its slot.
      EXPECT_GE(dt, period - 2'500'000) << rate << " Hz, message " << k;
      EXPECT_LE(dt, period + 2'500'000) << rate << " Hz, message " << k;
    }
    EXPECT_EQ(sent, decimate(rate, 20.0)) << "deterministic: the samples' own time";
  }
  EXPECT_EQ(decimate(0.0, 1.0).size(), 400U) << "0 = every sample";
  EXPECT_EQ(decimate(1000.0, 1.0).size(), 400U) << "above the IMU rate: every sample";
}

TEST(RateDecimator, AGapRestartsTheSlotsInsteadOfBursting) {
  // 2 s of 10 Hz, then the samples jump 5 s ahead (a pause in the IMU data).
  const auto sent = decimate(10.0, 4.0, 2 * kNsPerSec, 5 * kNsPerSec);
  for (std::size_t k = 1; k < sent.size(); ++k) {
    EXPECT_GE(sent[k] - sent[k - 1], 100'000'000 - 2'500'000) << "no burst after the gap";
  }
  EXPECT_NEAR(static_cast<double>(sent.size()), 40.0, 1.0);
}

}  // namespace
}  // namespace lins::pipeline
