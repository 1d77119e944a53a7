// The uniform grid, its cell lists and the close-pair search (uniform_grid.h).
#include "fleetbed/core/uniform_grid.h"

#include <algorithm>
#include <cmath>

namespace fleetbed {

namespace {

// floor(v) clamped to [0, count - 1], in doubles until clamped so that a far-away point
// cannot overflow an int.
int clamped_floor(double v, int count) {
  return static_cast<int>(std::clamp(std::floor(v), 0.0, static_cast<double>(count - 1)));
}

int cells_to_cover(double extent, double cell) {
  return std::max(1, static_cast<int>(std::ceil(extent / cell)));
}

}  // namespace

UniformGrid UniformGrid::covering(const Bounds& area, double cell) {
  UniformGrid grid;
  grid.origin = area.min;
  grid.cell = cell;
  grid.columns = cells_to_cover(area.width(), cell);
  grid.rows = cells_to_cover(area.height(), cell);
  return grid;
}

std::pair<int, int> UniformGrid::cell_of(const Vec2& p) const {
  return {clamped_floor((p.x() - origin.x()) / cell, columns),
          clamped_floor((p.y() - origin.y()) / cell, rows)};
}

bool UniformGrid::cells_overlapping(const Bounds& box, GridCellRange& range) const {
  const double fx0 = std::floor((box.min.x() - origin.x()) / cell);
  const double fx1 = std::floor((box.max.x() - origin.x()) / cell);
  const double fy0 = std::floor((box.min.y() - origin.y()) / cell);
  const double fy1 = std::floor((box.max.y() - origin.y()) / cell);
  if (fx1 < 0.0 || fy1 < 0.0 || fx0 >= static_cast<double>(columns) ||
      fy0 >= static_cast<double>(rows))
    return false;
  range.x0 = static_cast<int>(std::max(fx0, 0.0));
  range.x1 = static_cast<int>(std::min(fx1, static_cast<double>(columns - 1)));
  range.y0 = static_cast<int>(std::max(fy0, 0.0));
  range.y1 = static_cast<int>(std::min(fy1, static_cast<double>(rows - 1)));
  return true;
}

void GridLists::build(const UniformGrid& grid, const std::vector<GridCellRange>& ranges) {
  // Counting sort of the (cell, item) entries: counts, prefix sums, fill in item order.
  start_.assign(grid.cell_count() + 1, 0);
  for (const GridCellRange& r : ranges)
    for (int y = r.y0; y <= r.y1; ++y)
      for (int x = r.x0; x <= r.x1; ++x) ++start_[grid.index(x, y) + 1];
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  items_.resize(start_.back());
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < ranges.size(); ++k) {
    const GridCellRange& r = ranges[k];
    for (int y = r.y0; y <= r.y1; ++y)
      for (int x = r.x0; x <= r.x1; ++x) items_[fill_[grid.index(x, y)]++] = static_cast<int>(k);
  }
}

void ClosePairFinder::find_pairs(const std::vector<Vec2>& points, double cutoff, double cell,
                                 std::vector<IndexPair>& pairs) {
  const int count = static_cast<int>(points.size());
  if (count < 2 || !(cutoff > 0.0)) return;
  // The grid's box and cell size, at most about four cells per point.
  Bounds box{points[0], points[0]};
  bool finite = true;  // (a NaN need not reach the box: min and max may drop it)
  for (const Vec2& p : points) {
    finite = finite && p.allFinite();
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  if (!finite || !box.min.allFinite() || !box.max.allFinite()) {
    find_pairs_all(points, cutoff, pairs);  // the planner stops on non-finite values first
    return;
  }
  double size = std::max(cell, cutoff);
  const double max_cells = 4.0 * count + 16.0;
  const double span = (box.width() / size + 1.0) * (box.height() / size + 1.0);
  if (span > max_cells) size *= std::sqrt(span / max_cells) * 1.01;
  const UniformGrid grid = UniformGrid::covering(box, size);
  // Each point in its cell; cells of at least the cutoff, so a close pair lies in the same
  // or neighbouring cells.
  ranges_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto [x, y] = grid.cell_of(points[i]);
    ranges_[i] = {x, x, y, y};
  }
  lists_.build(grid, ranges_);
  found_.clear();
  const double cutoff2 = cutoff * cutoff;
  for (int i = 0; i < count; ++i) {
    const Vec2& p = points[static_cast<std::size_t>(i)];
    const GridCellRange& own = ranges_[static_cast<std::size_t>(i)];
    for (int y = std::max(0, own.y0 - 1); y <= std::min(grid.rows - 1, own.y0 + 1); ++y)
      for (int x = std::max(0, own.x0 - 1); x <= std::min(grid.columns - 1, own.x0 + 1); ++x) {
        const std::size_t c = grid.index(x, y);
        for (const int* j = lists_.begin(c); j != lists_.end(c); ++j)
          if (*j > i && (points[static_cast<std::size_t>(*j)] - p).squaredNorm() < cutoff2)
            found_.emplace_back(i, *j);
      }
  }
  // One canonical order, whatever the cells were.
  std::sort(found_.begin(), found_.end());
  pairs.insert(pairs.end(), found_.begin(), found_.end());
}

void find_pairs_all(const std::vector<Vec2>& points, double cutoff, std::vector<IndexPair>& pairs) {
  const int count = static_cast<int>(points.size());
  const double cutoff2 = cutoff * cutoff;
  for (int i = 0; i < count; ++i)
    for (int j = i + 1; j < count; ++j)
      if ((points[static_cast<std::size_t>(j)] - points[static_cast<std::size_t>(i)])
              .squaredNorm() < cutoff2)
        pairs.emplace_back(i, j);
}

}  // namespace fleetbed
