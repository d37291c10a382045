#include "lins/pipeline/pose_publisher.hpp"

#include <stdexcept>
#include <string>

namespace lins::pipeline {

PosePublisher::PosePublisher(const PublisherConfig& config) {
  streams_.reserve(config.streams.size());
  for (std::size_t i = 0; i < config.streams.size(); ++i) {
    try {
      streams_.push_back(std::make_unique<PoseStream>(config.streams[i]));
    } catch (const std::exception& e) {
      throw std::runtime_error("output stream " + std::to_string(i) + ": " + e.what());
    }
  }
}

bool PosePublisher::publish(const PoseSample& pose, TimeNs now) noexcept {
  bool any = false;
  for (auto& s : streams_) any = s->publish(pose, now) || any;
  return any;
}

void PosePublisher::tick(TimeNs now) noexcept {
  for (auto& s : streams_) s->tick(now);
}

bool PosePublisher::publish_status(const StatusMessage& status, TimeNs now) noexcept {
  bool any = false;
  for (auto& s : streams_) any = s->publish_status(status, now) || any;
  return any;
}

PublisherStats PosePublisher::stats() const noexcept {
  PublisherStats t;
  for (const auto& s : streams_) {
    const StreamStats st = s->stats();
    t.sent += st.sent;
    t.heartbeats += st.heartbeats;
    t.status_sent += st.status_sent;
    t.would_block += st.sink.would_block;
    t.send_errors += st.sink.send_errors;
    if (st.sink.last_errno != 0) t.last_errno = st.sink.last_errno;
  }
  return t;
}

}  // namespace lins::pipeline
