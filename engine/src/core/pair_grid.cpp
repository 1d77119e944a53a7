#include "core/pair_grid.h"

#include <algorithm>
#include <cmath>

namespace fleetbed {

void PairGrid::find_pairs(const std::vector<Vec2>& points, double cutoff, double cell,
                          std::vector<VehiclePair>& pairs) {
  const int count = static_cast<int>(points.size());
  if (count < 2 || !(cutoff > 0.0)) return;
  // Phase 1: the grid's box and cell size, at most about four cells per point.
  Vec2 lo = points[0];
  Vec2 hi = points[0];
  for (const Vec2& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (!lo.allFinite() || !hi.allFinite()) {
    find_pairs_all(points, cutoff, pairs);  // never reached by the planner, which stops on non-finite values
    return;
  }
  double size = std::max(cell, cutoff);
  const double max_cells = 4.0 * count + 16.0;
  const double span_x = (hi.x() - lo.x()) / size + 1.0;
  const double span_y = (hi.y() - lo.y()) / size + 1.0;
  if (span_x * span_y > max_cells) size *= std::sqrt(span_x * span_y / max_cells) * 1.01;
  const int nx = static_cast<int>(std::min(max_cells, (hi.x() - lo.x()) / size + 1.0));
  const int ny = static_cast<int>(std::min(max_cells, (hi.y() - lo.y()) / size + 1.0));
  const auto column = [&](double x) { return std::min(nx - 1, static_cast<int>((x - lo.x()) / size)); };
  const auto row = [&](double y) { return std::min(ny - 1, static_cast<int>((y - lo.y()) / size)); };
  // Phase 2: counting sort of the points by cell (stable, so by index within a cell).
  const size_t cells = static_cast<size_t>(nx) * static_cast<size_t>(ny);
  cell_start_.assign(cells + 1, 0);
  cell_of_.resize(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) {
    const Vec2& p = points[static_cast<size_t>(i)];
    const int c = column(p.x()) + nx * row(p.y());
    cell_of_[static_cast<size_t>(i)] = c;
    ++cell_start_[static_cast<size_t>(c) + 1];
  }
  for (size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  order_.resize(static_cast<size_t>(count));
  {
    std::vector<int>& next = found_cursor_;
    next.assign(cell_start_.begin(), cell_start_.end() - 1);
    for (int i = 0; i < count; ++i) order_[static_cast<size_t>(next[static_cast<size_t>(cell_of_[static_cast<size_t>(i)])]++)] = i;
  }
  // Phase 3: each point looks at its own and the eight neighbouring cells.
  found_.clear();
  const double cutoff2 = cutoff * cutoff;
  for (int i = 0; i < count; ++i) {
    const Vec2& p = points[static_cast<size_t>(i)];
    const int cx = cell_of_[static_cast<size_t>(i)] % nx;
    const int cy = cell_of_[static_cast<size_t>(i)] / nx;
    for (int y = std::max(0, cy - 1); y <= std::min(ny - 1, cy + 1); ++y)
      for (int x = std::max(0, cx - 1); x <= std::min(nx - 1, cx + 1); ++x) {
        const size_t c = static_cast<size_t>(x) + static_cast<size_t>(nx) * static_cast<size_t>(y);
        for (int slot = cell_start_[c]; slot < cell_start_[c + 1]; ++slot) {
          const int j = order_[static_cast<size_t>(slot)];
          if (j > i && (points[static_cast<size_t>(j)] - p).squaredNorm() < cutoff2) found_.emplace_back(i, j);
        }
      }
  }
  // Phase 4: one canonical order, whatever the cells were.
  std::sort(found_.begin(), found_.end());
  pairs.insert(pairs.end(), found_.begin(), found_.end());
}

void find_pairs_all(const std::vector<Vec2>& points, double cutoff, std::vector<VehiclePair>& pairs) {
  const int count = static_cast<int>(points.size());
  const double cutoff2 = cutoff * cutoff;
  for (int i = 0; i < count; ++i)
    for (int j = i + 1; j < count; ++j)
      if ((points[static_cast<size_t>(j)] - points[static_cast<size_t>(i)]).squaredNorm() < cutoff2)
        pairs.emplace_back(i, j);
}

}  // namespace fleetbed
