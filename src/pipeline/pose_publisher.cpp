#include "lins/pipeline/pose_publisher.hpp"

#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace lins::pipeline {

PoseFormat parse_pose_format(const std::string& text) {
  if (text == "linsd") return PoseFormat::kLinsd;
  if (text == "mavlink") return PoseFormat::kMavlink;
  throw std::invalid_argument("output.format must be 'linsd' or 'mavlink', got '" + text + "'");
}

namespace {

void set_multicast_options(int fd, const UdpEndpoint& ep, const PublisherConfig& c) {
  const int ttl = c.multicast_ttl;
  const int loop = c.multicast_loop ? 1 : 0;
  int rc = 0;
  if (ep.family == AF_INET) {
    rc |= setsockopt(fd, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl);
    rc |= setsockopt(fd, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop);
  } else {
    rc |= setsockopt(fd, IPPROTO_IPV6, IPV6_MULTICAST_HOPS, &ttl, sizeof ttl);
    rc |= setsockopt(fd, IPPROTO_IPV6, IPV6_MULTICAST_LOOP, &loop, sizeof loop);
  }
  if (rc != 0)
    throw std::runtime_error("cannot set multicast options: " + std::string(strerror(errno)));
}

}  // namespace

PosePublisher::PosePublisher(const PublisherConfig& config)
    : config_(config), endpoint_(resolve_udp_endpoint(config.destination)) {
  fd_ = ::socket(endpoint_.family, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error("cannot open UDP socket: " + std::string(strerror(errno)));
  try {
    if (endpoint_.multicast) set_multicast_options(fd_, endpoint_, config_);
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

PosePublisher::~PosePublisher() {
  if (fd_ >= 0) ::close(fd_);
}

bool PosePublisher::send(const std::uint8_t* data, std::size_t size) noexcept {
  const ssize_t n = ::sendto(fd_, data, size, MSG_DONTWAIT | MSG_NOSIGNAL, endpoint_.sockaddr_ptr(),
                             endpoint_.length);
  if (n == static_cast<ssize_t>(size)) return true;
  stats_.last_errno = n < 0 ? errno : EMSGSIZE;
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
    ++stats_.would_block;
  } else {
    ++stats_.send_errors;
  }
  return false;
}

bool PosePublisher::publish(const PoseSample& pose, TimeNs now) noexcept {
  last_status_ = pose.status;
  tick(now);
  bool ok = false;
  if (config_.format == PoseFormat::kLinsd) {
    encode_pose_message(PoseMessage{sequence_++, pose}, pose_buffer_);
    ok = send(pose_buffer_.data(), pose_buffer_.size());
  } else {
    const MavlinkHeader h{mav_sequence_++, config_.system_id, config_.component_id};
    const std::size_t n = encode_mavlink_odometry(odometry_from_pose(pose), h, mav_buffer_);
    ok = send(mav_buffer_.data(), n);
  }
  if (ok) ++stats_.sent;
  return ok;
}

void PosePublisher::tick(TimeNs now) noexcept {
  if (config_.format != PoseFormat::kMavlink) return;
  if (heartbeat_sent_ && now - last_heartbeat_ < kNsPerSec) return;
  (void)send_heartbeat(mavlink_system_status(last_status_), now);
}

bool PosePublisher::send_heartbeat(std::uint8_t system_status, TimeNs now) noexcept {
  heartbeat_sent_ = true;
  last_heartbeat_ = now;
  MavlinkHeartbeat hb;
  hb.system_status = system_status;
  const MavlinkHeader h{mav_sequence_++, config_.system_id, config_.component_id};
  const std::size_t n = encode_mavlink_heartbeat(hb, h, mav_buffer_);
  const bool ok = send(mav_buffer_.data(), n);
  if (ok) ++stats_.heartbeats;
  return ok;
}

bool PosePublisher::publish_status(const StatusMessage& status, TimeNs now) noexcept {
  bool ok = false;
  if (config_.format == PoseFormat::kLinsd) {
    StatusMessage m = status;
    m.sequence = status_sequence_++;  // its own counter: pose sequence numbers count poses
    encode_status_message(m, status_buffer_);
    ok = send(status_buffer_.data(), status_buffer_.size());
  } else {
    const bool lost = status.state == StreamState::kImuLost;
    ok = send_heartbeat(lost ? kMavStateCritical : kMavStateStandby, now);
  }
  if (ok) ++stats_.status_sent;
  return ok;
}

}  // namespace lins::pipeline
