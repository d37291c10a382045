#include "lins/estimator/published_covariance.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace lins::estimator {

double information_deflation(const CovarianceParams& c, double reduced_chi2, double mean_nis) {
  double d = std::max(1.0, c.point_correlation);
  if (c.residual_scaling && std::isfinite(reduced_chi2)) d *= std::max(1.0, reduced_chi2);
  if (c.nis_scaling && std::isfinite(mean_nis)) d *= std::max(1.0, mean_nis);
  return d;
}

Mat6 model_error(const CovarianceParams& c, const Mat3& r, const Vec3& p) {
  const double distance = p.norm();
  const double turned = Eigen::AngleAxisd(r).angle();
  Mat6 q = Mat6::Zero();
  q.block<3, 3>(0, 0) = c.position_per_metre * distance * Mat3::Identity();
  q.block<3, 3>(3, 3) =
      (c.attitude_per_metre * distance + c.attitude_per_radian * turned) * Mat3::Identity();
  return q;
}

}  // namespace lins::estimator
