// The output stage's publisher: every configured PoseStream (output.streams), created at
// start-up in a fixed set. Each pose goes to each stream at that stream's rate; a stream that
// cannot take a message drops and counts it and never delays the others.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "lins/pipeline/pose_stream.hpp"

namespace lins::pipeline {

struct PublisherConfig {
  std::vector<StreamConfig> streams;
};

/// Totals over every stream (per-stream figures: PosePublisher::streams()).
struct PublisherStats {
  std::uint64_t sent = 0;
  std::uint64_t heartbeats = 0;
  std::uint64_t status_sent = 0;
  std::uint64_t would_block = 0;
  std::uint64_t send_errors = 0;
  int last_errno = 0;
};

class PosePublisher {
 public:
  /// Opens every stream; throws std::runtime_error / std::invalid_argument naming the stream.
  explicit PosePublisher(const PublisherConfig& config);
  /// One stream (tests, tools).
  explicit PosePublisher(const StreamConfig& stream)
      : PosePublisher(PublisherConfig{std::vector<StreamConfig>{stream}}) {}

  /// Offers `pose` to every stream; true when at least one stream sent it.
  bool publish(const PoseSample& pose, TimeNs now) noexcept;
  void tick(TimeNs now) noexcept;
  bool publish_status(const StatusMessage& status, TimeNs now) noexcept;

  [[nodiscard]] PublisherStats stats() const noexcept;
  [[nodiscard]] std::size_t size() const noexcept { return streams_.size(); }
  [[nodiscard]] const PoseStream& stream(std::size_t i) const noexcept { return *streams_[i]; }

 private:
  std::vector<std::unique_ptr<PoseStream>> streams_;
};

}  // namespace lins::pipeline
