// The LIO stage (Sect. III-B/C): IMU samples in, scans in, pure odometry out. A plain object,
// no threads; everything it needs is allocated in the constructor.
//
// Contract: IMU samples arrive in time order; all samples up to (and ideally one past) a scan's
// end time are delivered before process_scan() for that scan. The state is propagated to the
// scan end time exactly, interpolating the IMU reading at the boundary.
#pragma once

#include <cstdint>
#include <optional>

#include "lins/common/imu_types.hpp"
#include "lins/common/lidar_types.hpp"
#include "lins/common/scan.hpp"
#include "lins/core/config.hpp"
#include "lins/estimator/consistency_monitor.hpp"
#include "lins/estimator/deskew.hpp"
#include "lins/estimator/estimator_params.hpp"
#include "lins/estimator/feature_extractor.hpp"
#include "lins/estimator/feature_voxel_map.hpp"
#include "lins/estimator/odometry_result.hpp"
#include "lins/estimator/robocentric_ieskf.hpp"
#include "lins/nav/imu_ring.hpp"

namespace lins::estimator {

struct EstimatorCounters {
  std::uint64_t scans = 0;
  std::uint64_t imu_samples = 0;
  std::uint64_t imu_nonfinite = 0;     ///< dropped: NaN / Inf
  std::uint64_t imu_out_of_order = 0;  ///< dropped: time not after the previous sample
  std::uint64_t imu_overflow = 0;      ///< dropped: ring full (no scans for too long)
  std::uint64_t imu_gaps = 0;          ///< intervals longer than max_imu_gap_s
  std::uint64_t imu_missing_end = 0;   ///< scans whose end was past the last IMU sample (held)
  std::uint64_t degenerate_scans = 0;  ///< includes the inconsistent ones
  std::uint64_t inconsistent_scans = 0;  ///< lidar and IMU disagree over the window (degraded)
  std::uint64_t insufficient_scans = 0;  ///< too few correspondences: IMU only
  std::uint64_t resets = 0;
  std::uint64_t inconsistency_resets = 0;  ///< of the resets: inconsistent_reset_scans in a row
  std::uint64_t nonfinite_resets = 0;  ///< of the resets: NaN / inf in the state, covariance or pose
  std::uint64_t unverified_scans = 0;  ///< after a reset, while the NIS test settles: degraded
  std::uint64_t flagged_scans = 0;     ///< scans the front end flagged (Scan::suspect): degraded
  std::uint64_t rejected_scans = 0;  ///< time order violations
};

/// Builds the extrinsic from config (translation + quaternion [x, y, z, w] of lidar in IMU).
[[nodiscard]] LidarExtrinsic extrinsic_from_config(const ExtrinsicConfig& c);
[[nodiscard]] ImuNoiseDensity noise_from_config(const ImuNoise& n);

class LidarInertialOdometry {
 public:
  LidarInertialOdometry(const ExtrinsicConfig& extrinsic, const ImuNoise& noise,
                        const LidarGeometry& geometry, const EstimatorParams& params = {});
  /// From the run configuration: extrinsic, IMU noise and the estimator.* keys.
  LidarInertialOdometry(const Config& config, const LidarGeometry& geometry);

  void process_imu(const ImuSample& sample);
  OdometryResult process_scan(const Scan& scan);

  [[nodiscard]] bool initialized() const noexcept { return initialized_; }
  [[nodiscard]] const EstimatorCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] const FeatureStats& feature_stats() const noexcept { return extractor_.stats(); }
  [[nodiscard]] const EstimatorParams& params() const noexcept { return params_; }

 private:
  OdometryResult try_initialize(const Scan& scan, OdometryResult& result);
  void propagate_to(TimeNs t_end);
  void step_imu(const ImuReading& next, TimeNs t_next);
  [[nodiscard]] ResetReason check_divergence(const UpdateReport& report) const;
  void reset_to_consistent_biases(TimeNs dt_ns);
  void reset_to_last_good(TimeNs dt_ns);
  [[nodiscard]] StateCov reset_covariance(TimeNs dt_ns) const;
  void deskew_features(const Scan& scan, bool corrected);
  void compose_and_reanchor(OdometryResult& result);
  /// The lidar update of the published covariance, when the scan is trusted (issue 17).
  void update_published_covariance(const Scan& scan, const OdometryResult& result);
  /// Composition with a non-finite result (never expected): the world pose and covariance of
  /// the previous scan are kept and the scan is reported as a non-finite reset.
  void guard_world_pose(const Eigen::Isometry3d& before, const Mat6& cov_before,
                        OdometryResult& result);
  /// Tracking only when nothing argues against it: a flagged scan (rejected packets) or one of
  /// the consistency_window scans after a reset (untested by the NIS monitor) is degraded.
  void downgrade_unverified(const Scan& scan, OdometryResult& result);
  void prepare_next_maps();
  void fill_result(OdometryResult& result) const;

  EstimatorParams params_;
  LidarExtrinsic extrinsic_;
  FeatureExtractor extractor_;
  RobocentricIeskf filter_;
  Deskewer deskewer_;
  nav::ImuRing imu_;
  FeatureSet raw_;       ///< current scan, distorted
  FeatureSet deskewed_;  ///< current scan, in the lidar frame at its end
  FeatureVoxelMap prev_edges_;
  FeatureVoxelMap prev_planes_;
  ConsistencyMonitor consistency_;
  EstimatorCounters counters_;

  bool initialized_ = false;
  TimeNs t_last_ = 0;  ///< filter time (previous scan end while between updates)
  ImuReading r_last_;  ///< IMU reading at t_last_
  TimeNs last_imu_time_ = 0;
  StateCov initial_cov_ = StateCov::Zero();
  LocalState last_good_;  ///< re-anchored state after the last good scan
  Vec3 consistent_ba_ = Vec3::Zero();  ///< biases after the last scan that passed the NIS test
  Vec3 consistent_bg_ = Vec3::Zero();
  std::uint32_t inconsistent_run_ = 0;  ///< inconsistent scans in a row
  std::uint32_t unverified_scans_left_ = 0;  ///< scans after a reset the NIS test skips
  Eigen::Isometry3d world_body_ = Eigen::Isometry3d::Identity();  ///< x_w^{b_k} (as T_w_b)
  Mat6 world_cov_ = Mat6::Zero();
  RelativeMotion last_motion_;
};

}  // namespace lins::estimator
