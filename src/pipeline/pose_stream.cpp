#include "lins/pipeline/pose_stream.hpp"

#include <stdexcept>

namespace lins::pipeline {

static_assert(kMavlinkMaxFrameSize <= kMaxSinkFrame && kPoseMessageSize <= kMaxSinkFrame &&
                  kStatusMessageSize <= kMaxSinkFrame,
              "every message of a stream fits the sink's pending-rest buffer");

PoseFormat parse_pose_format(const std::string& text) {
  if (text == "linsd") return PoseFormat::kLinsd;
  if (text == "mavlink") return PoseFormat::kMavlink;
  throw std::invalid_argument("output format must be 'linsd' or 'mavlink', got '" + text + "'");
}

const char* to_string(PoseFormat f) noexcept {
  return f == PoseFormat::kMavlink ? "mavlink" : "linsd";
}

std::size_t pose_message_bytes(PoseFormat f) noexcept {
  return f == PoseFormat::kMavlink
             ? kMavlinkHeaderSize + odometry_offset::kSize + kMavlinkChecksumSize
             : kPoseMessageSize;
}

double stream_bytes_per_second(PoseFormat f, double pose_rate_hz) noexcept {
  const double heartbeat = f == PoseFormat::kMavlink
                               ? static_cast<double>(kMavlinkHeaderSize + kHeartbeatPayloadSize +
                                                     kMavlinkChecksumSize)
                               : 0.0;
  return static_cast<double>(pose_message_bytes(f)) * pose_rate_hz + heartbeat;
}

namespace {

StreamSink open_sink(const StreamConfig& c) {
  return c.serial.empty() ? StreamSink::udp(c.destination, c.udp)
                          : StreamSink::serial(c.serial, c.baud);
}

}  // namespace

PoseStream::PoseStream(const StreamConfig& config)
    : config_(config), sink_(open_sink(config)), decimator_(config.rate_hz) {}

bool PoseStream::publish(const PoseSample& pose, TimeNs now) noexcept {
  last_status_ = pose.status;
  tick(now);
  if (!decimator_.due(pose.time)) {
    ++stats_.decimated;
    return false;
  }
  bool ok = false;
  if (config_.format == PoseFormat::kLinsd) {
    encode_pose_message(PoseMessage{sequence_++, pose}, pose_buffer_);
    ok = sink_.send(pose_buffer_);
  } else {
    const std::size_t n =
        encode_mavlink_odometry(odometry_from_pose(pose), next_mavlink_header(), mav_buffer_);
    ok = sink_.send(ByteSpan(mav_buffer_.data(), n));
  }
  if (ok) ++stats_.sent;
  return ok;
}

void PoseStream::tick(TimeNs now) noexcept {
  if (config_.format != PoseFormat::kMavlink) return;
  if (heartbeat_sent_ && now - last_heartbeat_ < kNsPerSec) return;
  (void)send_heartbeat(mavlink_system_status(last_status_), now);
}

bool PoseStream::send_heartbeat(std::uint8_t system_status, TimeNs now) noexcept {
  heartbeat_sent_ = true;
  last_heartbeat_ = now;
  MavlinkHeartbeat hb;
  hb.system_status = system_status;
  const std::size_t n = encode_mavlink_heartbeat(hb, next_mavlink_header(), mav_buffer_);
  const bool ok = sink_.send(ByteSpan(mav_buffer_.data(), n));
  if (ok) ++stats_.heartbeats;
  return ok;
}

bool PoseStream::publish_status(const StatusMessage& status, TimeNs now) noexcept {
  bool ok = false;
  if (config_.format == PoseFormat::kLinsd) {
    StatusMessage m = status;
    m.sequence = status_sequence_++;  // its own counter: pose sequence numbers count poses
    encode_status_message(m, status_buffer_);
    ok = sink_.send(status_buffer_);
  } else {
    const bool lost = status.state == StreamState::kImuLost;
    ok = send_heartbeat(lost ? kMavStateCritical : kMavStateStandby, now);
  }
  if (ok) ++stats_.status_sent;
  return ok;
}

StreamStats PoseStream::stats() const noexcept {
  StreamStats s = stats_;
  s.sink = sink_.stats();
  return s;
}

}  // namespace lins::pipeline
