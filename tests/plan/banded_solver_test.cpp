// The O(n) metric solve against a dense Eigen solve.
#include "plan/banded_solver.h"

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include <random>

namespace fleetbed {
namespace {

Eigen::MatrixXd dense_tridiagonal(int n, double diagonal, double off) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    a(i, i) = diagonal;
    if (i > 0) a(i, i - 1) = a(i - 1, i) = off;
  }
  return a;
}

TEST(BandedSolver, MatchesDenseSolveOfTheMetric) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int n : {1, 2, 3, 7, 20, 100, 400}) {
    for (double dt : {1.0, 0.25}) {
      const double s = metric_scale(dt, n);
      TridiagonalLdlt solver;
      ASSERT_TRUE(solver.factorize(n, 2.0 * s, -s));
      ASSERT_EQ(solver.size(), n);
      Eigen::VectorXd rhs(n);
      for (int i = 0; i < n; ++i) rhs[i] = u(rng);
      Eigen::VectorXd x = rhs;
      solver.solve_in_place(x);
      const Eigen::MatrixXd a = dense_tridiagonal(n, 2.0 * s, -s);
      const Eigen::VectorXd expected = a.ldlt().solve(rhs);
      EXPECT_LT((x - expected).norm(), 1e-10 * (1.0 + expected.norm())) << "n = " << n;
      EXPECT_LT((a * x - rhs).norm(), 1e-9 * (1.0 + rhs.norm())) << "residual, n = " << n;
    }
  }
}

TEST(BandedSolver, SolvesAStridedRowInPlace) {
  const int n = 9;
  TridiagonalLdlt solver;
  ASSERT_TRUE(solver.factorize(n, 2.0, -1.0));
  Eigen::Matrix2Xd block = Eigen::Matrix2Xd::Random(2, n);
  const Eigen::VectorXd y = block.row(1).transpose();
  solver.solve_in_place(block.row(1));
  const Eigen::VectorXd expected = dense_tridiagonal(n, 2.0, -1.0).ldlt().solve(y);
  EXPECT_LT((block.row(1).transpose() - expected).norm(), 1e-12);
}

TEST(BandedSolver, SolvesBothAxesOfAVehicleBlock) {
  for (int n : {1, 2, 5, 100}) {
    TridiagonalLdlt solver;
    ASSERT_TRUE(solver.factorize(n, 2.0 * metric_scale(0.3, n), -metric_scale(0.3, n)));
    Eigen::Matrix2Xd block = Eigen::Matrix2Xd::Random(2, n);
    const Eigen::Matrix2Xd rhs = block;
    solver.solve_xy_in_place(block.data());
    const Eigen::MatrixXd a =
        dense_tridiagonal(n, 2.0 * metric_scale(0.3, n), -metric_scale(0.3, n));
    for (int axis = 0; axis < 2; ++axis) {
      const Eigen::VectorXd expected = a.ldlt().solve(Eigen::VectorXd(rhs.row(axis).transpose()));
      EXPECT_LT((block.row(axis).transpose() - expected).norm(), 1e-10 * (1.0 + expected.norm()))
          << "n = " << n;
    }
  }
}

TEST(BandedSolver, RaisedEndsMatchDenseSolve) {
  // The metric of a vehicle with endpoint headings: s added to the first and last rows.
  for (int n : {1, 2, 3, 40}) {
    const double s = metric_scale(0.4, n);
    Eigen::MatrixXd a = dense_tridiagonal(n, 2.0 * s, -s);
    a(0, 0) += s;
    a(n - 1, n - 1) += s;  // both in the one row when n = 1
    TridiagonalLdlt solver;
    ASSERT_TRUE(solver.factorize(n, 2.0 * s, -s, s));
    Eigen::Matrix2Xd block = Eigen::Matrix2Xd::Random(2, n);
    const Eigen::Matrix2Xd rhs = block;
    solver.solve_xy_in_place(block.data());
    for (int axis = 0; axis < 2; ++axis) {
      const Eigen::VectorXd expected = a.ldlt().solve(Eigen::VectorXd(rhs.row(axis).transpose()));
      EXPECT_LT((block.row(axis).transpose() - expected).norm(), 1e-10 * (1.0 + expected.norm()))
          << "n = " << n;
    }
  }
}

TEST(BandedSolver, ZeroEndExtraIsThePlainFactorisationBitForBit) {
  TridiagonalLdlt plain;
  TridiagonalLdlt raised;
  ASSERT_TRUE(plain.factorize(30, 2.0 / 31.0, -1.0 / 31.0));
  ASSERT_TRUE(raised.factorize(30, 2.0 / 31.0, -1.0 / 31.0, 0.0));
  Eigen::Matrix2Xd a = Eigen::Matrix2Xd::Random(2, 30);
  Eigen::Matrix2Xd b = a;
  plain.solve_xy_in_place(a.data());
  raised.solve_xy_in_place(b.data());
  EXPECT_TRUE((a.array() == b.array()).all());
}

TEST(BandedSolver, RefusesMatricesThatAreNotPositiveDefinite) {
  TridiagonalLdlt solver;
  EXPECT_FALSE(solver.factorize(0, 2.0, -1.0));
  EXPECT_FALSE(solver.factorize(5, 1.0, -1.0));  // eigenvalues 1 - 2 cos(...) < 0
  EXPECT_FALSE(solver.factorize(3, -2.0, 1.0));
  EXPECT_FALSE(solver.factorize(3, std::nan(""), 1.0));
  EXPECT_FALSE(solver.factorize(3, 2.0, -1.0, std::nan("")));
  EXPECT_FALSE(solver.factorize(1, 2.0, -1.0, -1.0));  // 2 - 1 - 1 = 0
  EXPECT_EQ(solver.size(), 0);
}

TEST(BandedSolver, MetricScaleIsThesisEquation39) {
  EXPECT_DOUBLE_EQ(metric_scale(1.0, 20), 1.0 / 21.0);
  EXPECT_DOUBLE_EQ(metric_scale(0.5, 40), 1.0 / (0.25 * 41.0));
}

}  // namespace
}  // namespace fleetbed
