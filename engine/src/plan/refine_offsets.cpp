#include "plan/refine_offsets.h"

#include <algorithm>
#include <cmath>

namespace fleetbed {

bool PentadiagonalCholesky::factorize(const std::vector<double>& diagonal,
                                      const std::vector<double>& first,
                                      const std::vector<double>& second) {
  const size_t m = diagonal.size();
  l0_.assign(m, 0.0);
  l1_.assign(m, 0.0);
  l2_.assign(m, 0.0);
  if (m == 0 || first.size() + 1 < m || second.size() + 2 < m) return false;
  for (size_t k = 0; k < m; ++k) {
    if (k >= 2) l2_[k] = second[k - 2] / l0_[k - 2];
    if (k >= 1) l1_[k] = (first[k - 1] - (k >= 2 ? l2_[k] * l1_[k - 1] : 0.0)) / l0_[k - 1];
    const double pivot = diagonal[k] - l1_[k] * l1_[k] - l2_[k] * l2_[k];
    if (!std::isfinite(pivot) || !(pivot > 0.0)) return false;
    l0_[k] = std::sqrt(pivot);
  }
  return true;
}

void PentadiagonalCholesky::solve_in_place(double* b) const {
  const size_t m = l0_.size();
  // L y = b, then L^T x = y.
  for (size_t k = 0; k < m; ++k) {
    double v = b[k];
    if (k >= 1) v -= l1_[k] * b[k - 1];
    if (k >= 2) v -= l2_[k] * b[k - 2];
    b[k] = v / l0_[k];
  }
  for (size_t j = m; j-- > 0;) {
    double v = b[j];
    if (j + 1 < m) v -= l1_[j + 1] * b[j + 1];
    if (j + 2 < m) v -= l2_[j + 2] * b[j + 2];
    b[j] = v / l0_[j];
  }
}

SecondDifference offset_second_difference(double h_prev, double h_next) {
  // A zero chord (a sample standing still) would divide by zero; its coefficient then only
  // multiplies fixed offsets, so a tiny floor changes nothing that moves.
  const double hp = std::max(h_prev, 1e-12);
  const double hn = std::max(h_next, 1e-12);
  SecondDifference s;
  s.previous = 2.0 / ((hp + hn) * hp);
  s.next = 2.0 / ((hp + hn) * hn);
  s.centre = -(s.previous + s.next);
  s.weight = 0.5 * (hp + hn);
  return s;
}

namespace {

Vec2 left_normal(const Vec2& chord) {
  const double length = chord.norm();
  return length > 0.0 ? Vec2(-chord.y() / length, chord.x() / length) : Vec2::Zero();
}

// The bending-energy block of run [a, b]: sum of w_i r_i r_i^T over the second differences
// r_i that touch the run, restricted to the run's offsets (neighbouring fixed offsets are 0).
bool factorize_run(const std::vector<Vec2>& base, OffsetRun& run) {
  const int a = run.first;
  const int b = run.last;
  const size_t m = static_cast<size_t>(b - a + 1);
  std::vector<double> d0(m, 0.0), d1(m > 1 ? m - 1 : 0, 0.0), d2(m > 2 ? m - 2 : 0, 0.0);
  const int last = static_cast<int>(base.size()) - 1;
  for (int i = std::max(1, a - 1); i <= std::min(last - 1, b + 1); ++i) {
    const SecondDifference s = offset_second_difference(
        (base[static_cast<size_t>(i)] - base[static_cast<size_t>(i - 1)]).norm(),
        (base[static_cast<size_t>(i + 1)] - base[static_cast<size_t>(i)]).norm());
    const int index[3] = {i - 1, i, i + 1};
    const double coefficient[3] = {s.previous, s.centre, s.next};
    for (int p = 0; p < 3; ++p) {
      if (index[p] < a || index[p] > b) continue;
      for (int q = p; q < 3; ++q) {
        if (index[q] < a || index[q] > b) continue;
        const double entry = s.weight * coefficient[p] * coefficient[q];
        const size_t row = static_cast<size_t>(index[p] - a);
        if (q == p) d0[row] += entry;
        if (q == p + 1) d1[row] += entry;
        if (q == p + 2) d2[row] += entry;
      }
    }
  }
  return run.metric.factorize(d0, d1, d2);
}

}  // namespace

bool make_offset_path(const Trajectory& base, double min_chord, OffsetPath& path) {
  path = OffsetPath{};
  path.base = base.points;
  const size_t count = base.points.size();
  path.normals.assign(count, Vec2::Zero());
  path.movable.assign(count, false);
  for (size_t k = 1; k + 1 < count; ++k) {
    const double before = (base.points[k] - base.points[k - 1]).norm();
    const double after = (base.points[k + 1] - base.points[k]).norm();
    if (!(before >= min_chord && after >= min_chord) || is_cusp(base, k)) continue;
    path.movable[k] = true;
    path.normals[k] = left_normal(base.points[k + 1] - base.points[k - 1]);
  }
  for (size_t k = 0; k < count; ++k) {
    if (!path.movable[k]) continue;
    OffsetRun run;
    run.first = static_cast<int>(k);
    while (k + 1 < count && path.movable[k + 1]) ++k;
    run.last = static_cast<int>(k);
    if (!factorize_run(path.base, run)) return false;
    path.runs.push_back(std::move(run));
  }
  return true;
}

std::vector<Vec2> offset_positions(const OffsetPath& path, const std::vector<double>& d) {
  std::vector<Vec2> x = path.base;
  for (size_t k = 0; k < x.size(); ++k)
    if (path.movable[k]) x[k] += d[k] * path.normals[k];
  return x;
}

std::vector<double> offset_gradient(const OffsetPath& path,
                                    const std::vector<Vec2>& position_gradient) {
  std::vector<double> g(path.base.size(), 0.0);
  for (size_t k = 0; k < g.size(); ++k)
    if (path.movable[k]) g[k] = path.normals[k].dot(position_gradient[k]);
  return g;
}

std::vector<double> covariant_direction(const OffsetPath& path, const std::vector<double>& g) {
  std::vector<double> out(g.size(), 0.0);
  for (const OffsetRun& run : path.runs) {
    std::copy(g.begin() + run.first, g.begin() + run.last + 1, out.begin() + run.first);
    run.metric.solve_in_place(out.data() + run.first);
  }
  return out;
}

}  // namespace fleetbed
