// The offsets of the CHOMP stage of plan_search_chomp(): the uneven second difference on
// hand-computed cases, the pentadiagonal solve against a dense product, which samples move,
// and the chain rule and the covariant direction against finite differences.
#include "plan/refine_offsets.h"

#include "finite_difference.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fleetbed {
namespace {

TEST(RefineOffsets, SecondDifferenceIsExactForAParabolaOnAnUnevenGrid) {
  // Uniform: (1, -2, 1) / h^2, weight h.
  const SecondDifference u = offset_second_difference(0.1, 0.1);
  EXPECT_NEAR(u.previous, 100.0, 1e-9);
  EXPECT_NEAR(u.centre, -200.0, 1e-9);
  EXPECT_NEAR(u.next, 100.0, 1e-9);
  EXPECT_NEAR(u.weight, 0.1, 1e-12);
  // f(s) = 3 s^2 at s = -1, 0, 2 (chords 1 and 2): f'' = 6, the weight 1.5.
  const SecondDifference s = offset_second_difference(1.0, 2.0);
  EXPECT_NEAR(s.previous * 3.0 + s.centre * 0.0 + s.next * 12.0, 6.0, 1e-12);
  EXPECT_NEAR(s.previous + s.centre + s.next, 0.0, 1e-12);  // a constant bends nothing
  EXPECT_NEAR(s.weight, 1.5, 1e-12);
}

TEST(RefineOffsets, PentadiagonalCholeskySolvesAgainstTheDenseProduct) {
  const int m = 7;
  std::vector<double> d0(m), d1(m - 1), d2(m - 2);
  for (int k = 0; k < m; ++k) d0[static_cast<size_t>(k)] = 6.0 + 0.3 * k;
  for (int k = 0; k + 1 < m; ++k) d1[static_cast<size_t>(k)] = -2.0 + 0.1 * k;
  for (int k = 0; k + 2 < m; ++k) d2[static_cast<size_t>(k)] = 0.7 - 0.05 * k;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, m);
  for (int k = 0; k < m; ++k) a(k, k) = d0[static_cast<size_t>(k)];
  for (int k = 0; k + 1 < m; ++k) a(k, k + 1) = a(k + 1, k) = d1[static_cast<size_t>(k)];
  for (int k = 0; k + 2 < m; ++k) a(k, k + 2) = a(k + 2, k) = d2[static_cast<size_t>(k)];
  PentadiagonalCholesky cholesky;
  ASSERT_TRUE(cholesky.factorize(d0, d1, d2));
  Eigen::VectorXd b(m);
  b << 1.0, -2.0, 0.5, 3.0, 0.0, -1.0, 2.0;
  Eigen::VectorXd x = b;
  cholesky.solve_in_place(x.data());
  EXPECT_LT((a * x - b).norm(), 1e-12);
  // Not positive definite: refused.
  d0[3] = -1.0;
  EXPECT_FALSE(cholesky.factorize(d0, d1, d2));
}

// A quarter circle of radius 3 at 1 m/s, dt 0.05 s, with two samples at rest at each end.
Trajectory quarter_circle() {
  Trajectory t;
  t.dt = 0.05;
  const int count = 31;
  t.points.push_back({3, 0});
  for (int k = 0; k <= count; ++k) {
    const double angle = 0.5 * kPi * k / count;
    t.points.push_back({3 * std::cos(angle), 3 * std::sin(angle)});
  }
  t.points.push_back(t.points.back());
  return t;
}

TEST(RefineOffsets, OnlySamplesWithBothSegmentsLongEnoughMoveAlongTheLeftNormal) {
  const Trajectory t = quarter_circle();
  OffsetPath path;
  ASSERT_TRUE(make_offset_path(t, 0.1, path));
  const size_t last = t.points.size() - 1;
  EXPECT_FALSE(path.movable[0]);
  EXPECT_FALSE(path.movable[1]);  // its segment before has no length
  EXPECT_FALSE(path.movable[last - 1]);
  EXPECT_FALSE(path.movable[last]);
  ASSERT_EQ(path.runs.size(), 1u);
  EXPECT_EQ(path.runs[0].first, 2);
  EXPECT_EQ(path.runs[0].last, static_cast<int>(last) - 2);
  // Counter-clockwise on the circle: the left normal points to the centre.
  const Vec2 p = t.points[10];
  EXPECT_NEAR(path.normals[10].dot(-p.normalized()), 1.0, 1e-3);
  // Chords of 0.152 m: none moves with a 0.2 m threshold.
  ASSERT_TRUE(make_offset_path(t, 0.2, path));
  EXPECT_TRUE(path.runs.empty());
}

TEST(RefineOffsets, OffsetGradientIsTheChainRuleOfTheNormalMove) {
  const Trajectory t = quarter_circle();
  OffsetPath path;
  ASSERT_TRUE(make_offset_path(t, 0.1, path));
  const size_t count = t.points.size();
  // C(x) = 1/2 sum |x_{k+1} - x_k|^2 + 1/2 sum |x_k - p|^2, gradient by hand.
  const Vec2 p(1.0, 2.0);
  const auto cost = [&](const Eigen::VectorXd& d) {
    const std::vector<Vec2> x =
        offset_positions(path, std::vector<double>(d.data(), d.data() + d.size()));
    double c = 0.0;
    for (size_t k = 0; k + 1 < count; ++k) c += 0.5 * (x[k + 1] - x[k]).squaredNorm();
    for (const Vec2& q : x) c += 0.5 * (q - p).squaredNorm();
    return c;
  };
  Eigen::VectorXd d(static_cast<Eigen::Index>(count));
  for (size_t k = 0; k < count; ++k) d[static_cast<Eigen::Index>(k)] = 0.05 * std::sin(0.3 * k);
  const std::vector<Vec2> x =
      offset_positions(path, std::vector<double>(d.data(), d.data() + d.size()));
  std::vector<Vec2> gx(count, Vec2::Zero());
  for (size_t k = 0; k < count; ++k) {
    gx[k] = x[k] - p;
    if (k > 0) gx[k] += x[k] - x[k - 1];
    if (k + 1 < count) gx[k] += x[k] - x[k + 1];
  }
  const std::vector<double> g = offset_gradient(path, gx);
  const Eigen::VectorXd analytic = Eigen::Map<const Eigen::VectorXd>(g.data(), g.size());
  test::expect_gradient_near(analytic, test::central_difference(d, cost), 1e-7, 1e-9,
                             "offset gradient");
}

TEST(RefineOffsets, CovariantDirectionSolvesTheBendingEnergysMetric) {
  const Trajectory t = quarter_circle();
  OffsetPath path;
  ASSERT_TRUE(make_offset_path(t, 0.1, path));
  const size_t count = t.points.size();
  // E(d) = 1/2 sum_k w_k (d''_k)^2 over the base's chords; its gradient at A^-1 g is g on
  // the moving samples.
  const auto energy = [&](const Eigen::VectorXd& d) {
    double e = 0.0;
    for (size_t k = 1; k + 1 < count; ++k) {
      const SecondDifference s = offset_second_difference((t.points[k] - t.points[k - 1]).norm(),
                                                          (t.points[k + 1] - t.points[k]).norm());
      const double second = s.previous * d[static_cast<Eigen::Index>(k - 1)] +
                            s.centre * d[static_cast<Eigen::Index>(k)] +
                            s.next * d[static_cast<Eigen::Index>(k + 1)];
      e += 0.5 * s.weight * second * second;
    }
    return e;
  };
  std::vector<double> g(count, 0.0);
  for (size_t k = 0; k < count; ++k)
    if (path.movable[k]) g[k] = std::cos(0.2 * k) + 0.1 * k;
  const std::vector<double> direction = covariant_direction(path, g);
  for (size_t k = 0; k < count; ++k)
    if (!path.movable[k]) {
      EXPECT_EQ(direction[k], 0.0);
    }
  Eigen::VectorXd d = Eigen::Map<const Eigen::VectorXd>(direction.data(), direction.size());
  const Eigen::VectorXd numeric = test::central_difference(d, energy, 1e-7);
  Eigen::VectorXd expected = Eigen::Map<const Eigen::VectorXd>(g.data(), g.size());
  for (size_t k = 0; k < count; ++k)
    if (!path.movable[k])
      expected[static_cast<Eigen::Index>(k)] = numeric[static_cast<Eigen::Index>(k)];
  test::expect_gradient_near(expected, numeric, 1e-5, 1e-6, "A A^-1 g");
}

}  // namespace
}  // namespace fleetbed
