#pragma once
/// \file pair_grid.h
/// Private: the close pairs among the vehicles' waypoints of one time index, found
/// through a uniform grid (DESIGN.md, interference) so that the cost grows with the
/// number of close pairs, not with the square of the fleet.

#include "fleetbed/core/geometry.h"

#include <utility>
#include <vector>

namespace fleetbed {

/// Two vehicle indices, first < second.
using VehiclePair = std::pair<int, int>;

/// A reusable uniform grid over the points' bounding box, filled by a counting sort (no
/// hash map), so the pairs come out in one deterministic order (sorted by first, then
/// second) and a search costs O(points + close pairs).
class PairGrid {
 public:
  /// Appends to `pairs` every (i, j), i < j, with |points[i] - points[j]| < cutoff.
  /// `cell` (m) is the grid's cell size; it is raised to `cutoff` if smaller, and further
  /// when the box would need more than a few cells per point.
  void find_pairs(const std::vector<Vec2>& points, double cutoff, double cell, std::vector<VehiclePair>& pairs);

 private:
  std::vector<int> cell_of_;     ///< cell of each point
  std::vector<int> cell_start_;  ///< first slot of each cell in order_, plus an end marker
  std::vector<int> order_;       ///< point indices sorted by cell, then index
  std::vector<int> found_cursor_;  ///< fill position per cell during the sort
  std::vector<VehiclePair> found_;
};

/// The all-pairs baseline: the same result as PairGrid::find_pairs in O(n^2).
void find_pairs_all(const std::vector<Vec2>& points, double cutoff, std::vector<VehiclePair>& pairs);

}  // namespace fleetbed
