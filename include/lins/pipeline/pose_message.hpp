// The linsd pose datagram (docs/pose-protocol.md): 188 bytes, little-endian, CRC-32C.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "lins/common/bytes.hpp"
#include "lins/common/expected.hpp"
#include "lins/pipeline/pose_sample.hpp"

namespace lins::pipeline {

/// Byte offsets of the version-1 message (docs/pose-protocol.md has the table).
namespace pose_offset {
inline constexpr std::size_t kMagic = 0;         // 4 bytes "LNSP"
inline constexpr std::size_t kVersion = 4;       // u8
inline constexpr std::size_t kStatus = 5;        // u8 PoseStatus
inline constexpr std::size_t kFlags = 6;         // u8 bit 0: covariance valid
inline constexpr std::size_t kResetCounter = 7;  // u8
inline constexpr std::size_t kSequence = 8;      // u32
inline constexpr std::size_t kTimestamp = 12;    // i64 ns
inline constexpr std::size_t kPosition = 20;     // 3 x f64
inline constexpr std::size_t kOrientation = 44;  // 4 x f64 (w, x, y, z)
inline constexpr std::size_t kVelocity = 76;     // 3 x f32
inline constexpr std::size_t kAngularRate = 88;  // 3 x f32
inline constexpr std::size_t kCovariance = 100;  // 21 x f32
inline constexpr std::size_t kChecksum = 184;    // u32 CRC-32C of bytes [0, 184)
}  // namespace pose_offset

inline constexpr std::size_t kPoseMessageSize = 188;
inline constexpr std::uint8_t kPoseProtocolVersion = 1;
inline constexpr std::array<std::uint8_t, 4> kPoseMagic{'L', 'N', 'S', 'P'};
inline constexpr std::uint8_t kPoseFlagCovarianceValid = 0x01;

using PoseMessageBytes = std::array<std::uint8_t, kPoseMessageSize>;

struct PoseMessage {
  std::uint32_t sequence = 0;
  PoseSample pose;
};

enum class PoseDecodeError : std::uint8_t {
  kTooShort,            ///< fewer than 188 bytes
  kTooLong,             ///< more than 188 bytes (a version-1 datagram is exactly 188)
  kBadMagic,            ///< not "LNSP"
  kUnsupportedVersion,  ///< version != 1
  kBadChecksum,         ///< CRC-32C mismatch
  kBadStatus,           ///< status byte out of range
};

[[nodiscard]] const char* to_string(PoseDecodeError e) noexcept;

/// Writes one message; never fails, never allocates.
void encode_pose_message(const PoseMessage& msg, PoseMessageBytes& out) noexcept;

/// Validates length, magic, version and checksum, then decodes.
[[nodiscard]] Expected<PoseMessage, PoseDecodeError> decode_pose_message(ByteSpan data) noexcept;

/// True when the first bytes look like a linsd pose message (for format detection).
[[nodiscard]] bool looks_like_pose_message(ByteSpan data) noexcept;

// --- the status message (docs/pose-protocol.md, "Status message"): sent at 10 Hz while there
// is no pose to send (no IMU data, filter not initialised). Its own magic "LNSS", so a reader
// of pose messages rejects it as kBadMagic (skips it) and never takes it for a pose.
namespace status_offset {
inline constexpr std::size_t kMagic = 0;        // 4 bytes "LNSS"
inline constexpr std::size_t kVersion = 4;      // u8 1
inline constexpr std::size_t kState = 5;        // u8 StreamState
inline constexpr std::size_t kSensors = 6;      // u8 bit 0 IMU receiving, bit 1 lidar receiving
inline constexpr std::size_t kImuReconnects = 7;  // u8 serial reconnects of the IMU (saturating)
inline constexpr std::size_t kSequence = 8;     // u32, the status messages' own counter
inline constexpr std::size_t kTimestamp = 12;   // i64 ns, host CLOCK_REALTIME
inline constexpr std::size_t kImuSilent = 20;   // u32 ms since the last IMU sample
inline constexpr std::size_t kLidarSilent = 24; // u32 ms since the last lidar datagram
inline constexpr std::size_t kChecksum = 28;    // u32 CRC-32C of bytes [0, 28)
}  // namespace status_offset

inline constexpr std::size_t kStatusMessageSize = 32;
inline constexpr std::array<std::uint8_t, 4> kStatusMagic{'L', 'N', 'S', 'S'};
inline constexpr std::uint8_t kStatusSensorImu = 0x01;
inline constexpr std::uint8_t kStatusSensorLidar = 0x02;
inline constexpr std::uint32_t kSilentNever = 0xFFFFFFFFU;  ///< never received since the start

/// Why there is no pose (a pose goes out per IMU sample, so: no IMU data): 0 none since the
/// start, 1 the IMU data stopped.
enum class StreamState : std::uint8_t { kNoImuYet = 0, kImuLost = 1 };
inline constexpr std::uint8_t kStreamStateCount = 2;

struct StatusMessage {
  StreamState state = StreamState::kNoImuYet;
  std::uint8_t sensors = 0;  ///< kStatusSensorImu | kStatusSensorLidar
  std::uint32_t sequence = 0;
  TimeNs time = 0;
  std::uint32_t imu_silent_ms = kSilentNever;
  std::uint32_t lidar_silent_ms = kSilentNever;
  std::uint8_t imu_reconnects = 0;  ///< times the IMU's serial port was reopened, at most 255
};

using StatusMessageBytes = std::array<std::uint8_t, kStatusMessageSize>;

void encode_status_message(const StatusMessage& msg, StatusMessageBytes& out) noexcept;
/// Same rules as decode_pose_message (kBadStatus: state out of range).
[[nodiscard]] Expected<StatusMessage, PoseDecodeError> decode_status_message(
    ByteSpan data) noexcept;
[[nodiscard]] bool looks_like_status_message(ByteSpan data) noexcept;

}  // namespace lins::pipeline
