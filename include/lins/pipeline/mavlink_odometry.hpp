// MAVLink v2 framing of ODOMETRY (#331) and HEARTBEAT (#0), written from the MAVLink
// specification (serialization, CRC_EXTRA) and common.xml / minimal.xml. No generated code.
//
// Frame: STX 0xFD | len | incompat | compat | seq | sysid | compid | msgid (24 bit LE) |
//        payload (len bytes, trailing zeros truncated) | CRC-16/MCRF4XX (LE) over bytes 1..
//        plus the message's CRC_EXTRA.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "lins/common/bytes.hpp"
#include "lins/common/expected.hpp"
#include "lins/pipeline/crc.hpp"
#include "lins/pipeline/pose_sample.hpp"

namespace lins::pipeline {

inline constexpr std::uint8_t kMavlinkStxV2 = 0xFD;
inline constexpr std::size_t kMavlinkHeaderSize = 10;
inline constexpr std::size_t kMavlinkChecksumSize = 2;
inline constexpr std::size_t kMavlinkSignatureSize = 13;
inline constexpr std::uint8_t kMavlinkIncompatSigned = 0x01;
inline constexpr std::size_t kMavlinkMaxFrameSize =
    kMavlinkHeaderSize + 255 + kMavlinkChecksumSize + kMavlinkSignatureSize;

inline constexpr std::uint32_t kMavlinkMsgIdHeartbeat = 0;
inline constexpr std::uint32_t kMavlinkMsgIdOdometry = 331;

// Enum values from common.xml / minimal.xml.
inline constexpr std::uint8_t kMavFrameBodyFrd = 12;
inline constexpr std::uint8_t kMavFrameLocalFrd = 20;
inline constexpr std::uint8_t kMavEstimatorTypeLidar = 7;
inline constexpr std::uint8_t kMavTypeOnboardController = 18;
inline constexpr std::uint8_t kMavAutopilotInvalid = 8;
inline constexpr std::uint8_t kMavStateStandby = 3;
inline constexpr std::uint8_t kMavStateActive = 4;
inline constexpr std::uint8_t kMavStateCritical = 5;
inline constexpr std::uint8_t kMavCompIdVisualInertialOdometry = 197;

/// A message field as the CRC_EXTRA computation sees it (base type, name, array length or 0).
struct MavlinkField {
  std::string_view type;
  std::string_view name;
  std::uint8_t array_length = 0;
};

/// CRC_EXTRA per the MAVLink serialization spec: X.25 CRC over "NAME " and, for each
/// non-extension field in wire order, "type " "name " and (arrays only) the length byte;
/// the result is the CRC's low byte xor its high byte.
[[nodiscard]] constexpr std::uint8_t mavlink_crc_extra(std::string_view message_name,
                                                       std::span<const MavlinkField> fields) {
  std::uint16_t crc = crc16_x25(message_name);
  crc = crc16_x25(std::string_view(" "), crc);
  for (const MavlinkField& f : fields) {
    crc = crc16_x25(f.type, crc);
    crc = crc16_x25(std::string_view(" "), crc);
    crc = crc16_x25(f.name, crc);
    crc = crc16_x25(std::string_view(" "), crc);
    if (f.array_length != 0) crc = crc16_x25_accumulate(f.array_length, crc);
  }
  return static_cast<std::uint8_t>((crc & 0xFFU) ^ (crc >> 8U));
}

/// ODOMETRY base fields in wire order (sorted by type size, stable; extensions excluded).
inline constexpr std::array<MavlinkField, 15> kOdometryWireFields{{
    {"uint64_t", "time_usec", 0},
    {"float", "x", 0},
    {"float", "y", 0},
    {"float", "z", 0},
    {"float", "q", 4},
    {"float", "vx", 0},
    {"float", "vy", 0},
    {"float", "vz", 0},
    {"float", "rollspeed", 0},
    {"float", "pitchspeed", 0},
    {"float", "yawspeed", 0},
    {"float", "pose_covariance", 21},
    {"float", "velocity_covariance", 21},
    {"uint8_t", "frame_id", 0},
    {"uint8_t", "child_frame_id", 0},
}};
/// HEARTBEAT fields in wire order (mavlink_version's type uint8_t_mavlink_version counts as
/// uint8_t).
inline constexpr std::array<MavlinkField, 6> kHeartbeatWireFields{{
    {"uint32_t", "custom_mode", 0},
    {"uint8_t", "type", 0},
    {"uint8_t", "autopilot", 0},
    {"uint8_t", "base_mode", 0},
    {"uint8_t", "system_status", 0},
    {"uint8_t", "mavlink_version", 0},
}};

inline constexpr std::uint8_t kOdometryCrcExtra = 91;   // published value (common.xml generators)
inline constexpr std::uint8_t kHeartbeatCrcExtra = 50;  // published value
static_assert(mavlink_crc_extra("ODOMETRY", kOdometryWireFields) == kOdometryCrcExtra);
static_assert(mavlink_crc_extra("HEARTBEAT", kHeartbeatWireFields) == kHeartbeatCrcExtra);

/// ODOMETRY payload offsets (233 bytes untruncated; reset_counter and later are extensions).
namespace odometry_offset {
inline constexpr std::size_t kTimeUsec = 0;
inline constexpr std::size_t kX = 8;
inline constexpr std::size_t kQ = 20;
inline constexpr std::size_t kVx = 36;
inline constexpr std::size_t kRollspeed = 48;
inline constexpr std::size_t kPoseCovariance = 60;
inline constexpr std::size_t kVelocityCovariance = 144;
inline constexpr std::size_t kFrameId = 228;
inline constexpr std::size_t kChildFrameId = 229;
inline constexpr std::size_t kResetCounter = 230;
inline constexpr std::size_t kEstimatorType = 231;
inline constexpr std::size_t kQuality = 232;
inline constexpr std::size_t kSize = 233;
}  // namespace odometry_offset
inline constexpr std::size_t kHeartbeatPayloadSize = 9;

/// ODOMETRY as sent: MAVLink frames (FRD), float32.
struct MavlinkOdometry {
  /// us since the UNIX epoch on the run clock: the time of the IMU sample the pose is for
  /// (not the send time; docs/integration.md "Time and delay").
  std::uint64_t time_usec = 0;
  std::array<float, 3> position{};      ///< x, y, z in frame_id
  std::array<float, 4> q{1, 0, 0, 0};   ///< w, x, y, z: frame_id <- child_frame_id
  std::array<float, 3> velocity{};      ///< in child_frame_id
  std::array<float, 3> angular_rate{};  ///< rollspeed, pitchspeed, yawspeed (child frame)
  std::array<float, 21> pose_covariance{};
  std::array<float, 21> velocity_covariance{};
  std::uint8_t frame_id = kMavFrameLocalFrd;
  std::uint8_t child_frame_id = kMavFrameBodyFrd;
  std::uint8_t reset_counter = 0;  ///< +1 on every jump of the estimate (filter reset, snap)
  std::uint8_t estimator_type = kMavEstimatorTypeLidar;
  std::int8_t quality = 0;
};

struct MavlinkHeartbeat {
  std::uint32_t custom_mode = 0;
  std::uint8_t type = kMavTypeOnboardController;
  std::uint8_t autopilot = kMavAutopilotInvalid;
  std::uint8_t base_mode = 0;
  std::uint8_t system_status = kMavStateActive;
  std::uint8_t mavlink_version = 3;
};

struct MavlinkHeader {
  std::uint8_t sequence = 0;
  std::uint8_t system_id = 1;
  std::uint8_t component_id = kMavCompIdVisualInertialOdometry;
};

/// ODOMETRY.quality (common.xml: -1 failed, 0 unknown, 1 worst .. 100 best).
inline constexpr std::int8_t kQualityTracking = 100;
inline constexpr std::int8_t kQualityDegraded = 50;
inline constexpr std::int8_t kQualityImuOnly = 10;
inline constexpr std::int8_t kQualityFailed = -1;
/// quality from tracking status: tracking 100; degraded and the one pose after a reset 50 (the
/// reset is told by reset_counter); IMU-only 10; initializing -1 (failed: no estimate yet, so
/// ArduPilot and PX4 ignore it at any minimum-quality setting).
[[nodiscard]] std::int8_t mavlink_quality(PoseStatus status) noexcept;
/// Heartbeat system_status from tracking status.
[[nodiscard]] std::uint8_t mavlink_system_status(PoseStatus status) noexcept;

/// Internal z-up frames (world gravity-aligned, body FLU) -> LOCAL_FRD / BODY_FRD: a rotation of
/// pi about x on both sides (y and z negated).
[[nodiscard]] MavlinkOdometry odometry_from_pose(const PoseSample& pose) noexcept;
/// The inverse (for listeners that write TUM in the internal frames).
[[nodiscard]] PoseSample pose_from_odometry(const MavlinkOdometry& odom) noexcept;

/// Frame writers: return the frame size written into `out` (which must hold
/// kMavlinkMaxFrameSize bytes).
std::size_t encode_mavlink_odometry(const MavlinkOdometry& odom, const MavlinkHeader& header,
                                    std::span<std::uint8_t, kMavlinkMaxFrameSize> out) noexcept;
std::size_t encode_mavlink_heartbeat(const MavlinkHeartbeat& hb, const MavlinkHeader& header,
                                     std::span<std::uint8_t, kMavlinkMaxFrameSize> out) noexcept;

enum class MavlinkDecodeError : std::uint8_t {
  kTooShort,
  kBadStx,
  kTruncated,
  kUnknownMessage,
  kBadChecksum,
  kBadPayload,
};
[[nodiscard]] const char* to_string(MavlinkDecodeError e) noexcept;

struct MavlinkFrame {
  MavlinkHeader header;
  std::uint32_t message_id = 0;
  ByteSpan payload;  ///< as transmitted (possibly truncated); view into the input
  std::size_t frame_size = 0;
};

/// Parses one v2 frame at the start of `data` (only ODOMETRY and HEARTBEAT CRCs are known).
[[nodiscard]] Expected<MavlinkFrame, MavlinkDecodeError> parse_mavlink_frame(
    ByteSpan data) noexcept;
[[nodiscard]] Expected<MavlinkOdometry, MavlinkDecodeError> decode_odometry_payload(
    ByteSpan payload) noexcept;
[[nodiscard]] Expected<MavlinkHeartbeat, MavlinkDecodeError> decode_heartbeat_payload(
    ByteSpan payload) noexcept;

}  // namespace lins::pipeline
