#pragma once
/// \file banded_solver.h
/// Private: the O(n) solve with the CHOMP smoothness metric A (DESIGN.md, covariant
/// update). A is symmetric positive definite and tridiagonal, so it is factorised once
/// as A = L D L^T (L unit lower bidiagonal) and every solve is two sweeps.

#include <Eigen/Core>

#include <vector>

namespace fleetbed {

/// LDL^T factorisation of a symmetric tridiagonal matrix with constant off-diagonal and a
/// constant diagonal, optionally raised in its first and last rows (the per-vehicle,
/// per-axis block of the metric).
class TridiagonalLdlt {
 public:
  /// Factorises the n x n matrix with `diagonal` on the diagonal and `off_diagonal`
  /// beside it. Returns false (and stays unusable) unless the matrix is positive
  /// definite and n >= 1.
  bool factorize(int n, double diagonal, double off_diagonal);

  /// The same matrix with `end_extra` added to its first and last diagonal entries: the
  /// metric of a vehicle whose smoothness includes the second differences through the
  /// virtual waypoints before its start and after its goal (endpoint headings).
  bool factorize(int n, double diagonal, double off_diagonal, double end_extra);

  /// Solves A x = rhs in place for one vector of length size(). `x` may be strided (a
  /// row of a 2 x n block, say).
  template <class Vector>
  void solve_in_place(Vector&& x) const {
    const int n = size();
    // Forward sweep: L y = rhs.
    for (int i = 1; i < n; ++i) x[i] -= lower_[static_cast<size_t>(i)] * x[i - 1];
    // Diagonal: D z = y.
    for (int i = 0; i < n; ++i) x[i] *= inverse_pivot_[static_cast<size_t>(i)];
    // Backward sweep: L^T x = z.
    for (int i = n - 2; i >= 0; --i) x[i] -= lower_[static_cast<size_t>(i + 1)] * x[i + 1];
  }

  /// Solves A x = rhs in place for both axes of a 2 x size() column-major block (x0, y0,
  /// x1, y1, ...), the layout of one vehicle's waypoints. The two axes share each sweep,
  /// which hides the latency of the sweeps' serial dependency.
  void solve_xy_in_place(double* xy) const {
    const int n = size();
    const double* l = lower_.data();
    const double* d = inverse_pivot_.data();
    // Forward sweep L y = rhs.
    for (int i = 1; i < n; ++i) {
      xy[2 * i] -= l[i] * xy[2 * i - 2];
      xy[2 * i + 1] -= l[i] * xy[2 * i - 1];
    }
    // Diagonal and backward sweep together: x_i = y_i / D_i - L(i+1, i) x_{i+1}.
    xy[2 * n - 2] *= d[n - 1];
    xy[2 * n - 1] *= d[n - 1];
    for (int i = n - 2; i >= 0; --i) {
      xy[2 * i] = xy[2 * i] * d[i] - l[i + 1] * xy[2 * i + 2];
      xy[2 * i + 1] = xy[2 * i + 1] * d[i] - l[i + 1] * xy[2 * i + 3];
    }
  }

  /// Order of the factorised matrix (0 before factorize()).
  int size() const { return static_cast<int>(inverse_pivot_.size()); }

 private:
  std::vector<double> lower_;          ///< L(i, i-1); lower_[0] unused
  std::vector<double> inverse_pivot_;  ///< 1 / D(i)
};

/// The metric block of one vehicle and axis: diagonal 2 s, off-diagonal -s with
/// s = 1 / (dt^2 (count + 1)), count the free waypoints it is scaled by (thesis eq.
/// 3.9; MetricScaling chooses count).
double metric_scale(double dt, int count);

}  // namespace fleetbed
