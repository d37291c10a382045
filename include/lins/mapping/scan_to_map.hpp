// Scan-to-map registration (LOAM mapping style): point-to-line residuals for edge features and
// point-to-plane residuals for planar features against a VoxelMap each, solved by Gauss-Newton
// on SE(3) with Huber weights and degeneracy-aware solution remapping (Zhang et al., ICRA 2016).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <span>

#include "lins/mapping/voxel_map.hpp"

namespace lins::mapping {

struct ScanToMapParams {
  int max_iterations = 6;
  double converged_rotation = 1e-4;     ///< rad: stop when the update is smaller
  double converged_translation = 1e-3;  ///< m
  float max_neighbour_dist = 1.0F;      ///< m: neighbours farther than this are not used
  float max_plane_fit_error = 0.1F;     ///< m: neighbours must lie this close to their plane
  float edge_line_ratio = 3.0F;         ///< largest / second eigenvalue of an edge neighbourhood
  double huber_delta = 0.1;             ///< m
  double degenerate_eigenvalue = 50.0;  ///< information below this (per direction) is degenerate
  int min_correspondences = 30;
};

struct ScanToMapResult {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< body in world after refinement
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Zero();  ///< [rot, trans]
  int iterations = 0;
  int edge_matches = 0;
  int plane_matches = 0;
  std::uint8_t degenerate_mask = 0;  ///< bit i: eigen-direction i (ascending) was degenerate
  bool ok = false;                   ///< enough correspondences and a finite solution
  double mean_abs_residual = 0.0;
};

class ScanToMapMatcher {
 public:
  explicit ScanToMapMatcher(const ScanToMapParams& params) : params_(params) {}

  /// Refines `guess` (body in world) using body-frame features against the two maps.
  [[nodiscard]] ScanToMapResult match(const Eigen::Isometry3d& guess,
                                      std::span<const Eigen::Vector3f> edges_body,
                                      std::span<const Eigen::Vector3f> planes_body,
                                      const VoxelMap& edge_map, const VoxelMap& plane_map) const;

 private:
  struct Normal6 {
    Eigen::Matrix<double, 6, 6> jtj = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> jtr = Eigen::Matrix<double, 6, 1>::Zero();
    int edges = 0;
    int planes = 0;
    double abs_residual_sum = 0.0;
  };
  void add_residual(const Eigen::Vector3d& dir, double r, const Eigen::Vector3d& p_body,
                    const Eigen::Matrix3d& rot, Normal6& acc) const;
  void accumulate_edges(const Eigen::Isometry3d& pose, std::span<const Eigen::Vector3f> pts,
                        const VoxelMap& map, Normal6& acc) const;
  void accumulate_planes(const Eigen::Isometry3d& pose, std::span<const Eigen::Vector3f> pts,
                         const VoxelMap& map, Normal6& acc) const;

  ScanToMapParams params_;
};

}  // namespace lins::mapping
