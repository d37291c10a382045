// Keyframes of the mapping module: pose (body in world, corrected), time, travelled distance and
// a downsampled copy of their body-frame features, in storage allocated once at construction.
// When full, the oldest keyframe is overwritten (the map keeps a bounded history).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <vector>

#include "lins/common/time.hpp"

namespace lins::mapping {

struct Keyframe {
  TimeNs time = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double distance = 0.0;  ///< m travelled from the first keyframe to this one
  std::uint32_t n_edges = 0;
  std::uint32_t n_planes = 0;
};

class KeyframeStore {
 public:
  KeyframeStore(std::uint32_t capacity, std::uint32_t max_edges, std::uint32_t max_planes);

  /// Adds a keyframe, keeping every k-th feature so that at most max_edges / max_planes remain.
  void add(TimeNs time, const Eigen::Isometry3d& pose, std::span<const Eigen::Vector3f> edges,
           std::span<const Eigen::Vector3f> planes);

  /// Number of stored keyframes; index 0 is the oldest still stored.
  [[nodiscard]] std::uint32_t size() const noexcept { return size_; }
  [[nodiscard]] std::uint64_t total_added() const noexcept { return added_; }
  [[nodiscard]] Keyframe& at(std::uint32_t i) { return frames_[slot(i)]; }
  [[nodiscard]] const Keyframe& at(std::uint32_t i) const { return frames_[slot(i)]; }
  [[nodiscard]] std::span<const Eigen::Vector3f> edges(std::uint32_t i) const;
  [[nodiscard]] std::span<const Eigen::Vector3f> planes(std::uint32_t i) const;

 private:
  [[nodiscard]] std::uint32_t slot(std::uint32_t i) const noexcept {
    return (head_ + i) % static_cast<std::uint32_t>(frames_.size());
  }

  std::uint32_t max_edges_;
  std::uint32_t max_planes_;
  std::vector<Keyframe> frames_;
  std::vector<Eigen::Vector3f> edge_pts_;   ///< capacity x max_edges
  std::vector<Eigen::Vector3f> plane_pts_;  ///< capacity x max_planes
  std::uint32_t head_ = 0;
  std::uint32_t size_ = 0;
  std::uint64_t added_ = 0;
};

}  // namespace lins::mapping
