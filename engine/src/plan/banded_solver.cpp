#include "plan/banded_solver.h"

#include <cmath>

namespace fleetbed {

bool TridiagonalLdlt::factorize(int n, double diagonal, double off_diagonal) {
  return factorize(n, diagonal, off_diagonal, 0.0);
}

bool TridiagonalLdlt::factorize(int n, double diagonal, double off_diagonal, double end_extra) {
  lower_.clear();
  inverse_pivot_.clear();
  if (n < 1 || !std::isfinite(diagonal) || !std::isfinite(off_diagonal) ||
      !std::isfinite(end_extra))
    return false;
  // Diagonal entry i: `diagonal`, plus end_extra in the first and in the last row (both in
  // the one row of a 1 x 1 matrix). With end_extra = 0 the arithmetic is the plain one.
  const auto diagonal_at = [&](int i) {
    if (end_extra == 0.0) return diagonal;
    double d = diagonal;
    if (i == 0) d += end_extra;
    if (i == n - 1) d += end_extra;
    return d;
  };
  std::vector<double> lower(static_cast<size_t>(n), 0.0);
  std::vector<double> inverse_pivot(static_cast<size_t>(n), 0.0);
  double pivot = diagonal_at(0);
  for (int i = 0; i < n; ++i) {
    if (i > 0) {
      const double l = off_diagonal / pivot;
      lower[static_cast<size_t>(i)] = l;
      pivot = diagonal_at(i) - l * off_diagonal;
    }
    if (!(pivot > 0.0) || !std::isfinite(pivot)) return false;  // not positive definite
    inverse_pivot[static_cast<size_t>(i)] = 1.0 / pivot;
  }
  lower_ = std::move(lower);
  inverse_pivot_ = std::move(inverse_pivot);
  return true;
}

double metric_scale(double dt, int count) {
  return 1.0 / (dt * dt * (static_cast<double>(count) + 1.0));
}

}  // namespace fleetbed
