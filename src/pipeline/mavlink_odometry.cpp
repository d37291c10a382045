#include "lins/pipeline/mavlink_odometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lins/pipeline/le_float.hpp"

namespace lins::pipeline {
namespace {

using Vec3 = std::array<double, 3>;

/// Rotates v by the unit quaternion q = (w, x, y, z): v' = q v q*.
Vec3 rotate(const std::array<double, 4>& q, const Vec3& v, bool inverse) noexcept {
  const double w = q[0];
  const double s = inverse ? -1.0 : 1.0;
  const Vec3 u{s * q[1], s * q[2], s * q[3]};
  // t = 2 u x v; v' = v + w t + u x t
  const Vec3 t{2 * (u[1] * v[2] - u[2] * v[1]), 2 * (u[2] * v[0] - u[0] * v[2]),
               2 * (u[0] * v[1] - u[1] * v[0])};
  return {v[0] + w * t[0] + (u[1] * t[2] - u[2] * t[1]),
          v[1] + w * t[1] + (u[2] * t[0] - u[0] * t[2]),
          v[2] + w * t[2] + (u[0] * t[1] - u[1] * t[0])};
}

/// Signs of the z-up -> FRD change (pi about x) for the states x, y, z, roll, pitch, yaw.
constexpr std::array<float, 6> kFrdSign{1.F, -1.F, -1.F, 1.F, -1.F, -1.F};

std::array<float, 21> flip_covariance(const std::array<float, 21>& in) noexcept {
  std::array<float, 21> out{};
  for (int r = 0; r < 6; ++r) {
    for (int c = r; c < 6; ++c) {
      const auto k = static_cast<std::size_t>(upper_triangle_index(r, c));
      out[k] =
          kFrdSign[static_cast<std::size_t>(r)] * kFrdSign[static_cast<std::size_t>(c)] * in[k];
    }
  }
  return out;
}

void write_header(std::span<std::uint8_t, kMavlinkMaxFrameSize> out, std::size_t len,
                  const MavlinkHeader& h, std::uint32_t msgid) noexcept {
  out[0] = kMavlinkStxV2;
  out[1] = static_cast<std::uint8_t>(len);
  out[2] = 0;  // incompat_flags: unsigned
  out[3] = 0;  // compat_flags
  out[4] = h.sequence;
  out[5] = h.system_id;
  out[6] = h.component_id;
  out[7] = static_cast<std::uint8_t>(msgid & 0xFFU);
  out[8] = static_cast<std::uint8_t>((msgid >> 8U) & 0xFFU);
  out[9] = static_cast<std::uint8_t>((msgid >> 16U) & 0xFFU);
}

/// Truncates trailing zero bytes (MAVLink 2: at least one byte stays), writes header and CRC.
std::size_t finish_frame(std::span<std::uint8_t, kMavlinkMaxFrameSize> out, std::size_t full_len,
                         const MavlinkHeader& h, std::uint32_t msgid,
                         std::uint8_t crc_extra) noexcept {
  std::size_t len = full_len;
  while (len > 1 && out[kMavlinkHeaderSize + len - 1] == 0) --len;
  write_header(out, len, h, msgid);
  std::uint16_t crc = crc16_x25(ByteSpan(out.data() + 1, kMavlinkHeaderSize - 1 + len));
  crc = crc16_x25_accumulate(crc_extra, crc);
  store_le<std::uint16_t>(out, kMavlinkHeaderSize + len, crc);
  return kMavlinkHeaderSize + len + kMavlinkChecksumSize;
}

}  // namespace

std::int8_t mavlink_quality(PoseStatus status) noexcept {
  switch (status) {
    case PoseStatus::kTracking:
      return kQualityTracking;
    case PoseStatus::kDegraded:
    case PoseStatus::kReset:  // a fresh estimate after a jump: valid, with reset_counter bumped
      return kQualityDegraded;
    case PoseStatus::kImuOnly:
      return kQualityImuOnly;
    case PoseStatus::kInitializing:
      return kQualityFailed;  // no estimate yet: below every EKF2_EV_QMIN / VISO_QUAL_MIN
  }
  return kQualityFailed;
}

std::uint8_t mavlink_system_status(PoseStatus status) noexcept {
  switch (status) {
    case PoseStatus::kTracking:
      return kMavStateActive;
    case PoseStatus::kInitializing:
      return kMavStateStandby;
    case PoseStatus::kDegraded:
    case PoseStatus::kImuOnly:
    case PoseStatus::kReset:
      return kMavStateCritical;
  }
  return kMavStateStandby;
}

MavlinkOdometry odometry_from_pose(const PoseSample& p) noexcept {
  MavlinkOdometry o;
  o.time_usec = p.time > 0 ? static_cast<std::uint64_t>(p.time / kNsPerUs) : 0;
  o.position = {static_cast<float>(p.position[0]), static_cast<float>(-p.position[1]),
                static_cast<float>(-p.position[2])};
  const auto& q = p.orientation;
  o.q = {static_cast<float>(q[0]), static_cast<float>(q[1]), static_cast<float>(-q[2]),
         static_cast<float>(-q[3])};
  const Vec3 v_body = rotate(q, p.velocity, /*inverse=*/true);  // FLU body
  o.velocity = {static_cast<float>(v_body[0]), static_cast<float>(-v_body[1]),
                static_cast<float>(-v_body[2])};
  o.angular_rate = {static_cast<float>(p.angular_rate[0]), static_cast<float>(-p.angular_rate[1]),
                    static_cast<float>(-p.angular_rate[2])};
  if (p.covariance_valid) {
    o.pose_covariance = flip_covariance(p.covariance);
  } else {
    o.pose_covariance.fill(0.F);
    o.pose_covariance[0] = std::numeric_limits<float>::quiet_NaN();
  }
  o.velocity_covariance.fill(0.F);
  o.velocity_covariance[0] = std::numeric_limits<float>::quiet_NaN();  // not estimated here
  o.reset_counter = p.reset_counter;
  o.quality = mavlink_quality(p.status);
  return o;
}

PoseSample pose_from_odometry(const MavlinkOdometry& o) noexcept {
  PoseSample p;
  p.time = static_cast<TimeNs>(o.time_usec) * kNsPerUs;
  p.position = {o.position[0], -static_cast<double>(o.position[1]),
                -static_cast<double>(o.position[2])};
  p.orientation = {o.q[0], o.q[1], -static_cast<double>(o.q[2]), -static_cast<double>(o.q[3])};
  const Vec3 v_body{o.velocity[0], -static_cast<double>(o.velocity[1]),
                    -static_cast<double>(o.velocity[2])};
  p.velocity = rotate(p.orientation, v_body, /*inverse=*/false);
  p.angular_rate = {o.angular_rate[0], -static_cast<double>(o.angular_rate[1]),
                    -static_cast<double>(o.angular_rate[2])};
  p.covariance_valid = !std::isnan(o.pose_covariance[0]);
  if (p.covariance_valid) p.covariance = flip_covariance(o.pose_covariance);
  p.reset_counter = o.reset_counter;
  // kReset is sent as kQualityDegraded (the reset itself is the reset_counter step).
  p.status = o.quality >= kQualityTracking   ? PoseStatus::kTracking
             : o.quality >= kQualityDegraded ? PoseStatus::kDegraded
             : o.quality >= kQualityImuOnly  ? PoseStatus::kImuOnly
                                             : PoseStatus::kInitializing;
  return p;
}

std::size_t encode_mavlink_odometry(const MavlinkOdometry& o, const MavlinkHeader& header,
                                    std::span<std::uint8_t, kMavlinkMaxFrameSize> out) noexcept {
  namespace off = odometry_offset;
  const MutableByteSpan pl(out.data() + kMavlinkHeaderSize, off::kSize);
  store_le<std::uint64_t>(pl, off::kTimeUsec, o.time_usec);
  for (std::size_t i = 0; i < 3; ++i) {
    store_le_f32(pl, off::kX + 4 * i, o.position[i]);
    store_le_f32(pl, off::kVx + 4 * i, o.velocity[i]);
    store_le_f32(pl, off::kRollspeed + 4 * i, o.angular_rate[i]);
  }
  for (std::size_t i = 0; i < 4; ++i) store_le_f32(pl, off::kQ + 4 * i, o.q[i]);
  for (std::size_t i = 0; i < 21; ++i) {
    store_le_f32(pl, off::kPoseCovariance + 4 * i, o.pose_covariance[i]);
    store_le_f32(pl, off::kVelocityCovariance + 4 * i, o.velocity_covariance[i]);
  }
  pl[off::kFrameId] = o.frame_id;
  pl[off::kChildFrameId] = o.child_frame_id;
  pl[off::kResetCounter] = o.reset_counter;
  pl[off::kEstimatorType] = o.estimator_type;
  pl[off::kQuality] = static_cast<std::uint8_t>(o.quality);
  return finish_frame(out, off::kSize, header, kMavlinkMsgIdOdometry, kOdometryCrcExtra);
}

std::size_t encode_mavlink_heartbeat(const MavlinkHeartbeat& hb, const MavlinkHeader& header,
                                     std::span<std::uint8_t, kMavlinkMaxFrameSize> out) noexcept {
  const MutableByteSpan pl(out.data() + kMavlinkHeaderSize, kHeartbeatPayloadSize);
  store_le<std::uint32_t>(pl, 0, hb.custom_mode);
  pl[4] = hb.type;
  pl[5] = hb.autopilot;
  pl[6] = hb.base_mode;
  pl[7] = hb.system_status;
  pl[8] = hb.mavlink_version;
  return finish_frame(out, kHeartbeatPayloadSize, header, kMavlinkMsgIdHeartbeat,
                      kHeartbeatCrcExtra);
}

const char* to_string(MavlinkDecodeError e) noexcept {
  switch (e) {
    case MavlinkDecodeError::kTooShort:
      return "too short";
    case MavlinkDecodeError::kBadStx:
      return "not a MAVLink v2 frame";
    case MavlinkDecodeError::kTruncated:
      return "truncated frame";
    case MavlinkDecodeError::kUnknownMessage:
      return "unknown message id";
    case MavlinkDecodeError::kBadChecksum:
      return "bad checksum";
    case MavlinkDecodeError::kBadPayload:
      return "bad payload";
  }
  return "unknown";
}

Expected<MavlinkFrame, MavlinkDecodeError> parse_mavlink_frame(ByteSpan data) noexcept {
  if (data.size() < kMavlinkHeaderSize + kMavlinkChecksumSize) {
    return Unexpected{MavlinkDecodeError::kTooShort};
  }
  if (data[0] != kMavlinkStxV2) return Unexpected{MavlinkDecodeError::kBadStx};
  const std::size_t len = data[1];
  const bool signed_frame = (data[2] & kMavlinkIncompatSigned) != 0;
  const std::size_t size =
      kMavlinkHeaderSize + len + kMavlinkChecksumSize + (signed_frame ? kMavlinkSignatureSize : 0);
  if (data.size() < size) return Unexpected{MavlinkDecodeError::kTruncated};
  MavlinkFrame f;
  f.header = {data[4], data[5], data[6]};
  f.message_id = static_cast<std::uint32_t>(data[7]) | (static_cast<std::uint32_t>(data[8]) << 8U) |
                 (static_cast<std::uint32_t>(data[9]) << 16U);
  std::uint8_t extra = 0;
  if (f.message_id == kMavlinkMsgIdOdometry) {
    extra = kOdometryCrcExtra;
  } else if (f.message_id == kMavlinkMsgIdHeartbeat) {
    extra = kHeartbeatCrcExtra;
  } else {
    return Unexpected{MavlinkDecodeError::kUnknownMessage};
  }
  std::uint16_t crc = crc16_x25(data.subspan(1, kMavlinkHeaderSize - 1 + len));
  crc = crc16_x25_accumulate(extra, crc);
  if (crc != load_le<std::uint16_t>(data, kMavlinkHeaderSize + len)) {
    return Unexpected{MavlinkDecodeError::kBadChecksum};
  }
  f.payload = data.subspan(kMavlinkHeaderSize, len);
  f.frame_size = size;
  return f;
}

Expected<MavlinkOdometry, MavlinkDecodeError> decode_odometry_payload(ByteSpan payload) noexcept {
  namespace off = odometry_offset;
  if (payload.size() > off::kSize + 16) return Unexpected{MavlinkDecodeError::kBadPayload};
  std::array<std::uint8_t, off::kSize> full{};  // truncated trailing bytes are zeros
  std::copy_n(payload.begin(), std::min(payload.size(), full.size()), full.begin());
  const ByteSpan pl(full);
  MavlinkOdometry o;
  o.time_usec = load_le<std::uint64_t>(pl, off::kTimeUsec);
  for (std::size_t i = 0; i < 3; ++i) {
    o.position[i] = load_le_f32(pl, off::kX + 4 * i);
    o.velocity[i] = load_le_f32(pl, off::kVx + 4 * i);
    o.angular_rate[i] = load_le_f32(pl, off::kRollspeed + 4 * i);
  }
  for (std::size_t i = 0; i < 4; ++i) o.q[i] = load_le_f32(pl, off::kQ + 4 * i);
  for (std::size_t i = 0; i < 21; ++i) {
    o.pose_covariance[i] = load_le_f32(pl, off::kPoseCovariance + 4 * i);
    o.velocity_covariance[i] = load_le_f32(pl, off::kVelocityCovariance + 4 * i);
  }
  o.frame_id = pl[off::kFrameId];
  o.child_frame_id = pl[off::kChildFrameId];
  o.reset_counter = pl[off::kResetCounter];
  o.estimator_type = pl[off::kEstimatorType];
  o.quality = static_cast<std::int8_t>(pl[off::kQuality]);
  return o;
}

Expected<MavlinkHeartbeat, MavlinkDecodeError> decode_heartbeat_payload(ByteSpan payload) noexcept {
  std::array<std::uint8_t, kHeartbeatPayloadSize> full{};
  if (payload.size() > full.size()) return Unexpected{MavlinkDecodeError::kBadPayload};
  std::copy(payload.begin(), payload.end(), full.begin());
  MavlinkHeartbeat hb;
  hb.custom_mode = load_le<std::uint32_t>(full, 0);
  hb.type = full[4];
  hb.autopilot = full[5];
  hb.base_mode = full[6];
  hb.system_status = full[7];
  hb.mavlink_version = full[8];
  return hb;
}

}  // namespace lins::pipeline
