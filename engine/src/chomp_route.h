#pragma once
/// \file chomp_route.h
/// Private: collision-free initial routes for InitialTrajectory::route. A straight line
/// where it is clear; otherwise a shortest 8-connected grid path (A*) through cells whose
/// clearance from every obstacle exceeds the vehicle's half width, shortened by line of
/// sight. CHOMP then only has to refine it: a straight line through a long obstacle is a
/// local minimum the projected obstacle gradient cannot leave (docs/planner.md).

#include "fleetbed/geometry.h"

#include <vector>

namespace fleetbed {

/// Distance to the nearest obstacle surface on a uniform grid (m; negative inside).
class ClearanceGrid {
 public:
  /// Samples `obstacles` over `area` with cells of about `cell` m (coarsened so that the
  /// grid holds at most `max_cells` cells).
  ClearanceGrid(const std::vector<Obstacle>& obstacles, const Bounds& area, double cell, int max_cells = 160000);

  /// A polyline from `from` to `to` (both included) whose sampled points keep at least
  /// `clearance` m from every obstacle, the straight segment when that is clear; empty when
  /// the grid has no such path.
  std::vector<Vec2> route(const Vec2& from, const Vec2& to, double clearance) const;

  /// True if every point of segment a-b, sampled every half cell, keeps `clearance` m from
  /// every obstacle (exact distances, not the grid's).
  bool segment_clear(const Vec2& a, const Vec2& b, double clearance) const;

 private:
  int index(int x, int y) const { return y * nx_ + x; }
  Vec2 center(int x, int y) const;
  double clearance_at(const Vec2& p) const;

  const std::vector<Obstacle>* obstacles_;
  Bounds area_;
  double cell_ = 1.0;
  int nx_ = 0;
  int ny_ = 0;
  std::vector<double> clearance_;
};

/// Resamples a polyline at `count` points equally spaced by arc length, ends included.
std::vector<Vec2> resample_polyline(const std::vector<Vec2>& polyline, int count);

/// Length of a polyline (m).
double polyline_length(const std::vector<Vec2>& polyline);

}  // namespace fleetbed
