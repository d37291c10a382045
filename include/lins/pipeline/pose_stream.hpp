// One output stream: its sink (UDP or serial), its encoder state (own sequence numbers), its
// rate decimator and its counters. Sends the linsd protocol (docs/pose-protocol.md) or MAVLink
// ODOMETRY + a HEARTBEAT once per second (docs/integration.md). Never blocks, never allocates
// after construction.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "lins/common/time.hpp"
#include "lins/pipeline/mavlink_odometry.hpp"
#include "lins/pipeline/pose_message.hpp"
#include "lins/pipeline/pose_sample.hpp"
#include "lins/pipeline/rate_decimator.hpp"
#include "lins/pipeline/stream_sink.hpp"

namespace lins::pipeline {

enum class PoseFormat : std::uint8_t { kLinsd, kMavlink };

/// "linsd" | "mavlink"; throws std::invalid_argument otherwise.
[[nodiscard]] PoseFormat parse_pose_format(const std::string& text);
[[nodiscard]] const char* to_string(PoseFormat f) noexcept;

struct StreamConfig {
  std::string destination = "127.0.0.1:9870";  ///< host:port (UDP), used when serial is empty
  std::string serial;                          ///< serial device ("" = UDP)
  std::uint32_t baud = 57600;                  ///< serial only
  PoseFormat format = PoseFormat::kLinsd;
  double rate_hz = 0.0;  ///< 0 = every pose; else decimated on the poses' timestamps
  std::uint8_t system_id = 1;
  std::uint8_t component_id = kMavCompIdVisualInertialOdometry;
  UdpSinkOptions udp;
};

struct StreamStats {
  std::uint64_t sent = 0;         ///< pose messages handed to the sink
  std::uint64_t decimated = 0;    ///< poses not due at this stream's rate (not a drop)
  std::uint64_t heartbeats = 0;   ///< MAVLink HEARTBEATs sent
  std::uint64_t status_sent = 0;  ///< status messages (no pose to send): LNSS or HEARTBEAT
  SinkStats sink;                 ///< drops: would_block, send_errors; serial partial writes
};

/// Bytes of one pose message on the wire: the linsd message or an untruncated ODOMETRY frame.
[[nodiscard]] std::size_t pose_message_bytes(PoseFormat f) noexcept;
/// Bytes per second a stream needs at `pose_rate_hz` (+ one HEARTBEAT per second for MAVLink).
[[nodiscard]] double stream_bytes_per_second(PoseFormat f, double pose_rate_hz) noexcept;

class PoseStream {
 public:
  /// Opens the sink; throws std::runtime_error / std::invalid_argument at start-up.
  explicit PoseStream(const StreamConfig& config);

  /// Sends `pose` when it is due at this stream's rate; `now` (steady clock, ns) paces the
  /// MAVLink heartbeat. True when a message was handed to the sink.
  bool publish(const PoseSample& pose, TimeNs now) noexcept;
  /// A HEARTBEAT when a second has passed since the last one (MAVLink only).
  void tick(TimeNs now) noexcept;
  /// No pose to send: a status message instead (linsd: LNSS with its own sequence counter;
  /// MAVLink: a HEARTBEAT, STANDBY before the first pose, CRITICAL once the IMU data was lost).
  bool publish_status(const StatusMessage& status, TimeNs now) noexcept;

  [[nodiscard]] StreamStats stats() const noexcept;
  [[nodiscard]] const StreamConfig& config() const noexcept { return config_; }
  [[nodiscard]] const StreamSink& sink() const noexcept { return sink_; }

 private:
  bool send_heartbeat(std::uint8_t system_status, TimeNs now) noexcept;
  [[nodiscard]] MavlinkHeader next_mavlink_header() noexcept {
    return MavlinkHeader{mav_sequence_++, config_.system_id, config_.component_id};
  }

  StreamConfig config_;
  StreamSink sink_;
  RateDecimator decimator_;
  std::uint32_t sequence_ = 0;         // linsd protocol sequence (poses sent on this stream)
  std::uint32_t status_sequence_ = 0;  // linsd status messages' own sequence
  std::uint8_t mav_sequence_ = 0;      // MAVLink per-link sequence (all messages)
  PoseStatus last_status_ = PoseStatus::kInitializing;
  TimeNs last_heartbeat_ = 0;
  bool heartbeat_sent_ = false;
  PoseMessageBytes pose_buffer_{};
  StatusMessageBytes status_buffer_{};
  std::array<std::uint8_t, kMavlinkMaxFrameSize> mav_buffer_{};
  StreamStats stats_;
};

}  // namespace lins::pipeline
