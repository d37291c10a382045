// The robocentric iterated ESKF of Sect. III-C: propagation at every IMU sample (Eq. (5)-(11)),
// the iterated update against the previous scan's features (Eq. (12)-(18)) with the
// information-form gain, degeneracy handling by solution remapping, and the re-anchoring of the
// local frame (Eq. (19)). Fixed-size 18x18 algebra; no allocation after construction.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "lins/estimator/estimator_params.hpp"
#include "lins/estimator/feature_types.hpp"
#include "lins/estimator/feature_voxel_map.hpp"
#include "lins/estimator/imu_propagation.hpp"
#include "lins/estimator/lidar_residuals.hpp"
#include "lins/estimator/published_covariance.hpp"
#include "lins/estimator/robocentric_state.hpp"

namespace lins::estimator {

struct UpdateReport {
  std::uint32_t iterations = 0;
  std::uint32_t edge_matches = 0;  ///< at the last iteration
  std::uint32_t plane_matches = 0;
  bool converged = false;
  bool applied = false;                 ///< false: too few correspondences, IMU only
  double rms_residual = 0.0;            ///< weighted RMS at the last iteration, m
  std::array<double, 6> eigenvalues{};  ///< of the lidar information block [p, theta], ascending
  std::uint8_t degenerate_directions = 0;
  Vec6 weakest_direction = Vec6::Zero();
  /// Consistency of the lidar solution with the IMU prior (see RobocentricIeskf::innovation):
  /// the squared Mahalanobis distance and its degrees of freedom (the non-degenerate ones).
  double nis = 0.0;
  std::uint8_t nis_dof = 0;
};

/// The relative motion x_{b_{k+1}}^{b_k} handed to state composition (Eq. (20)).
struct RelativeMotion {
  Mat3 r = Mat3::Identity();
  Vec3 p = Vec3::Zero();
  Mat6 covariance = Mat6::Zero();  ///< of [dp, dtheta]
};

class RobocentricIeskf {
 public:
  RobocentricIeskf(const FilterParams& params, const ImuNoiseDensity& noise,
                   const LidarExtrinsic& extrinsic, std::size_t max_features);

  void reset(const LocalState& x, const StateCov& p);

  /// One IMU interval [t, t + dt] with readings r0 at t and r1 at t + dt.
  void propagate(const ImuReading& r0, const ImuReading& r1, double dt);

  /// Iterated update with the features of the new scan (in l_{k+1}, deskewed to its end) matched
  /// against the previous scan's maps (in l_k).
  UpdateReport update(std::span<const FeaturePoint> edges, std::span<const FeaturePoint> planes,
                      const FeatureVoxelMap& prev_edges, const FeatureVoxelMap& prev_planes);

  /// Eq. (19): returns the relative motion and re-anchors the local frame at b_{k+1}.
  RelativeMotion reanchor();

  [[nodiscard]] const LocalState& state() const noexcept { return x_; }
  [[nodiscard]] const StateCov& covariance() const noexcept { return p_; }
  [[nodiscard]] const LidarExtrinsic& extrinsic() const noexcept { return extrinsic_; }
  /// The lidar information of the last update call (invalid when it applied none).
  [[nodiscard]] const UpdateInformation& last_update() const noexcept { return last_update_; }
  /// The published covariance (issue 17, published_covariance.hpp): propagated and re-anchored
  /// with the filter's, updated only through apply_published_update().
  [[nodiscard]] const StateCov& published_covariance() const noexcept { return published_p_; }
  /// Eq. (18) on the published covariance with the last update's information divided by
  /// `deflation` (>= 1); not called for an untrusted scan, which then keeps the IMU prior.
  void apply_published_update(double deflation);
  /// Eq. (20) on the published world covariance [dp (world), dtheta (body)], called before
  /// reanchor(): world <- jp world jp^T + jr (P_pose + model) jr^T plus the cross terms with the
  /// local state, which is how a velocity or bias error common to successive scans grows the
  /// position error with time instead of as a random walk of independent increments.
  void compose_published(const Mat6& jp, const Mat6& jr, const Mat6& model, Mat6& world);

 private:
  /// A correspondence of Eq. (13) for one feature, found with the feature at `at` (in l_k).
  /// Edge: the line through a and b; plane: unit normal `b` through the point `a`.
  struct Match {
    Vec3 at = Vec3::Zero();
    Vec3 a = Vec3::Zero();
    Vec3 b = Vec3::Zero();
    bool ok = false;
  };
  struct Accumulated {
    Mat6 s = Mat6::Zero();  ///< sum w/sigma^2 h^T h
    Vec6 b = Vec6::Zero();  ///< sum w/sigma^2 h^T r
    double wr2 = 0.0;
    double w = 0.0;
    std::uint32_t edges = 0;
    std::uint32_t planes = 0;
  };
  /// One Gauss-Newton linearisation at x_j = x^- boxplus e. With `search` false a feature keeps
  /// its previous correspondence unless it moved more than research_distance since.
  void accumulate(const LocalState& xj, const ErrorVec& e, const FeatureVoxelMap& prev_edges,
                  const FeatureVoxelMap& prev_planes, bool search, Accumulated& acc);
  [[nodiscard]] bool needs_search(const Vec3& x, const Match& m, bool search) const;
  void add_constraint(const Vec3& q_b, const Vec3& n_l, double r, const Mat3& rot, const Mat3& jr,
                      Accumulated& acc) const;
  /// Returns the eigen-decomposition's kept directions (columns of v with lambda >= limit).
  void remap_degenerate(Accumulated& acc, UpdateReport& report, Mat6& v, Vec6& lambda) const;
  /// The squared Mahalanobis distance between the lidar-only pose solution and the prior.
  static void innovation(const Accumulated& acc, const Vec6& e_pose, const Mat6& p_pose,
                         const Mat6& v, const Vec6& lambda, double min_eigen,
                         UpdateReport& report);

  FilterParams params_;
  ImuNoiseDensity noise_;
  LidarExtrinsic extrinsic_;
  LocalState x_;
  StateCov p_ = StateCov::Zero();
  StateCov published_p_ = StateCov::Zero();
  /// Cov(local error, world pose error) of the published covariance, 18x6.
  Eigen::Matrix<double, kStateDim, 6> published_cross_ =
      Eigen::Matrix<double, kStateDim, 6>::Zero();
  UpdateInformation last_update_;
  std::vector<Vec3> edge_b_;  ///< current features in the IMU frame, q_b = R_l^b p + p_l^b
  std::vector<Vec3> plane_b_;
  std::vector<Match> edge_match_;
  std::vector<Match> plane_match_;
  std::size_t n_edges_ = 0;
  std::size_t n_planes_ = 0;
};

}  // namespace lins::estimator
