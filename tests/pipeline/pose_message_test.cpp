#include "lins/pipeline/pose_message.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "lins/pipeline/crc.hpp"

namespace lins::pipeline {
namespace {

std::vector<std::uint8_t> from_hex(std::string_view hex) {
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2) {
    out.push_back(
        static_cast<std::uint8_t>(std::stoul(std::string(hex.substr(i, 2)), nullptr, 16)));
  }
  return out;
}

// The documented test vector (docs/pose-protocol.md, "Test vector"); its bytes were produced by
// an independent Python struct/CRC-32C script, not by this encoder.
PoseMessage documented_message() {
  PoseMessage m;
  m.sequence = 7;
  m.pose.time = 1'700'000'000'123'456'789;
  m.pose.status = PoseStatus::kTracking;
  m.pose.reset_counter = 2;
  m.pose.position = {1.5, -2.25, 0.125};
  m.pose.orientation = {0.5, 0.5, 0.5, 0.5};
  m.pose.velocity = {0.25, 0.0, -1.0};
  m.pose.angular_rate = {0.0, 0.0, 0.5};
  m.pose.covariance_valid = true;
  const float diag[6] = {0.0625F, 0.0625F, 0.25F, 0.001F, 0.001F, 0.004F};
  for (int i = 0; i < 6; ++i) m.pose.covariance[upper_triangle_index(i, i)] = diag[i];
  m.pose.covariance[upper_triangle_index(0, 1)] = -0.015625F;
  return m;
}

constexpr std::string_view kDocumentedHex =
    "4c4e5350010101020700000015cd853dfe9c9717000000000000f83f00000000000002c0000000000000c03f"
    "000000000000e03f000000000000e03f000000000000e03f000000000000e03f0000803e00000000000080bf"
    "00000000000000000000003f0000803d000080bc000000000000000000000000000000000000803d00000000"
    "0000000000000000000000000000803e0000000000000000000000006f12833a00000000000000006f12833a"
    "000000006f12833bf858e7ff";

TEST(PoseMessage, Crc32cCheckValue) {
  const std::string_view check = "123456789";
  EXPECT_EQ(crc32c(ByteSpan(reinterpret_cast<const std::uint8_t*>(check.data()), check.size())),
            0xE3069283U);
}

TEST(PoseMessage, EncodesTheDocumentedTestVector) {
  PoseMessageBytes bytes{};
  encode_pose_message(documented_message(), bytes);
  const auto expected = from_hex(kDocumentedHex);
  ASSERT_EQ(expected.size(), kPoseMessageSize);
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin(), bytes.end()), expected);
  EXPECT_EQ(load_le<std::uint32_t>(bytes, pose_offset::kChecksum), 0xFFE758F8U);
}

TEST(PoseMessage, RoundTrip) {
  const PoseMessage in = documented_message();
  PoseMessageBytes bytes{};
  encode_pose_message(in, bytes);
  const auto out = decode_pose_message(bytes);
  ASSERT_TRUE(out.has_value()) << to_string(out.error());
  EXPECT_EQ(out->sequence, in.sequence);
  EXPECT_EQ(out->pose.time, in.pose.time);
  EXPECT_EQ(out->pose.status, in.pose.status);
  EXPECT_EQ(out->pose.reset_counter, in.pose.reset_counter);
  EXPECT_EQ(out->pose.position, in.pose.position);
  EXPECT_EQ(out->pose.orientation, in.pose.orientation);
  EXPECT_EQ(out->pose.velocity, in.pose.velocity);
  EXPECT_EQ(out->pose.angular_rate, in.pose.angular_rate);
  EXPECT_EQ(out->pose.covariance, in.pose.covariance);
  EXPECT_TRUE(out->pose.covariance_valid);
}

TEST(PoseMessage, RejectsEveryCorruptedByte) {
  PoseMessageBytes good{};
  encode_pose_message(documented_message(), good);
  for (std::size_t i = 0; i < good.size(); ++i) {
    PoseMessageBytes bad = good;
    bad[i] ^= 0x10U;
    const auto r = decode_pose_message(bad);
    ASSERT_FALSE(r.has_value()) << "flipped byte " << i;
    if (i >= 8) {
      EXPECT_EQ(r.error(), PoseDecodeError::kBadChecksum) << i;
    }
  }
}

TEST(PoseMessage, ReportsLengthMagicVersionAndStatusErrors) {
  PoseMessageBytes good{};
  encode_pose_message(documented_message(), good);
  EXPECT_EQ(decode_pose_message(ByteSpan(good).first(187)).error(), PoseDecodeError::kTooShort);
  std::vector<std::uint8_t> longer(good.begin(), good.end());
  longer.push_back(0);
  EXPECT_EQ(decode_pose_message(longer).error(), PoseDecodeError::kTooLong);
  PoseMessageBytes bad = good;
  bad[0] = 'X';
  EXPECT_EQ(decode_pose_message(bad).error(), PoseDecodeError::kBadMagic);
  bad = good;
  bad[pose_offset::kVersion] = 2;
  EXPECT_EQ(decode_pose_message(bad).error(), PoseDecodeError::kUnsupportedVersion);
  // A status out of range with a valid checksum.
  bad = good;
  bad[pose_offset::kStatus] = 9;
  store_le<std::uint32_t>(bad, pose_offset::kChecksum,
                          crc32c(ByteSpan(bad).first(pose_offset::kChecksum)));
  EXPECT_EQ(decode_pose_message(bad).error(), PoseDecodeError::kBadStatus);
  EXPECT_EQ(decode_pose_message(ByteSpan{}).error(), PoseDecodeError::kTooShort);
}

}  // namespace
}  // namespace lins::pipeline

namespace lins::pipeline {
namespace {

// The status message (issue 17): round trip, every corrupted byte rejected, and a pose reader
// skips it (bad magic) instead of taking it for a pose.
TEST(StatusMessage, RoundTripAndPoseReadersSkipIt) {
  StatusMessage m;
  m.state = StreamState::kImuLost;
  m.sensors = kStatusSensorLidar;
  m.sequence = 4'000'000'123U;
  m.time = 1'700'000'000'123'456'789LL;
  m.imu_silent_ms = 1234;
  m.lidar_silent_ms = kSilentNever;
  m.imu_reconnects = 3;
  StatusMessageBytes b{};
  encode_status_message(m, b);
  const auto d = decode_status_message(ByteSpan(b));
  ASSERT_TRUE(d);
  EXPECT_EQ(d->state, m.state);
  EXPECT_EQ(d->sensors, m.sensors);
  EXPECT_EQ(d->sequence, m.sequence);
  EXPECT_EQ(d->time, m.time);
  EXPECT_EQ(d->imu_silent_ms, m.imu_silent_ms);
  EXPECT_EQ(d->lidar_silent_ms, m.lidar_silent_ms);
  EXPECT_EQ(d->imu_reconnects, 3);
  EXPECT_EQ(decode_pose_message(ByteSpan(b)).error(), PoseDecodeError::kTooShort);
  EXPECT_FALSE(looks_like_pose_message(ByteSpan(b)));
  for (std::size_t i = 0; i < b.size(); ++i) {
    StatusMessageBytes c = b;
    c[i] ^= 0x10;
    EXPECT_FALSE(decode_status_message(ByteSpan(c))) << "byte " << i;
  }
  PoseMessageBytes pose{};
  encode_pose_message(PoseMessage{}, pose);
  EXPECT_EQ(decode_status_message(ByteSpan(pose)).error(), PoseDecodeError::kTooLong);
}

}  // namespace
}  // namespace lins::pipeline
