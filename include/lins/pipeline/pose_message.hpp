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

}  // namespace lins::pipeline
