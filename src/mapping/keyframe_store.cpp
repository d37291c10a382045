#include "lins/mapping/keyframe_store.hpp"

#include <algorithm>

namespace lins::mapping {

KeyframeStore::KeyframeStore(std::uint32_t capacity, std::uint32_t max_edges,
                             std::uint32_t max_planes)
    : max_edges_(max_edges),
      max_planes_(max_planes),
      frames_(std::max<std::uint32_t>(capacity, 1U)),
      edge_pts_(static_cast<std::size_t>(frames_.size()) * max_edges),
      plane_pts_(static_cast<std::size_t>(frames_.size()) * max_planes) {}

namespace {
std::uint32_t copy_strided(std::span<const Eigen::Vector3f> in, Eigen::Vector3f* out,
                           std::uint32_t cap) {
  if (cap == 0 || in.empty()) return 0;
  const std::size_t stride = (in.size() + cap - 1) / cap;
  std::uint32_t n = 0;
  for (std::size_t i = 0; i < in.size() && n < cap; i += stride) out[n++] = in[i];
  return n;
}
}  // namespace

void KeyframeStore::add(TimeNs time, const Eigen::Isometry3d& pose,
                        std::span<const Eigen::Vector3f> edges,
                        std::span<const Eigen::Vector3f> planes) {
  const auto cap = static_cast<std::uint32_t>(frames_.size());
  double distance = 0.0;
  if (size_ > 0) {
    const Keyframe& last = at(size_ - 1);
    distance = last.distance + (pose.translation() - last.pose.translation()).norm();
  }
  std::uint32_t s = 0;
  if (size_ == cap) {
    s = head_;
    head_ = (head_ + 1U) % cap;
  } else {
    s = slot(size_);
    ++size_;
  }
  Keyframe& k = frames_[s];
  k.time = time;
  k.pose = pose;
  k.distance = distance;
  k.n_edges =
      copy_strided(edges, edge_pts_.data() + static_cast<std::size_t>(s) * max_edges_, max_edges_);
  k.n_planes = copy_strided(planes, plane_pts_.data() + static_cast<std::size_t>(s) * max_planes_,
                            max_planes_);
  ++added_;
}

std::span<const Eigen::Vector3f> KeyframeStore::edges(std::uint32_t i) const {
  const std::uint32_t s = slot(i);
  return {edge_pts_.data() + static_cast<std::size_t>(s) * max_edges_, frames_[s].n_edges};
}

std::span<const Eigen::Vector3f> KeyframeStore::planes(std::uint32_t i) const {
  const std::uint32_t s = slot(i);
  return {plane_pts_.data() + static_cast<std::size_t>(s) * max_planes_, frames_[s].n_planes};
}

}  // namespace lins::mapping
