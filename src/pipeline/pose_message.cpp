#include "lins/pipeline/pose_message.hpp"

#include <algorithm>
#include <optional>

#include "lins/pipeline/crc.hpp"
#include "lins/pipeline/le_float.hpp"

namespace lins::pipeline {

const char* to_string(PoseDecodeError e) noexcept {
  switch (e) {
    case PoseDecodeError::kTooShort:
      return "too short";
    case PoseDecodeError::kTooLong:
      return "too long";
    case PoseDecodeError::kBadMagic:
      return "bad magic";
    case PoseDecodeError::kUnsupportedVersion:
      return "unsupported version";
    case PoseDecodeError::kBadChecksum:
      return "bad checksum";
    case PoseDecodeError::kBadStatus:
      return "bad status";
  }
  return "unknown";
}

void encode_pose_message(const PoseMessage& msg, PoseMessageBytes& out) noexcept {
  namespace o = pose_offset;
  const MutableByteSpan b(out);
  const PoseSample& p = msg.pose;
  std::copy(kPoseMagic.begin(), kPoseMagic.end(), out.begin());
  b[o::kVersion] = kPoseProtocolVersion;
  b[o::kStatus] = static_cast<std::uint8_t>(p.status);
  b[o::kFlags] = p.covariance_valid ? kPoseFlagCovarianceValid : 0;
  b[o::kResetCounter] = p.reset_counter;
  store_le<std::uint32_t>(b, o::kSequence, msg.sequence);
  store_le<std::int64_t>(b, o::kTimestamp, p.time);
  for (std::size_t i = 0; i < 3; ++i) store_le_f64(b, o::kPosition + 8 * i, p.position[i]);
  for (std::size_t i = 0; i < 4; ++i) store_le_f64(b, o::kOrientation + 8 * i, p.orientation[i]);
  for (std::size_t i = 0; i < 3; ++i) {
    store_le_f32(b, o::kVelocity + 4 * i, static_cast<float>(p.velocity[i]));
    store_le_f32(b, o::kAngularRate + 4 * i, static_cast<float>(p.angular_rate[i]));
  }
  for (std::size_t i = 0; i < 21; ++i) store_le_f32(b, o::kCovariance + 4 * i, p.covariance[i]);
  store_le<std::uint32_t>(b, o::kChecksum, crc32c(ByteSpan(out).first(o::kChecksum)));
}

bool looks_like_pose_message(ByteSpan data) noexcept {
  return data.size() >= kPoseMagic.size() &&
         std::equal(kPoseMagic.begin(), kPoseMagic.end(), data.begin());
}

namespace {

/// The checks both messages share: exact size, magic, version (byte 4), trailing CRC-32C.
std::optional<PoseDecodeError> check_envelope(ByteSpan data, std::size_t size,
                                              const std::array<std::uint8_t, 4>& magic) noexcept {
  if (data.size() < size) return PoseDecodeError::kTooShort;
  if (data.size() > size) return PoseDecodeError::kTooLong;
  if (!std::equal(magic.begin(), magic.end(), data.begin())) return PoseDecodeError::kBadMagic;
  if (data[pose_offset::kVersion] != kPoseProtocolVersion) {
    return PoseDecodeError::kUnsupportedVersion;
  }
  if (crc32c(data.first(size - 4)) != load_le<std::uint32_t>(data, size - 4)) {
    return PoseDecodeError::kBadChecksum;
  }
  return std::nullopt;
}

}  // namespace

Expected<PoseMessage, PoseDecodeError> decode_pose_message(ByteSpan data) noexcept {
  namespace o = pose_offset;
  static_assert(o::kChecksum == kPoseMessageSize - 4);
  if (const auto e = check_envelope(data, kPoseMessageSize, kPoseMagic)) return Unexpected{*e};
  if (data[o::kStatus] >= kPoseStatusCount) return Unexpected{PoseDecodeError::kBadStatus};
  PoseMessage msg;
  PoseSample& p = msg.pose;
  p.status = static_cast<PoseStatus>(data[o::kStatus]);
  p.covariance_valid = (data[o::kFlags] & kPoseFlagCovarianceValid) != 0;
  p.reset_counter = data[o::kResetCounter];
  msg.sequence = load_le<std::uint32_t>(data, o::kSequence);
  p.time = load_le<std::int64_t>(data, o::kTimestamp);
  for (std::size_t i = 0; i < 3; ++i) p.position[i] = load_le_f64(data, o::kPosition + 8 * i);
  for (std::size_t i = 0; i < 4; ++i) p.orientation[i] = load_le_f64(data, o::kOrientation + 8 * i);
  for (std::size_t i = 0; i < 3; ++i) {
    p.velocity[i] = load_le_f32(data, o::kVelocity + 4 * i);
    p.angular_rate[i] = load_le_f32(data, o::kAngularRate + 4 * i);
  }
  for (std::size_t i = 0; i < 21; ++i) p.covariance[i] = load_le_f32(data, o::kCovariance + 4 * i);
  return msg;
}

void encode_status_message(const StatusMessage& msg, StatusMessageBytes& out) noexcept {
  namespace o = status_offset;
  const MutableByteSpan b(out);
  std::copy(kStatusMagic.begin(), kStatusMagic.end(), out.begin());
  b[o::kVersion] = kPoseProtocolVersion;
  b[o::kState] = static_cast<std::uint8_t>(msg.state);
  b[o::kSensors] = msg.sensors;
  b[o::kImuReconnects] = msg.imu_reconnects;
  store_le<std::uint32_t>(b, o::kSequence, msg.sequence);
  store_le<std::int64_t>(b, o::kTimestamp, msg.time);
  store_le<std::uint32_t>(b, o::kImuSilent, msg.imu_silent_ms);
  store_le<std::uint32_t>(b, o::kLidarSilent, msg.lidar_silent_ms);
  store_le<std::uint32_t>(b, o::kChecksum, crc32c(ByteSpan(out).first(o::kChecksum)));
}

bool looks_like_status_message(ByteSpan data) noexcept {
  return data.size() >= kStatusMagic.size() &&
         std::equal(kStatusMagic.begin(), kStatusMagic.end(), data.begin());
}

Expected<StatusMessage, PoseDecodeError> decode_status_message(ByteSpan data) noexcept {
  namespace o = status_offset;
  static_assert(o::kChecksum == kStatusMessageSize - 4 && o::kVersion == pose_offset::kVersion);
  if (const auto e = check_envelope(data, kStatusMessageSize, kStatusMagic)) return Unexpected{*e};
  if (data[o::kState] >= kStreamStateCount) return Unexpected{PoseDecodeError::kBadStatus};
  StatusMessage m;
  m.state = static_cast<StreamState>(data[o::kState]);
  m.sensors = data[o::kSensors];
  m.sequence = load_le<std::uint32_t>(data, o::kSequence);
  m.time = load_le<std::int64_t>(data, o::kTimestamp);
  m.imu_silent_ms = load_le<std::uint32_t>(data, o::kImuSilent);
  m.lidar_silent_ms = load_le<std::uint32_t>(data, o::kLidarSilent);
  m.imu_reconnects = data[o::kImuReconnects];
  return m;
}

}  // namespace lins::pipeline
