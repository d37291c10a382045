// A generic perturbation checker: the central-difference Jacobian of any function of a
// fixed-size error vector, to compare against analytic Jacobians.
#pragma once

#include <Eigen/Core>

namespace lins::estimator::test {

template <int Rows, int Cols, typename Function>
Eigen::Matrix<double, Rows, Cols> numerical_jacobian(const Function& f,
                                                     const Eigen::Matrix<double, Cols, 1>& x0,
                                                     double eps = 1e-6) {
  Eigen::Matrix<double, Rows, Cols> j;
  for (int i = 0; i < Cols; ++i) {
    Eigen::Matrix<double, Cols, 1> xp = x0, xm = x0;
    xp(i) += eps;
    xm(i) -= eps;
    const Eigen::Matrix<double, Rows, 1> fp = f(xp);
    const Eigen::Matrix<double, Rows, 1> fm = f(xm);
    j.col(i) = (fp - fm) / (2.0 * eps);
  }
  return j;
}

}  // namespace lins::estimator::test
