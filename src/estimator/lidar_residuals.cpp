#include "lins/estimator/lidar_residuals.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace lins::estimator {
namespace {

void moments(const Vec3* pts, std::size_t count, Vec3& mean, Mat3& cov) {
  mean.setZero();
  for (std::size_t i = 0; i < count; ++i) mean += pts[i];
  mean /= static_cast<double>(count);
  cov.setZero();
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3 d = pts[i] - mean;
    cov.noalias() += d * d.transpose();
  }
  cov /= static_cast<double>(count);
}

}  // namespace

bool fit_line(const Vec3* pts, std::size_t count, double tolerance, LineFit& out) {
  if (count < 2) return false;
  if (count == 2) {
    if ((pts[0] - pts[1]).squaredNorm() < 1e-6) return false;
    out.a = pts[0];
    out.b = pts[1];
    return true;
  }
  Vec3 mean;
  Mat3 cov;
  moments(pts, count, mean, cov);
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  eig.computeDirect(cov);
  const Vec3 l = eig.eigenvalues();  // ascending
  if (!(l(2) > 3.0 * l(1)) || l(2) < 1e-6) return false;
  const Vec3 d = eig.eigenvectors().col(2);
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3 e = pts[i] - mean;
    if ((e - e.dot(d) * d).norm() > tolerance) return false;
  }
  out.a = mean - 0.1 * d;
  out.b = mean + 0.1 * d;
  return true;
}

bool fit_plane(const Vec3* pts, std::size_t count, double tolerance, PlaneFit& out) {
  if (count < 3) return false;
  Vec3 mean;
  Mat3 cov;
  moments(pts, count, mean, cov);
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  eig.computeDirect(cov);
  if (eig.eigenvalues()(1) < 1e-4) return false;  // collinear: no plane
  const Vec3 n = eig.eigenvectors().col(0).normalized();
  for (std::size_t i = 0; i < count; ++i) {
    if (std::fabs(n.dot(pts[i] - mean)) > tolerance) return false;
  }
  out.n = n;
  out.c = mean;
  return true;
}

}  // namespace lins::estimator
