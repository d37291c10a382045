// The output predictor (ARCHITECTURE.md "Output predictor", PX4-style): the lidar estimate arrives
// one scan late; the predictor keeps the IMU samples since then in a fixed ring, re-propagates the
// newest estimate to the newest IMU sample, and publishes a pose at every IMU sample. A correction
// is not applied as a step: the difference between the old and the new prediction becomes an
// offset that is blended out at a bounded rate, so the published pose never jumps.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "lins/common/imu_types.hpp"
#include "lins/common/pose_status.hpp"
#include "lins/fusion/nav_state.hpp"
#include "lins/nav/imu_ring.hpp"

namespace lins::fusion {

struct PredictorParams {
  std::uint32_t ring_capacity = 2048;  ///< IMU samples kept (>= the update delay x IMU rate)
  double blend_time_constant = 0.2;    ///< s: how fast a correction offset decays
  double max_correction_speed = 0.5;   ///< m/s: bound on the offset's change per second
  double max_correction_rate = 0.2;    ///< rad/s: bound on the rotation offset's change per second
  double snap_distance = 3.0;          ///< m: a larger correction (or a reset) is applied at once
  double imu_only_after = 0.5;         ///< s without an estimate before the status says IMU-only
  double position_random_walk = 0.05;  ///< m^2/s added to the position variance while predicting
  double attitude_random_walk = 1e-4;  ///< rad^2/s added to the attitude variance while predicting
};

struct PublishedPose {
  TimeNs time = 0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();      ///< world frame, consistent with successive p
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();  ///< body frame, bias-corrected
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();  ///< [p, theta]
  PoseStatus status = PoseStatus::kInitializing;
  std::uint32_t reset_counter = 0;  ///< +1 on every jump: a filter reset or a snapped correction
};

class ImuRatePredictor {
 public:
  explicit ImuRatePredictor(const PredictorParams& params);

  /// Adds an IMU sample and returns the pose to publish for its time. Never a non-finite pose:
  /// a NaN / inf sample is not integrated, and a pose that still comes out non-finite is
  /// replaced by the last finite one with status kDegraded (counted).
  PublishedPose process_imu(const ImuSample& s);

  /// A new estimate valid at state.time (<= the newest IMU sample). `status` is kTracking or
  /// kDegraded from the estimator; `reset` when the filter was re-initialised.
  void process_estimate(const NavState& state, const Eigen::Matrix<double, 6, 6>& covariance,
                        PoseStatus status, bool reset);

  [[nodiscard]] std::uint64_t estimates_too_old() const noexcept { return too_old_; }
  /// NaN / inf IMU samples ignored (the front end drops them first; this is the last line).
  [[nodiscard]] std::uint64_t rejected_samples() const noexcept { return rejected_samples_; }
  /// Estimates with a non-finite state or covariance, ignored.
  [[nodiscard]] std::uint64_t rejected_estimates() const noexcept { return rejected_estimates_; }
  /// Poses that came out non-finite: the last finite one was published instead, degraded.
  [[nodiscard]] std::uint64_t nonfinite_outputs() const noexcept { return nonfinite_outputs_; }

 private:
  void blend_step(double dt);
  [[nodiscard]] PublishedPose make_output(const ImuSample& s) const;
  /// `out` when every value is finite; otherwise the last finite pose at out.time, degraded.
  [[nodiscard]] PublishedPose finite_or_last_good(const PublishedPose& out);

  PredictorParams params_;
  nav::ImuRing ring_;  ///< the IMU samples since (and before) the newest estimate
  bool have_estimate_ = false;
  NavState current_;  ///< newest estimate propagated to the newest IMU sample
  Eigen::Vector3d offset_p_ = Eigen::Vector3d::Zero();    ///< published p = current p + offset_p
  Eigen::Vector3d offset_rot_ = Eigen::Vector3d::Zero();  ///< published R = exp(offset_rot) R
  Eigen::Vector3d offset_velocity_ = Eigen::Vector3d::Zero();  ///< d(offset_p)/dt, last step
  Eigen::Matrix<double, 6, 6> covariance_ = Eigen::Matrix<double, 6, 6>::Zero();
  TimeNs estimate_time_ = 0;
  PoseStatus status_ = PoseStatus::kInitializing;
  std::uint32_t reset_counter_ = 0;
  bool reset_pending_ = false;
  std::uint64_t too_old_ = 0;
  PublishedPose last_good_;  ///< the newest finite published pose
  std::uint64_t rejected_samples_ = 0;
  std::uint64_t rejected_estimates_ = 0;
  std::uint64_t nonfinite_outputs_ = 0;
};

}  // namespace lins::fusion
