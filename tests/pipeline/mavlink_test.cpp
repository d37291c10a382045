// MAVLink v2 ODOMETRY / HEARTBEAT: CRC_EXTRA from the field lists, frame layout, truncation,
// frame conversion, and a cross-check against an independent decoder (node-mavlink).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "lins/pipeline/mavlink_odometry.hpp"
#include "node_mavlink.hpp"

namespace lins::pipeline {
namespace {

using Buffer = std::array<std::uint8_t, kMavlinkMaxFrameSize>;

PoseSample yawed_pose() {
  PoseSample p;
  p.time = 1'700'000'000'123'456'000;
  p.status = PoseStatus::kTracking;
  p.reset_counter = 3;
  p.position = {1.0, 2.0, 3.0};
  const double h = std::sqrt(0.5);
  p.orientation = {h, 0.0, 0.0, h};  // +90 deg yaw about z-up
  p.velocity = {0.0, 1.0, 0.0};      // world +y = body forward after the yaw
  p.angular_rate = {0.1, 0.2, 0.3};
  p.covariance_valid = true;
  for (int i = 0; i < 21; ++i)
    p.covariance[static_cast<std::size_t>(i)] = 0.01F * static_cast<float>(i + 1);
  return p;
}

TEST(MavlinkOdometry, X25CheckValueAndCrcExtra) {
  EXPECT_EQ(crc16_x25(std::string_view("123456789")), 0x6F91);
  EXPECT_EQ(mavlink_crc_extra("ODOMETRY", kOdometryWireFields), 91);
  EXPECT_EQ(mavlink_crc_extra("HEARTBEAT", kHeartbeatWireFields), 50);
  // Changing a field's array length or order must change CRC_EXTRA.
  auto fields = kOdometryWireFields;
  fields[4].array_length = 3;
  EXPECT_NE(mavlink_crc_extra("ODOMETRY", fields), 91);
}

TEST(MavlinkOdometry, OdometryFrameLayout) {
  Buffer buf{};
  const MavlinkHeader h{17, 1, kMavCompIdVisualInertialOdometry};
  const MavlinkOdometry o = odometry_from_pose(yawed_pose());
  const std::size_t n = encode_mavlink_odometry(o, h, buf);
  ASSERT_EQ(n, kMavlinkHeaderSize + odometry_offset::kSize + 2) << "quality != 0: not truncated";
  EXPECT_EQ(buf[0], 0xFD);
  EXPECT_EQ(buf[1], 233);
  EXPECT_EQ(buf[2], 0);
  EXPECT_EQ(buf[3], 0);
  EXPECT_EQ(buf[4], 17);
  EXPECT_EQ(buf[5], 1);
  EXPECT_EQ(buf[6], 197);
  EXPECT_EQ(buf[7], 331 & 0xFF);
  EXPECT_EQ(buf[8], 331 >> 8);
  EXPECT_EQ(buf[9], 0);
  const ByteSpan pl(buf.data() + 10, 233);
  EXPECT_EQ(load_le<std::uint64_t>(pl, 0), 1'700'000'000'123'456U);
  EXPECT_EQ(pl[228], kMavFrameLocalFrd);
  EXPECT_EQ(pl[229], kMavFrameBodyFrd);
  EXPECT_EQ(pl[230], 3);
  EXPECT_EQ(pl[231], kMavEstimatorTypeLidar);
  EXPECT_EQ(static_cast<std::int8_t>(pl[232]), 100);
  std::uint16_t crc = crc16_x25(ByteSpan(buf.data() + 1, 9 + 233));
  crc = crc16_x25_accumulate(91, crc);
  EXPECT_EQ(load_le<std::uint16_t>(buf, 10 + 233), crc);
  const auto frame = parse_mavlink_frame(ByteSpan(buf.data(), n));
  ASSERT_TRUE(frame.has_value()) << to_string(frame.error());
  EXPECT_EQ(frame->message_id, 331U);
  EXPECT_EQ(frame->frame_size, n);
}

TEST(MavlinkOdometry, TrailingZeroTruncationAndZeroExtension) {
  MavlinkOdometry o;
  o.time_usec = 5;
  o.estimator_type = 0;
  o.quality = 0;
  o.reset_counter = 0;
  Buffer buf{};
  const std::size_t n = encode_mavlink_odometry(o, MavlinkHeader{}, buf);
  EXPECT_EQ(buf[1], 230) << "child_frame_id is the last non-zero byte";
  EXPECT_EQ(n, 10U + 230U + 2U);
  const auto frame = parse_mavlink_frame(ByteSpan(buf.data(), n));
  ASSERT_TRUE(frame.has_value());
  const auto back = decode_odometry_payload(frame->payload);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->time_usec, 5U);
  EXPECT_EQ(back->quality, 0);
  EXPECT_EQ(back->child_frame_id, kMavFrameBodyFrd);
}

TEST(MavlinkOdometry, HeartbeatLayoutAndCorruptionRejected) {
  Buffer buf{};
  MavlinkHeartbeat hb;
  hb.system_status = kMavStateActive;
  const std::size_t n = encode_mavlink_heartbeat(hb, MavlinkHeader{4, 1, 197}, buf);
  ASSERT_EQ(n, 10U + 9U + 2U);
  EXPECT_EQ(buf[7] | buf[8] | buf[9], 0);
  EXPECT_EQ(buf[10 + 4], kMavTypeOnboardController);
  EXPECT_EQ(buf[10 + 5], kMavAutopilotInvalid);
  EXPECT_EQ(buf[10 + 7], kMavStateActive);
  EXPECT_EQ(buf[10 + 8], 3);
  for (std::size_t i = 1; i < n; ++i) {
    Buffer bad = buf;
    bad[i] ^= 0x01U;
    EXPECT_FALSE(parse_mavlink_frame(ByteSpan(bad.data(), n)).has_value()) << "byte " << i;
  }
  EXPECT_EQ(parse_mavlink_frame(ByteSpan(buf.data(), n - 1)).error(),
            MavlinkDecodeError::kTruncated);
}

TEST(MavlinkOdometry, FrameConversionToFrd) {
  const MavlinkOdometry o = odometry_from_pose(yawed_pose());
  EXPECT_FLOAT_EQ(o.position[0], 1.F);
  EXPECT_FLOAT_EQ(o.position[1], -2.F);
  EXPECT_FLOAT_EQ(o.position[2], -3.F);
  // +90 deg yaw (counter-clockwise, z up) is -90 deg about z down.
  EXPECT_NEAR(o.q[0], std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(o.q[3], -std::sqrt(0.5), 1e-6);
  // World +y velocity is straight ahead in the body frame.
  EXPECT_NEAR(o.velocity[0], 1.F, 1e-6);
  EXPECT_NEAR(o.velocity[1], 0.F, 1e-6);
  EXPECT_NEAR(o.velocity[2], 0.F, 1e-6);
  EXPECT_FLOAT_EQ(o.angular_rate[0], 0.1F);
  EXPECT_FLOAT_EQ(o.angular_rate[1], -0.2F);
  EXPECT_FLOAT_EQ(o.angular_rate[2], -0.3F);
  // (x, y) covariance changes sign, (x, x) and (y, z) do not.
  EXPECT_FLOAT_EQ(o.pose_covariance[upper_triangle_index(0, 0)], 0.01F);
  EXPECT_FLOAT_EQ(o.pose_covariance[upper_triangle_index(0, 1)], -0.02F);
  EXPECT_FLOAT_EQ(o.pose_covariance[upper_triangle_index(1, 2)], 0.08F);
  EXPECT_TRUE(std::isnan(o.velocity_covariance[0]));
  // And back.
  const PoseSample back = pose_from_odometry(o);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(back.position[i], yawed_pose().position[i], 1e-6);
    EXPECT_NEAR(back.velocity[i], yawed_pose().velocity[i], 1e-6);
  }
  EXPECT_NEAR(back.orientation[3], std::sqrt(0.5), 1e-6);
}

TEST(MavlinkOdometry, UnknownCovarianceAndQuality) {
  PoseSample p = yawed_pose();
  p.covariance_valid = false;
  p.status = PoseStatus::kReset;
  const MavlinkOdometry o = odometry_from_pose(p);
  EXPECT_TRUE(std::isnan(o.pose_covariance[0]));
  EXPECT_EQ(o.quality, 50) << "the pose after a reset is a valid estimate (reset_counter tells)";
  EXPECT_EQ(o.reset_counter, 3);
  // No estimate yet: -1 (failed), below any EKF2_EV_QMIN / VISO_QUAL_MIN (both 0 .. 100).
  EXPECT_EQ(mavlink_quality(PoseStatus::kInitializing), -1);
  EXPECT_EQ(mavlink_quality(PoseStatus::kTracking), 100);
  EXPECT_GT(mavlink_quality(PoseStatus::kDegraded), mavlink_quality(PoseStatus::kImuOnly));
  EXPECT_GT(mavlink_quality(PoseStatus::kImuOnly), 0);
  // And back: every status but kReset (sent as degraded) survives the round trip.
  for (const PoseStatus s : {PoseStatus::kTracking, PoseStatus::kDegraded, PoseStatus::kImuOnly,
                             PoseStatus::kInitializing}) {
    p.status = s;
    EXPECT_EQ(pose_from_odometry(odometry_from_pose(p)).status, s) << to_string(s);
  }
}

TEST(MavlinkOdometry, InitializingPoseHasUnknownCovarianceAndFailedQuality) {
  PoseSample p;  // what the output stage sends before the first estimate
  p.status = PoseStatus::kInitializing;
  const MavlinkOdometry o = odometry_from_pose(p);
  EXPECT_EQ(o.quality, -1);
  EXPECT_TRUE(std::isnan(o.pose_covariance[0]));
  EXPECT_TRUE(std::isnan(o.velocity_covariance[0]));
  EXPECT_EQ(o.frame_id, kMavFrameLocalFrd);
  EXPECT_EQ(o.child_frame_id, kMavFrameBodyFrd);
}

// ---- independent decoder ------------------------------------------------------------------
using test::json_numbers;

TEST(MavlinkOdometry, IndependentDecoderAgrees) {
  if (const std::string why = test::node_mavlink_missing(); !why.empty()) GTEST_SKIP() << why;
  const auto file = std::filesystem::temp_directory_path() / "pipeline_mavlink_frames.bin";
  std::ofstream os(file, std::ios::binary);
  Buffer buf{};
  std::size_t n = encode_mavlink_heartbeat(MavlinkHeartbeat{}, MavlinkHeader{0, 1, 197}, buf);
  os.write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(n));
  PoseSample p = yawed_pose();
  n = encode_mavlink_odometry(odometry_from_pose(p), MavlinkHeader{1, 1, 197}, buf);
  os.write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(n));
  p.covariance_valid = false;
  p.status = PoseStatus::kReset;
  n = encode_mavlink_odometry(odometry_from_pose(p), MavlinkHeader{2, 1, 197}, buf);
  os.write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(n));
  os.close();

  const std::vector<std::string> lines = test::node_mavlink_decode(file);
  ASSERT_EQ(lines.size(), 4U) << (lines.empty() ? std::string() : lines[0]);
  EXPECT_EQ(lines[3], "{\"invalid\":0}") << "every CRC accepted by node-mavlink";
  EXPECT_EQ(json_numbers(lines[0], "msgid"), std::vector<double>{0});
  EXPECT_EQ(json_numbers(lines[0], "type"), std::vector<double>{18});
  EXPECT_EQ(json_numbers(lines[0], "mavlink_version"), std::vector<double>{3});
  EXPECT_EQ(json_numbers(lines[1], "msgid"), std::vector<double>{331});
  EXPECT_EQ(json_numbers(lines[1], "seq"), std::vector<double>{1});
  EXPECT_EQ(json_numbers(lines[1], "time_usec"), std::vector<double>{1'700'000'000'123'456.0});
  EXPECT_EQ(json_numbers(lines[1], "frame_id"), std::vector<double>{20});
  EXPECT_EQ(json_numbers(lines[1], "child_frame_id"), std::vector<double>{12});
  EXPECT_EQ(json_numbers(lines[1], "reset_counter"), std::vector<double>{3});
  EXPECT_EQ(json_numbers(lines[1], "estimator_type"), std::vector<double>{7});
  EXPECT_EQ(json_numbers(lines[1], "quality"), std::vector<double>{100});
  EXPECT_EQ(json_numbers(lines[1], "y"), std::vector<double>{-2});
  const auto q = json_numbers(lines[1], "q");
  ASSERT_EQ(q.size(), 4U);
  EXPECT_NEAR(q[3], -std::sqrt(0.5), 1e-6);
  const auto cov = json_numbers(lines[1], "pose_covariance");
  ASSERT_EQ(cov.size(), 21U);
  EXPECT_NEAR(cov[1], -0.02, 1e-7);
  EXPECT_EQ(json_numbers(lines[2], "quality"), std::vector<double>{50});
  const auto cov2 = json_numbers(lines[2], "pose_covariance");
  ASSERT_FALSE(cov2.empty());
  EXPECT_TRUE(std::isnan(cov2[0]));
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace lins::pipeline
