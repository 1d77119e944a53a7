#pragma once
// The one finite-difference tester every planner gradient test uses (STYLE.md item 7):
// central differences of a scalar function of a stacked set of 2-D points, compared
// coefficient by coefficient with an analytic gradient.

#include <gtest/gtest.h>
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <string>

namespace fleetbed::test {

// Central differences (f(x + h e_i) - f(x - h e_i)) / 2h of `f` at `x` (any Eigen matrix).
template <class Matrix, class Function>
Matrix central_difference(const Matrix& x, Function&& f, double h = 1e-6) {
  Matrix gradient = Matrix::Zero(x.rows(), x.cols());
  Matrix probe = x;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double saved = probe.data()[i];
    probe.data()[i] = saved + h;
    const double plus = f(probe);
    probe.data()[i] = saved - h;
    const double minus = f(probe);
    probe.data()[i] = saved;
    gradient.data()[i] = (plus - minus) / (2.0 * h);
  }
  return gradient;
}

// Expects |analytic - numeric| <= abs_tol + rel_tol * max(|numeric|_inf, 1e-300) per coefficient.
template <class Matrix>
void expect_gradient_near(const Matrix& analytic, const Matrix& numeric, double rel_tol,
                          double abs_tol, const std::string& what) {
  ASSERT_EQ(analytic.rows(), numeric.rows()) << what;
  ASSERT_EQ(analytic.cols(), numeric.cols()) << what;
  const double scale = numeric.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < analytic.size(); ++i)
    EXPECT_NEAR(analytic.data()[i], numeric.data()[i], abs_tol + rel_tol * scale)
        << what << ", coefficient " << i << " (gradient scale " << scale << ")";
}

// Checks the analytic gradient of `f` at `x` against central differences.
template <class Matrix, class Function>
void check_gradient(const Matrix& x, Function&& f, const Matrix& analytic, const std::string& what,
                    double rel_tol = 1e-5, double abs_tol = 1e-7, double h = 1e-6) {
  expect_gradient_near(analytic, central_difference(x, f, h), rel_tol, abs_tol, what);
}

}  // namespace fleetbed::test
