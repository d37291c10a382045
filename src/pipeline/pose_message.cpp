#include "lins/pipeline/pose_message.hpp"

#include <algorithm>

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

Expected<PoseMessage, PoseDecodeError> decode_pose_message(ByteSpan data) noexcept {
  namespace o = pose_offset;
  if (data.size() < kPoseMessageSize) return Unexpected{PoseDecodeError::kTooShort};
  if (data.size() > kPoseMessageSize) return Unexpected{PoseDecodeError::kTooLong};
  if (!looks_like_pose_message(data)) return Unexpected{PoseDecodeError::kBadMagic};
  if (data[o::kVersion] != kPoseProtocolVersion) {
    return Unexpected{PoseDecodeError::kUnsupportedVersion};
  }
  if (crc32c(data.first(o::kChecksum)) != load_le<std::uint32_t>(data, o::kChecksum)) {
    return Unexpected{PoseDecodeError::kBadChecksum};
  }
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

}  // namespace lins::pipeline
