// The published covariance of a scan's relative motion (issue 17, "honest covariance"). The
// filter's posterior pose block is optimistic for three reasons, each corrected here without
// touching the filter's own covariance (so the gain and every estimate stay as they are):
//  (a) the lidar noise M_k of Eq. (12) is an assumed value while the real residuals are larger
//      and correlated: the lidar information S = H^T M^-1 H is divided by the residuals' reduced
//      chi-square and by N / N_eff before the posterior (Eq. (18)) is recomputed;
//  (b) a direction the update does not constrain (S eigenvalue below degeneracy_min_eigen, or
//      weak once S is deflated) keeps the prior's covariance, and a scan whose update is not
//      trusted (inconsistent with the IMU, flagged input) gives no information at all: the
//      published covariance is propagated by the IMU alone there, with its true noise, velocity
//      and bias uncertainty included (RobocentricIeskf keeps it as a second 18x18 covariance
//      that sees only the trusted, deflated information);
//  (c) unmodelled errors (extrinsic, time offset, deskew) grow per metre travelled and per
//      radian turned: a random walk added to the increment before the composition (Eq. (20)),
//      through which an attitude error grows the position error with distance.
#pragma once

#include "lins/estimator/estimator_params.hpp"
#include "lins/estimator/robocentric_state.hpp"

namespace lins::estimator {

/// What one lidar update leaves for the published covariance (RobocentricIeskf::update).
struct UpdateInformation {
  Mat6 information = Mat6::Zero();  ///< S = H^T M^-1 H at the last iteration, degenerate part removed
  double reduced_chi2 = 1.0;        ///< sum w r^2 / sigma^2 over (matches - 6)
  bool valid = false;               ///< the last update call applied an update
};

/// The factor (>= 1) the lidar information is divided by: N / N_eff, times the reduced
/// chi-square of the residuals and the mean NIS per degree of freedom when they exceed 1.
[[nodiscard]] double information_deflation(const CovarianceParams& c, double reduced_chi2,
                                           double mean_nis);

/// The model-error covariance of [dp, dtheta] of one relative motion (r, p): per axis
/// position_per_metre |p| on the position, attitude_per_metre |p| + attitude_per_radian |log r|
/// on the attitude.
[[nodiscard]] Mat6 model_error(const CovarianceParams& c, const Mat3& r, const Vec3& p);

}  // namespace lins::estimator
