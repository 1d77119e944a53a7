#include "banded_solver.h"

#include <cmath>

namespace fleetbed {

bool TridiagonalLdlt::factorize(int n, double diagonal, double off_diagonal) {
  lower_.clear();
  inverse_pivot_.clear();
  if (n < 1 || !std::isfinite(diagonal) || !std::isfinite(off_diagonal)) return false;
  std::vector<double> lower(static_cast<size_t>(n), 0.0);
  std::vector<double> inverse_pivot(static_cast<size_t>(n), 0.0);
  double pivot = diagonal;
  for (int i = 0; i < n; ++i) {
    if (i > 0) {
      const double l = off_diagonal / pivot;
      lower[static_cast<size_t>(i)] = l;
      pivot = diagonal - l * off_diagonal;
    }
    if (!(pivot > 0.0) || !std::isfinite(pivot)) return false;  // not positive definite
    inverse_pivot[static_cast<size_t>(i)] = 1.0 / pivot;
  }
  lower_ = std::move(lower);
  inverse_pivot_ = std::move(inverse_pivot);
  return true;
}

double metric_scale(double dt, int count) { return 1.0 / (dt * dt * (static_cast<double>(count) + 1.0)); }

}  // namespace fleetbed
