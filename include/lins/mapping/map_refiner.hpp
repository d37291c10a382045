// The mapping module (map-refined odometry, MRO): refines each pure-odometry pose against a
// bounded local map of edge and planar features, then adds keyframe features to the map.
// A plain stage object: process(input) -> output; the daemon runs it on its own thread.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "lins/common/time.hpp"
#include "lins/mapping/keyframe_store.hpp"
#include "lins/mapping/loop_closer.hpp"
#include "lins/mapping/scan_to_map.hpp"
#include "lins/mapping/voxel_map.hpp"

namespace lins::mapping {

struct MapRefinerParams {
  VoxelMapParams edge_map{1.0F, 0.3F, 60'000};
  VoxelMapParams plane_map{1.0F, 0.3F, 150'000};
  ScanToMapParams matcher{.keep_tilt = true};  ///< roll, pitch come from the filter (gravity)
  LoopClosureParams loop{};
  std::uint32_t keyframe_capacity =
      3000;  ///< keyframes kept (oldest overwritten); map.pcd holds them
  std::uint32_t keyframe_max_edges = 150;
  std::uint32_t keyframe_max_planes = 800;
  std::uint32_t rebuild_keyframes = 60;   ///< recent keyframes re-inserted after a loop correction
  std::uint32_t max_match_edges = 400;    ///< features used for matching (evenly strided); all
  std::uint32_t max_match_planes = 1500;  ///< features still go into the map at keyframes
  float local_radius = 80.0F;             ///< m: local map voxels beyond this are evicted
  double keyframe_distance = 1.0;         ///< m travelled before features are added again
  double keyframe_angle = 0.15;           ///< rad turned before features are added again
  std::uint32_t evict_every = 10;         ///< scans between eviction passes
};

struct MappingInput {
  TimeNs time = 0;
  Eigen::Isometry3d odometry_pose = Eigen::Isometry3d::Identity();  ///< PO: body in world
  std::span<const Eigen::Vector3f> edges_body;  ///< deskewed, IMU body frame at `time`
  std::span<const Eigen::Vector3f> planes_body;
};

struct MappingOutput {
  TimeNs time = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();        ///< MRO: body in world
  Eigen::Isometry3d correction = Eigen::Isometry3d::Identity();  ///< pose * odometry_pose^-1
  bool refined = false;  ///< false: the odometry pose was propagated by the last correction
  bool keyframe = false;
  bool loop_closed = false;  ///< a loop closure corrected the map and this pose
  std::uint8_t degenerate_mask = 0;
  int iterations = 0;
  int edge_matches = 0;
  int plane_matches = 0;
  std::int64_t process_ns = 0;  ///< wall time of this call (not used in any result)
};

class MapRefiner {
 public:
  explicit MapRefiner(const MapRefinerParams& params);

  MappingOutput process(const MappingInput& in);

  /// Writes every stored keyframe's features as one binary PCD in the world frame, downsampled
  /// to `voxel` m. Allocates (not for the hot path). Returns the number of points written.
  std::uint64_t save_map(const std::filesystem::path& path, float voxel = 0.2F) const;

  [[nodiscard]] const VoxelMap& edge_map() const noexcept { return edges_; }
  [[nodiscard]] const VoxelMap& plane_map() const noexcept { return planes_; }
  [[nodiscard]] std::uint64_t keyframes() const noexcept { return keyframes_; }
  [[nodiscard]] const KeyframeStore& keyframe_store() const noexcept { return store_; }
  [[nodiscard]] std::uint64_t loop_closures() const noexcept { return loops_.closures(); }

 private:
  void insert_features(const Eigen::Isometry3d& pose, std::span<const Eigen::Vector3f> edges,
                       std::span<const Eigen::Vector3f> planes);
  void rebuild_local_map();
  [[nodiscard]] bool is_keyframe(const Eigen::Isometry3d& pose) const;

  MapRefinerParams params_;
  ScanToMapMatcher matcher_;
  VoxelMap edges_;
  VoxelMap planes_;
  std::vector<Eigen::Vector3f> match_edges_;  ///< strided subsets for the matcher (preallocated)
  std::vector<Eigen::Vector3f> match_planes_;
  KeyframeStore store_;
  LoopCloser loops_;
  Eigen::Isometry3d correction_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d last_keyframe_ = Eigen::Isometry3d::Identity();
  std::uint64_t scans_ = 0;
  std::uint64_t keyframes_ = 0;
};

}  // namespace lins::mapping

#include "lins/core/config.hpp"

namespace lins::mapping {

/// The refiner's parameters from the `mapping.*` configuration keys (others keep their defaults).
[[nodiscard]] MapRefinerParams params_from_config(const MappingConfig& c);

}  // namespace lins::mapping
