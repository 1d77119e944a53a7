#pragma once
/// \file chomp_route.h
/// Private: collision-free initial routes for InitialTrajectory::route. A straight line
/// where it is clear; otherwise a shortest 8-connected grid path (A*) through cells whose
/// clearance from every obstacle exceeds the vehicle's half width, shortened by line of
/// sight. CHOMP then only has to refine it: a straight line through a long obstacle is a
/// local minimum the projected obstacle gradient cannot leave (docs/planner.md).

#include "fleetbed/core/geometry.h"
#include "fleetbed/core/uniform_grid.h"

#include <vector>

namespace fleetbed {

/// Where a car-like vehicle cannot be right after leaving a pose forward (or right before
/// arriving at one forward): the two turning circles of radius `radius` beside the pose
/// (shrunk by one grid cell so that a grid path can still leave at a slant), and the
/// band behind the pose (ahead of it when `arriving`) between them.
struct HeadingKeepout {
  Vec2 point = Vec2::Zero();
  Vec2 direction = Vec2(1.0, 0.0);  ///< unit heading at `point`
  double radius = 0.0;              ///< m, the turning radius the route should respect
  bool arriving = false;            ///< true at a goal: the band lies ahead of the pose
};

/// Distance to the nearest obstacle surface on a uniform grid (m; negative inside). Keeps
/// its own copy of the obstacles.
class ClearanceGrid {
 public:
  /// Samples `obstacles` over `area` with cells of about `cell` m (coarsened so that the
  /// grid holds at most `max_cells` cells). Copies the obstacles.
  ClearanceGrid(const std::vector<Obstacle>& obstacles, const Bounds& area, double cell,
                int max_cells = 160000);

  /// The same, with the edges of `area` counted as walls (distance to the nearest edge).
  static ClearanceGrid walled(const std::vector<Obstacle>& obstacles, const Bounds& area,
                              double cell);

  /// A polyline from `from` to `to` (both included) whose sampled points keep at least
  /// `clearance` m from every obstacle, the straight segment when that is clear; empty when
  /// the grid has no such path.
  std::vector<Vec2> route(const Vec2& from, const Vec2& to, double clearance) const;

  /// The same, but no point of the route (other than `from` and `to`) lies in a keepout:
  /// with the keepouts of the start and goal poses the route leaves along the start
  /// heading and arrives along the goal heading. Empty when no such path exists.
  std::vector<Vec2> route(const Vec2& from, const Vec2& to, double clearance,
                          const std::vector<HeadingKeepout>& keepouts) const;

  /// Replaces every interior corner of `polyline` by a circular arc tangent to both of its
  /// segments, of `radius` where that fits in half of each segment and stays clear (at
  /// least `clearance` m from obstacles, outside `keepouts`), else of the largest radius
  /// among radius, radius/2, radius/4 that does; a corner where none does is kept. The
  /// ends are kept. Gives the initial route a curvature a car can follow.
  std::vector<Vec2> round_corners(const std::vector<Vec2>& polyline, double radius,
                                  double clearance,
                                  const std::vector<HeadingKeepout>& keepouts) const;

  /// True if `p` lies in one of `keepouts` (see HeadingKeepout; cells of this grid).
  bool in_keepout(const Vec2& p, const std::vector<HeadingKeepout>& keepouts) const;

  /// True if every point of segment a-b, sampled every half cell, keeps `clearance` m from
  /// every obstacle (exact distances, not the grid's).
  bool segment_clear(const Vec2& a, const Vec2& b, double clearance) const;

  /// segment_clear() that also keeps every sample out of `keepouts`.
  bool segment_clear(const Vec2& a, const Vec2& b, double clearance,
                     const std::vector<HeadingKeepout>& keepouts) const;

 private:
  ClearanceGrid(const std::vector<Obstacle>& obstacles, const Bounds& area, double cell,
                int max_cells, bool walls);
  int index(int x, int y) const { return static_cast<int>(grid_.index(x, y)); }
  Vec2 center(int c) const { return grid_.center(c % grid_.columns, c / grid_.columns); }
  double clearance_at(const Vec2& p) const;

  std::vector<Obstacle> obstacles_;
  Bounds area_;
  bool walls_ = false;
  UniformGrid grid_;
  std::vector<double> clearance_;  // at each cell's centre, by UniformGrid::index
};

/// Resamples a polyline at `count` points equally spaced by arc length, ends included.
std::vector<Vec2> resample_polyline(const std::vector<Vec2>& polyline, int count);

/// Length of a polyline (m).
double polyline_length(const std::vector<Vec2>& polyline);

}  // namespace fleetbed
