// What the LIO stage reports per scan (pure odometry, PO).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "lins/common/time.hpp"
#include "lins/estimator/feature_types.hpp"
#include "lins/estimator/robocentric_state.hpp"

namespace lins::estimator {

enum class OdometryStatus : std::uint8_t {
  kInitializing,  ///< waiting for the IMU window; pose_valid only on the scan that initialized
  kTracking,      ///< lidar update applied in all directions
  kDegraded,      ///< not fully trusted: degenerate directions fell back to the IMU, lidar and
                  ///< IMU disagree, the scan is flagged suspect or unverified after a reset
                  ///< (published as PoseStatus::kDegraded)
  kReset,         ///< divergence detected: restarted from the last good state
};

enum class ResetReason : std::uint8_t {
  kNone,
  kNonFinite,        ///< NaN / Inf in the state or covariance
  kExcessiveMotion,  ///< speed or per-scan step beyond the limits
  kResidual,         ///< RMS residual beyond the limit after the update
  kCovariance,       ///< covariance diagonal beyond the limit
  kTimeOrder,        ///< scan end time not after the previous one (scan ignored)
  kInconsistent,     ///< lidar and IMU disagreed (NIS test) for inconsistent_reset_scans scans
};

struct StageTimings {  ///< steady_clock, ns; informational only (never affects results)
  std::int64_t extraction_ns = 0;
  std::int64_t propagation_ns = 0;
  std::int64_t update_ns = 0;
  std::int64_t deskew_ns = 0;
  std::int64_t composition_ns = 0;  ///< global pose, re-anchoring and the next scan's maps
  std::int64_t total_ns = 0;
  /// The LIO part (propagation + iterated update + deskew + composition).
  [[nodiscard]] std::int64_t lio_ns() const noexcept {
    return propagation_ns + update_ns + deskew_ns + composition_ns;
  }
};

struct FeatureCounts {
  std::uint32_t sharp = 0, less_sharp = 0, flat = 0, less_flat = 0;
  std::uint32_t edge_matches = 0, plane_matches = 0;  ///< correspondences at the last iteration
};

struct DegeneracyInfo {
  bool degenerate = false;
  std::uint8_t directions = 0;            ///< weak directions of [p, theta] (0..6)
  std::array<double, 6> eigenvalues{};    ///< lidar information eigenvalues, ascending
  Vec6 weakest_direction = Vec6::Zero();  ///< eigenvector of the smallest one, [p, theta]
};

struct OdometryResult {
  std::uint64_t sequence = 0;  ///< Scan::sequence
  /// The scan END time (Scan::end_time): the pose below is the IMU body at that time and the
  /// deskewed features are expressed in the lidar frame at that time. TUM output uses it.
  TimeNs time = 0;
  OdometryStatus status = OdometryStatus::kInitializing;
  ResetReason reset_reason = ResetReason::kNone;
  bool pose_valid = false;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< T_world_body (gravity-aligned world)
  Eigen::Isometry3d relative_pose = Eigen::Isometry3d::Identity();  ///< T_{b_k}^{b_{k+1}}
  Eigen::Isometry3d lidar_in_body = Eigen::Isometry3d::Identity();  ///< the extrinsic used
  Vec3 velocity = Vec3::Zero();                                     ///< world frame, m/s
  Vec3 accel_bias = Vec3::Zero();
  Vec3 gyro_bias = Vec3::Zero();
  Vec3 gravity_body = Vec3::Zero();         ///< g in the body frame at `time`
  Mat6 pose_covariance = Mat6::Zero();      ///< [p (world), theta (body)], accumulated
  Mat6 relative_covariance = Mat6::Zero();  ///< of the relative pose before re-anchoring
  std::uint32_t iterations = 0;
  bool converged = false;
  double rms_residual = 0.0;
  /// Lidar / IMU consistency: this scan's update NIS, the windowed mean NIS per degree of
  /// freedom, and whether that mean is beyond estimator.filter.max_mean_nis (status degraded).
  double nis = 0.0;
  double mean_nis = 0.0;
  bool inconsistent = false;
  FeatureCounts features;
  StageTimings timings;
  DegeneracyInfo degeneracy;
  /// This scan's features deskewed into the lidar frame at `time` (for the mapping stage):
  /// less_sharp / less_flat with the updated motion, sharp / flat with the IMU prior.
  /// Points to estimator storage: valid until the next process_scan().
  const FeatureSet* deskewed = nullptr;
};

}  // namespace lins::estimator
