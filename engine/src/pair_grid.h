#pragma once
/// \file pair_grid.h
/// Private: the close pairs among the vehicles' waypoints of one time index, found
/// through a uniform grid (DESIGN.md, interference) so that the cost grows with the
/// number of close pairs, not with the square of the fleet.

#include "fleetbed/geometry.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace fleetbed {

/// Two vehicle indices, first < second.
using VehiclePair = std::pair<int, int>;

/// A reusable uniform grid. Buckets are a sorted array, not a hash map, so the pairs
/// come out in one deterministic order (sorted by first, then second).
class PairGrid {
 public:
  /// Appends to `pairs` every (i, j), i < j, with |points[i] - points[j]| < cutoff.
  /// `cell` (m) is the grid's cell size; it is raised to `cutoff` if smaller.
  void find_pairs(const std::vector<Vec2>& points, double cutoff, double cell, std::vector<VehiclePair>& pairs);

 private:
  struct Entry {
    std::int64_t cx;
    std::int64_t cy;
    int index;
  };
  std::vector<Entry> entries_;
  std::vector<VehiclePair> found_;
};

/// The all-pairs baseline: the same result as PairGrid::find_pairs in O(n^2).
void find_pairs_all(const std::vector<Vec2>& points, double cutoff, std::vector<VehiclePair>& pairs);

}  // namespace fleetbed
