// Trajectory accuracy the way the LINS paper and the field report it: end-point drift as % of
// distance (the paper's Table I, estimate anchored at the shared start pose), ATE RMSE after
// 4-DoF and SE(3) alignment, KITTI relative errors, and maximum errors.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "lins/trajectory/tum.hpp"

namespace lins::eval {

using trajectory::TumPose;

/// One estimated pose with the ground truth interpolated at its time.
struct PosePair {
  TimeNs time = 0;
  Eigen::Isometry3d gt = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d est = Eigen::Isometry3d::Identity();
};

/// Associates each estimate inside the GT time span with GT interpolated at its time (linear in
/// position, slerp in rotation). Estimates farther than `max_gap` from a GT sample on either side
/// are skipped. Returns an empty vector when nothing overlaps.
[[nodiscard]] std::vector<PosePair> associate(const std::vector<TumPose>& gt,
                                              const std::vector<TumPose>& est,
                                              TimeNs max_gap = kNsPerSec / 2);

struct RelativeError {
  double length_m = 0.0;
  std::size_t segments = 0;
  double translation_pct = 0.0;        ///< mean |t_err| / length * 100
  double rotation_deg_per_100m = 0.0;  ///< mean angle(R_err) / length, deg per 100 m
};

struct EvalResult {
  std::size_t pairs = 0;
  double duration_s = 0.0;
  double distance_m = 0.0;   ///< GT path length over the associated span
  double end_drift_m = 0.0;  ///< anchored at the start pose
  double end_drift_pct = 0.0;
  double end_yaw_drift_deg = 0.0;  ///< anchored heading error at the end
  double end_height_drift_m = 0.0;    ///< anchored, signed: estimate z - ground truth z at the end
  double end_height_drift_pct = 0.0;  ///< |end_height_drift_m| in % of distance
  double max_height_error_m = 0.0;    ///< anchored, largest |z error| over the run
  double ate_rmse_4dof_m = 0.0;
  double ate_rmse_se3_m = 0.0;
  double max_error_anchored_m = 0.0;
  double max_error_se3_m = 0.0;
  std::vector<RelativeError> relative;  ///< per segment length
  double rpe_translation_pct = 0.0;     ///< mean over all lengths' segments
  double rpe_rotation_deg_per_100m = 0.0;
};

/// Computes every metric; throws std::invalid_argument when `pairs` has fewer than 2 entries.
[[nodiscard]] EvalResult evaluate(const std::vector<PosePair>& pairs);

}  // namespace lins::eval
