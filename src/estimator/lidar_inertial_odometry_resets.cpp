// The LIO stage's divergence checks, resets and status guards (issue 17: never publish a wrong
// pose as good): what makes a scan a reset, how the filter restarts, and when a scan that
// passed its update is still not reported tracking.
#include "lins/estimator/lidar_inertial_odometry.hpp"

namespace lins::estimator {

ResetReason LidarInertialOdometry::check_divergence(const UpdateReport& report) const {
  const LocalState& x = filter_.state();
  const StateCov& p = filter_.covariance();
  const FilterParams& fp = params_.filter;
  if (!all_finite(x) || !p.allFinite()) return ResetReason::kNonFinite;
  if (x.v.norm() > fp.max_speed || x.p.norm() > fp.max_step_translation) {
    return ResetReason::kExcessiveMotion;
  }
  if (report.applied && report.rms_residual > fp.max_rms_residual) return ResetReason::kResidual;
  if (p.diagonal().maxCoeff() > fp.max_covariance) return ResetReason::kCovariance;
  return ResetReason::kNone;
}

StateCov LidarInertialOdometry::reset_covariance(TimeNs dt_ns) const {
  // The start value, plus the guessed scan motion's own uncertainty (constant velocity known
  // to init_velocity_std_moving): composed into the world covariance, so the published
  // covariance grows with every reset instead of claiming the accuracy from before it.
  StateCov p = initial_cov_;
  const double sp = params_.filter.init_velocity_std_moving * to_seconds(dt_ns);
  p.block<3, 3>(kIdxP, kIdxP) += sp * sp * Mat3::Identity();
  return p;
}

void LidarInertialOdometry::reset_to_last_good(TimeNs dt_ns) {
  // Constant-velocity motion from the last good state, its uncertainty back to the start value.
  LocalState x = last_good_;
  x.p = last_good_.v * to_seconds(dt_ns);
  x.q.setIdentity();
  filter_.reset(x, reset_covariance(dt_ns));
  ++counters_.resets;
}

void LidarInertialOdometry::reset_to_consistent_biases(TimeNs dt_ns) {
  // A persistent lidar / IMU disagreement drags the biases (and through them the attitude)
  // away: restart from the last good state with the biases of the last consistent scan.
  LocalState x = last_good_;
  x.p = last_good_.v * to_seconds(dt_ns);
  x.q.setIdentity();
  x.ba = consistent_ba_;
  x.bg = consistent_bg_;
  filter_.reset(x, reset_covariance(dt_ns));
  ++counters_.resets;
  ++counters_.inconsistency_resets;
}

void LidarInertialOdometry::guard_world_pose(const Eigen::Isometry3d& before,
                                             const Mat6& cov_before, OdometryResult& result) {
  if (world_body_.matrix().allFinite() && world_cov_.allFinite()) return;
  world_body_ = before;
  world_cov_ = cov_before;
  result.relative_pose.setIdentity();
  result.relative_covariance.setZero();
  if (result.status != OdometryStatus::kReset) {
    result.status = OdometryStatus::kReset;
    result.reset_reason = ResetReason::kNonFinite;
    reset_to_last_good(0);
    ++counters_.nonfinite_resets;
    unverified_scans_left_ = params_.filter.consistency_window;
  }
}

void LidarInertialOdometry::downgrade_unverified(const Scan& scan, OdometryResult& result) {
  if (result.status == OdometryStatus::kReset) {
    // The consistency monitor skips the next `window` scans (their NIS is meaningless against
    // the re-initialised covariance): nothing vouches for them.
    unverified_scans_left_ = params_.filter.consistency_window;
    return;
  }
  const bool unverified = unverified_scans_left_ > 0;
  if (unverified) --unverified_scans_left_;
  if (result.status != OdometryStatus::kTracking) return;
  if (scan.suspect) {
    result.status = OdometryStatus::kDegraded;
    ++counters_.flagged_scans;
  } else if (unverified) {
    result.status = OdometryStatus::kDegraded;
    ++counters_.unverified_scans;
  }
}

}  // namespace lins::estimator
