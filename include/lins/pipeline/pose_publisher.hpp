// Sends one UDP datagram per pose to output.destination (unicast or multicast), in the linsd
// protocol or as MAVLink ODOMETRY (+ a HEARTBEAT once per second). Non-blocking: a send that
// would block or fails is counted, never retried, never waited for.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "lins/common/time.hpp"
#include "lins/pipeline/mavlink_odometry.hpp"
#include "lins/pipeline/pose_message.hpp"
#include "lins/pipeline/pose_sample.hpp"
#include "lins/pipeline/udp_endpoint.hpp"

namespace lins::pipeline {

enum class PoseFormat : std::uint8_t { kLinsd, kMavlink };

/// "linsd" | "mavlink"; throws std::invalid_argument otherwise.
[[nodiscard]] PoseFormat parse_pose_format(const std::string& text);

struct PublisherConfig {
  std::string destination = "127.0.0.1:9870";
  PoseFormat format = PoseFormat::kLinsd;
  std::uint8_t system_id = 1;
  std::uint8_t component_id = kMavCompIdVisualInertialOdometry;
  int multicast_ttl = 1;
  bool multicast_loop = true;
};

struct PublisherStats {
  std::uint64_t sent = 0;         ///< pose datagrams handed to the kernel
  std::uint64_t heartbeats = 0;   ///< MAVLink HEARTBEATs sent
  std::uint64_t status_sent = 0;  ///< status datagrams (no pose to send): LNSS or HEARTBEAT
  std::uint64_t would_block = 0;  ///< dropped: socket buffer full (EAGAIN)
  std::uint64_t send_errors = 0;  ///< dropped: other send errors
  int last_errno = 0;
};

class PosePublisher {
 public:
  /// Opens the socket; throws std::runtime_error / std::invalid_argument at start-up.
  explicit PosePublisher(const PublisherConfig& config);
  ~PosePublisher();
  PosePublisher(const PosePublisher&) = delete;
  PosePublisher& operator=(const PosePublisher&) = delete;

  /// Encodes and sends one pose; `now` (steady clock, ns) paces the MAVLink heartbeat.
  bool publish(const PoseSample& pose, TimeNs now) noexcept;
  /// Sends a HEARTBEAT when a second has passed since the last one (MAVLink only).
  void tick(TimeNs now) noexcept;
  /// No pose to send: a status datagram instead (linsd: the LNSS message with its own sequence
  /// counter; MAVLink: a HEARTBEAT with system_status STANDBY before the first pose
  /// and with IMU data, CRITICAL once the IMU data was lost). `now` paces the 1 Hz heartbeat.
  bool publish_status(const StatusMessage& status, TimeNs now) noexcept;

  [[nodiscard]] const PublisherStats& stats() const noexcept { return stats_; }
  [[nodiscard]] const UdpEndpoint& endpoint() const noexcept { return endpoint_; }
  [[nodiscard]] PoseFormat format() const noexcept { return config_.format; }

 private:
  bool send(const std::uint8_t* data, std::size_t size) noexcept;
  bool send_heartbeat(std::uint8_t system_status, TimeNs now) noexcept;

  PublisherConfig config_;
  UdpEndpoint endpoint_;
  int fd_ = -1;
  std::uint32_t sequence_ = 0;         // linsd protocol sequence
  std::uint32_t status_sequence_ = 0;  // linsd status messages' own sequence
  std::uint8_t mav_sequence_ = 0;      // MAVLink per-link sequence (all messages)
  PoseStatus last_status_ = PoseStatus::kInitializing;
  TimeNs last_heartbeat_ = 0;
  bool heartbeat_sent_ = false;
  PoseMessageBytes pose_buffer_{};
  StatusMessageBytes status_buffer_{};
  std::array<std::uint8_t, kMavlinkMaxFrameSize> mav_buffer_{};
  PublisherStats stats_;
};

}  // namespace lins::pipeline
