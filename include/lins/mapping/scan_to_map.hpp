// Scan-to-map registration (LOAM mapping style): point-to-line residuals for edge features and
// point-to-plane residuals for planar features against a VoxelMap each, solved by Gauss-Newton
// on SE(3) with Huber weights and degeneracy-aware solution remapping (Zhang et al., ICRA 2016).
// Correspondences (a line or plane per feature) are searched at the guess and searched again only
// when the pose has moved more than `reassociate_*` since; the GN steps in between reuse them.
// With `keep_tilt` the roll and pitch of the guess are kept (4-DoF: x, y, z, yaw): in LINS they
// are observable from gravity in the filter (paper Sec. IV), while a map of sparse ground rings
// lets them drift during accelerations.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <vector>

#include "lins/mapping/voxel_map.hpp"

namespace lins::mapping {

struct ScanToMapParams {
  int max_iterations = 6;                 ///< GN steps
  double converged_rotation = 1e-4;       ///< rad: stop when the update is smaller
  double converged_translation = 1e-3;    ///< m
  double reassociate_rotation = 0.005;    ///< rad moved since the last search: search again
  double reassociate_translation = 0.05;  ///< m
  float max_neighbour_dist = 1.0F;        ///< m: neighbours farther than this are not used
  float max_plane_fit_error = 0.1F;       ///< m: neighbours must lie this close to their plane
  float plane_flatness = 0.1F;            ///< max smallest / middle eigenvalue of a plane patch
  float edge_line_ratio = 3.0F;           ///< largest / second eigenvalue of an edge neighbourhood
  double huber_delta = 0.1;               ///< m
  double degenerate_eigenvalue = 50.0;    ///< information below this (per direction) is degenerate
  int min_correspondences = 30;
  bool keep_tilt = false;             ///< solve x, y, z, yaw only (roll, pitch of the guess)
  std::uint32_t max_features = 4096;  ///< edges + planes per call (buffer sized once)
};

struct ScanToMapResult {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< body in world after refinement
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Zero();  ///< [rot, trans]
  int iterations = 0;
  int searches = 0;  ///< correspondence searches (each one pass over the features)
  int edge_matches = 0;
  int plane_matches = 0;
  std::uint8_t degenerate_mask = 0;  ///< bit i: eigen-direction i (ascending) was degenerate
  bool ok = false;                   ///< enough correspondences and a finite solution
  double mean_abs_residual = 0.0;
};

class ScanToMapMatcher {
 public:
  explicit ScanToMapMatcher(const ScanToMapParams& params);

  /// Refines `guess` (body in world) using body-frame features against the two maps. At most
  /// `max_features` features are used (the first ones of each kind if there are more).
  [[nodiscard]] ScanToMapResult match(const Eigen::Isometry3d& guess,
                                      std::span<const Eigen::Vector3f> edges_body,
                                      std::span<const Eigen::Vector3f> planes_body,
                                      const VoxelMap& edge_map, const VoxelMap& plane_map);

 private:
  /// A feature's line (point a, unit direction u) or plane (unit normal u, offset d).
  struct Correspondence {
    Eigen::Vector3d p_body;
    Eigen::Vector3d a;
    Eigen::Vector3d u;
    double d = 0.0;
    bool edge = false;
  };
  struct Normal6 {
    Eigen::Matrix<double, 6, 6> jtj = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> jtr = Eigen::Matrix<double, 6, 1>::Zero();
    double abs_residual_sum = 0.0;
  };
  /// For each feature with kNeighbours map neighbours: f(p_body, p_world, neighbours), in
  /// feature order (the lookups pipelined by VoxelMap::nearest_each).
  template <typename F>
  void for_each_neighbourhood(const Eigen::Isometry3d& pose, std::span<const Eigen::Vector3f> pts,
                              const VoxelMap& map, F&& f);
  void search_edges(const Eigen::Isometry3d& pose, std::span<const Eigen::Vector3f> pts,
                    const VoxelMap& map);
  void search_planes(const Eigen::Isometry3d& pose, std::span<const Eigen::Vector3f> pts,
                     const VoxelMap& map);
  void accumulate(const Eigen::Isometry3d& pose, Normal6& acc) const;
  [[nodiscard]] Eigen::Matrix<double, 6, 1> solve(const Normal6& acc, const Eigen::Matrix3d& rot,
                                                  std::uint8_t& degenerate_mask) const;

  ScanToMapParams params_;
  std::vector<Correspondence> corr_;  ///< capacity max_features, never reallocated
  std::vector<Eigen::Vector3f> queries_;  ///< world-frame features of one search (max_features)
  int edges_ = 0;
  int planes_ = 0;
};

}  // namespace lins::mapping
