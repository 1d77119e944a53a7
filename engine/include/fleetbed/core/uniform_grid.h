#pragma once
/// \file uniform_grid.h
/// The one uniform grid of fleetbed (STYLE.md 20): square cells over an axis-aligned box,
/// the items filed under each cell, and the close-pair search built on both. The planner
/// finds close waypoint pairs with it (DESIGN.md, interference) and samples its obstacle
/// clearance on it (initial routes); the simulation finds close vehicle pairs and the
/// obstacles near each vehicle with it (separation and clearance meters).

#include "fleetbed/core/geometry.h"

#include <cstddef>
#include <utility>
#include <vector>

namespace fleetbed {

/// A block of cells: columns x0..x1 and rows y0..y1, ends included.
struct GridCellRange {
  int x0 = 0;
  int x1 = -1;
  int y0 = 0;
  int y1 = -1;
};

/// Square cells of `cell` m, `columns` x `rows` of them; cell (x, y) covers
/// origin + cell * ([x, x + 1) x [y, y + 1)). Geometry only: what a cell holds is the
/// caller's (a value per cell, indexed by index(), or a GridLists).
struct UniformGrid {
  Vec2 origin = Vec2::Zero();  ///< m, lower-left corner of cell (0, 0)
  double cell = 1.0;           ///< m, side of a cell (positive)
  int columns = 1;
  int rows = 1;

  /// The grid of cells of `cell` m (positive) whose cell (0, 0) starts at area.min and
  /// that covers `area`: ceil(width / cell) columns and ceil(height / cell) rows, at least
  /// one of each.
  static UniformGrid covering(const Bounds& area, double cell);

  /// Number of cells (columns * rows).
  std::size_t cell_count() const {
    return static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows);
  }
  /// Index of cell (x, y) in row-major order (x + columns * y).
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(x) +
           static_cast<std::size_t>(columns) * static_cast<std::size_t>(y);
  }
  /// Centre of cell (x, y) (m).
  Vec2 center(int x, int y) const { return origin + cell * Vec2(x + 0.5, y + 0.5); }
  /// Column and row of the cell holding `p`, clamped to the grid (a point outside it gets
  /// the nearest border cell). `p` must be finite.
  std::pair<int, int> cell_of(const Vec2& p) const;
  /// The cells that `box` overlaps, clamped to the grid, in `range`; false (and `range`
  /// untouched) when the box lies wholly outside the grid. Safe for boxes far away.
  bool cells_overlapping(const Bounds& box, GridCellRange& range) const;
};

/// Items (0, 1, ... in the order given) filed under the cells of a UniformGrid by a
/// counting sort: no hash map, and each cell lists its items in increasing order, so that
/// whoever walks the cells meets them in one deterministic order. Reusable: build() again
/// keeps the memory.
class GridLists {
 public:
  /// Files item k under every cell of ranges[k] (an empty range files it nowhere). The
  /// ranges must lie within `grid`.
  void build(const UniformGrid& grid, const std::vector<GridCellRange>& ranges);
  /// The items of the cell with index `cell` (UniformGrid::index), as [begin, end).
  const int* begin(std::size_t cell) const { return items_.data() + start_[cell]; }
  const int* end(std::size_t cell) const { return items_.data() + start_[cell + 1]; }

 private:
  std::vector<std::size_t> start_;  // first slot of each cell in items_, plus an end marker
  std::vector<std::size_t> fill_;   // next free slot of each cell while building
  std::vector<int> items_;
};

/// Two point indices, first < second.
using IndexPair = std::pair<int, int>;

/// The close pairs among points, found through a uniform grid over their bounding box, so
/// that a search costs O(points + close pairs), not O(points^2). Reusable: keeps its
/// memory between searches.
class ClosePairFinder {
 public:
  /// Appends to `pairs` every (i, j), i < j, with |points[i] - points[j]| < cutoff, sorted by
  /// i, then j. `cell` (m) is the grid's cell size; it is raised to `cutoff` if smaller, and
  /// further when the box would need more than a few cells per point. Points that are not
  /// all finite are compared pair by pair (find_pairs_all()).
  void find_pairs(const std::vector<Vec2>& points, double cutoff, double cell,
                  std::vector<IndexPair>& pairs);

 private:
  std::vector<GridCellRange> ranges_;  // cell of each point
  GridLists lists_;
  std::vector<IndexPair> found_;
};

/// The all-pairs baseline: the same result as ClosePairFinder::find_pairs in O(n^2).
void find_pairs_all(const std::vector<Vec2>& points, double cutoff, std::vector<IndexPair>& pairs);

}  // namespace fleetbed
