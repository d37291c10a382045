// Loop closure for the mapping module (optional by config): when the vehicle comes back within
// `search_radius` of a keyframe older than `min_age`, the current keyframe is registered against
// a submap of that old place (coarse-to-fine grid search over x, y, yaw, then scan-to-map
// refinement);
// an accepted loop is corrected over the keyframe chain in proportion to the distance travelled,
// which is the least-squares solution of a single-loop pose chain with uniform per-metre noise.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "lins/mapping/keyframe_store.hpp"
#include "lins/mapping/scan_to_map.hpp"
#include "lins/mapping/voxel_map.hpp"

namespace lins::mapping {

struct LoopClosureParams {
  bool enabled = false;
  double search_radius = 12.0;        ///< m: candidate keyframes within this of the current one
  double min_age = 30.0;              ///< s: a candidate must be at least this old
  double min_travel = 50.0;           ///< m travelled since the candidate
  double attempt_interval = 2.0;      ///< s between attempts
  int submap_half_width = 12;         ///< keyframes on each side of the candidate in the submap
  double coarse_range = 5.0;          ///< m: grid search half-width in x and y
  double coarse_step = 0.5;           ///< m
  double coarse_yaw_range = 0.10;     ///< rad
  double coarse_yaw_step = 0.025;     ///< rad
  int coarse_points = 250;            ///< query points used by the grid search
  float coarse_inlier_dist = 0.4F;    ///< m
  double min_inlier_ratio = 0.4;      ///< of the fine registration's query points
  double max_fine_residual = 0.08;    ///< m mean absolute residual
  int max_degenerate_directions = 0;  ///< weak directions would keep the coarse guess: reject
};

struct LoopResult {
  std::uint32_t candidate = 0;  ///< keyframe index of the old place
  std::uint32_t current = 0;    ///< keyframe index of the current one
  Eigen::Isometry3d corrected_pose = Eigen::Isometry3d::Identity();
  double inlier_ratio = 0.0;
};

/// What the last verification saw (for stats and tuning).
struct LoopAttempt {
  std::uint32_t candidate = 0;
  double inlier_ratio = 0.0;
  double mean_residual = 0.0;
  std::uint8_t degenerate_mask = 0;
  bool registration_ok = false;
  double coarse_shift = 0.0;  ///< m between the drifted guess and the coarse result
};

class LoopCloser {
 public:
  explicit LoopCloser(const LoopClosureParams& params);

  /// Tries to close a loop at the newest keyframe of `store`. Returns the verified loop or nullopt.
  std::optional<LoopResult> try_close(const KeyframeStore& store);

  /// Applies `loop` to the keyframe poses (distance-weighted along the chain) and returns the
  /// world correction at the current keyframe (corrected * old^-1).
  static Eigen::Isometry3d distribute(KeyframeStore& store, const LoopResult& loop);

  [[nodiscard]] std::uint64_t attempts() const noexcept { return attempts_; }
  [[nodiscard]] std::uint64_t closures() const noexcept { return closures_; }
  [[nodiscard]] const LoopAttempt& last_attempt() const noexcept { return last_; }

 private:
  [[nodiscard]] std::optional<std::uint32_t> find_candidate(const KeyframeStore& store) const;
  void build_submap(const KeyframeStore& store, std::uint32_t candidate);
  Eigen::Isometry3d coarse_search(const KeyframeStore& store, std::uint32_t current);
  /// Query points of the coarse search within inlier_dist of the submap at pose `cand`.
  int score(const Eigen::Isometry3d& cand, float inlier_dist);

  struct QueryPoint {
    Eigen::Vector3f p;
    bool plane;
  };

  LoopClosureParams params_;
  ScanToMapMatcher matcher_;
  VoxelMap submap_edges_;
  VoxelMap submap_planes_;
  std::vector<QueryPoint> coarse_query_;
  std::vector<Eigen::Vector3f> edge_query_;   ///< the strided coarse query points, by map
  std::vector<Eigen::Vector3f> plane_query_;
  std::vector<Eigen::Vector3f> query_world_;  ///< both, transformed by one candidate
  std::size_t n_edge_query_ = 0;
  std::size_t n_plane_query_ = 0;
  TimeNs last_attempt_ = 0;
  std::uint64_t attempts_ = 0;
  std::uint64_t closures_ = 0;
  LoopAttempt last_;
};

}  // namespace lins::mapping
