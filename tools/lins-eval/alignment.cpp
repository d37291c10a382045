#include "tools/lins-eval/alignment.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>

namespace lins::eval {
namespace {

void centroids(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
               Eigen::Vector3d& ms, Eigen::Vector3d& md) {
  if (src.size() != dst.size() || src.empty()) {
    throw std::invalid_argument("alignment needs equally many, non-zero points");
  }
  ms.setZero();
  md.setZero();
  for (std::size_t i = 0; i < src.size(); ++i) {
    ms += src[i];
    md += dst[i];
  }
  ms /= static_cast<double>(src.size());
  md /= static_cast<double>(src.size());
}

}  // namespace

Eigen::Isometry3d align_se3(const std::vector<Eigen::Vector3d>& src,
                            const std::vector<Eigen::Vector3d>& dst) {
  Eigen::Vector3d ms;
  Eigen::Vector3d md;
  centroids(src, dst, ms, md);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < src.size(); ++i) cov += (dst[i] - md) * (src[i] - ms).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d s = Eigen::Matrix3d::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) s(2, 2) = -1.0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = svd.matrixU() * s * svd.matrixV().transpose();
  t.translation() = md - t.linear() * ms;
  return t;
}

Eigen::Isometry3d align_yaw_translation(const std::vector<Eigen::Vector3d>& src,
                                        const std::vector<Eigen::Vector3d>& dst) {
  Eigen::Vector3d ms;
  Eigen::Vector3d md;
  centroids(src, dst, ms, md);
  double sin_sum = 0.0;
  double cos_sum = 0.0;
  for (std::size_t i = 0; i < src.size(); ++i) {
    const Eigen::Vector3d a = src[i] - ms;
    const Eigen::Vector3d b = dst[i] - md;
    cos_sum += a.x() * b.x() + a.y() * b.y();
    sin_sum += a.x() * b.y() - a.y() * b.x();
  }
  const double yaw = (sin_sum == 0.0 && cos_sum == 0.0) ? 0.0 : std::atan2(sin_sum, cos_sum);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = md - t.linear() * ms;
  return t;
}

}  // namespace lins::eval
