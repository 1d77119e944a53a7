#pragma once
/// \file trajectory.h
/// Planned trajectories: waypoints at a uniform time step, with derived headings,
/// curvature, arc length and time-stamped path queries.

#include "fleetbed/geometry.h"

#include <string>
#include <vector>

namespace fleetbed {

/// One vehicle's trajectory: points[k] is reached at time k * dt, k = 0 ... n + 1, with
/// points[0] the start and points[n + 1] the goal.
struct Trajectory {
  std::string vehicle;
  double dt = 1.0;               ///< s between waypoints
  std::vector<Vec2> points;

  /// Time of the last waypoint (s).
  double duration() const { return dt * static_cast<double>(points.size() > 0 ? points.size() - 1 : 0); }
};

/// Heading at each waypoint (rad): direction of the chord through its neighbours, the
/// start and goal headings at the two ends. Zero-length chords keep the previous heading.
std::vector<double> waypoint_headings(const Trajectory& trajectory, double start_heading, double goal_heading);

/// Discrete (Menger) curvature at each waypoint (1/m, signed); 0 at the two ends.
std::vector<double> waypoint_curvatures(const Trajectory& trajectory);

/// Cumulative arc length at each waypoint (m); 0 at the start.
std::vector<double> cumulative_arc_length(const Trajectory& trajectory);

/// Total path length (m).
double path_length(const Trajectory& trajectory);

/// Position on the trajectory at time t (s), linear between waypoints, clamped to the ends.
Vec2 position_at_time(const Trajectory& trajectory, double t);

}  // namespace fleetbed
