// Motion compensation ("the raw distorted features can now be undistorted using the estimated
// relative transformation", Sect. III-C.3): the IMU-propagated body trajectory over the scan,
// optionally corrected to the updated end pose, sampled on a uniform grid of lidar-to-lidar
// transforms; each point is moved with its own time into the lidar frame at the scan end.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "lins/common/time.hpp"
#include "lins/estimator/feature_types.hpp"
#include "lins/estimator/lidar_residuals.hpp"

namespace lins::estimator {

class Deskewer {
 public:
  static constexpr std::size_t kGrid = 64;

  explicit Deskewer(std::size_t max_samples);

  /// Starts a trajectory at t0 (the previous scan end, identity pose in b_k).
  void begin(TimeNs t0);
  /// Appends the body pose in b_k at time t (t increasing); ignored when full.
  void add(TimeNs t, const Mat3& r, const Vec3& p);
  /// Builds the grid. With a corrected end pose (r_end, p_end) the correction from the
  /// propagated end pose is spread linearly in time (constant-rate error model).
  void prepare(const LidarExtrinsic& e);
  void prepare(const LidarExtrinsic& e, const Mat3& r_end, const Vec3& p_end);
  /// Moves each point (time = scan_start + time_ns) into the lidar frame at the trajectory end.
  void apply(std::span<const FeaturePoint> in, TimeNs scan_start,
             FixedVector<FeaturePoint>& out) const;

  [[nodiscard]] std::size_t samples() const noexcept { return n_; }
  [[nodiscard]] TimeNs begin_time() const noexcept { return t0_; }
  [[nodiscard]] TimeNs end_time() const noexcept { return n_ > 0 ? t_[n_ - 1] : t0_; }
  [[nodiscard]] const Mat3& end_rotation() const { return r_[n_ - 1]; }
  [[nodiscard]] const Vec3& end_position() const { return p_[n_ - 1]; }

 private:
  void pose_at(TimeNs t, Mat3& r, Vec3& p) const;
  void build(const LidarExtrinsic& e, const Vec3& dtheta, const Vec3& dp);

  std::vector<TimeNs> t_;
  std::vector<Mat3> r_;
  std::vector<Vec3> p_;
  std::size_t n_ = 0;
  TimeNs t0_ = 0;
  struct Node {
    Eigen::Matrix3f r;
    Eigen::Vector3f t;
  };
  std::array<Node, kGrid> grid_{};
  double grid_step_ns_ = 1.0;
};

}  // namespace lins::estimator
