#pragma once
/// \file trajectory.h
/// Planned trajectories: waypoints at a uniform time step, with derived headings,
/// curvature, arc length and time-stamped path queries.

#include "fleetbed/core/geometry.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace fleetbed {

/// The headings a trajectory was planned to leave its start and reach its goal with (rad).
struct EndHeadings {
  double start = 0.0;
  double goal = 0.0;
};

/// The direction a vehicle drives a segment of its trajectory in.
enum class Gear : signed char { forward = 1, reverse = -1 };

/// One vehicle's trajectory: points[k] is reached at time k * dt, k = 0 ... n + 1, with
/// points[0] the start and points[n + 1] the goal.
struct Trajectory {
  std::string vehicle;
  double dt = 1.0;  ///< s between waypoints
  std::vector<Vec2> points;
  /// Set by a planner that planned the start and goal headings as boundary conditions
  /// (plan_chomp with planner.endpoint_headings, car-like vehicles); unset when only the
  /// positions are fixed (thesis2015, point vehicles, the straight baseline, a plan read
  /// back from plan.csv: read_run_folder() restores them from report.json). Decides
  /// whether the ends have a curvature (waypoint_curvatures).
  std::optional<EndHeadings> end_headings;
  /// gears[k] is the gear the vehicle drives from points[k] to points[k + 1] in; empty when
  /// every segment is driven forward (fleetbed's own planners). Where the gear changes the
  /// vehicle stops and changes gear: a cusp.
  std::vector<Gear> gears;

  /// The gear of segment k (forward when gears is empty).
  Gear gear(std::size_t k) const { return gears.empty() ? Gear::forward : gears[k]; }
  /// True if any segment is driven in reverse.
  bool has_reverse() const {
    for (Gear g : gears)
      if (g == Gear::reverse) return true;
    return false;
  }

  /// Time of the last waypoint (s).
  double duration() const {
    return dt * static_cast<double>(points.size() > 0 ? points.size() - 1 : 0);
  }
};

/// Heading at each waypoint (rad): direction of the chord through its neighbours, the
/// start and goal headings at the two ends. Zero-length chords keep the previous heading.
std::vector<double> waypoint_headings(const Trajectory& trajectory, double start_heading,
                                      double goal_heading);

/// Curvature at the two ends against the given headings (1/m, signed): at the start the arc
/// leaving it along `start_heading` through the first waypoint that differs from it, at the
/// goal the arc through the last such waypoint arriving along `goal_heading`
/// (tangent_arc_curvature). 0 at an end with no distinct waypoint.
struct EndCurvatures {
  double start = 0.0;
  double goal = 0.0;
};
EndCurvatures end_curvatures(const Trajectory& trajectory, double start_heading,
                             double goal_heading);

/// Curvature at each waypoint (1/m, signed): the Menger curvature of it and its two
/// neighbours inside; at the two ends end_curvatures() against trajectory.end_headings when
/// the trajectory carries them, otherwise 0 (a plan that fixes only positions asks nothing
/// of the heading there).
std::vector<double> waypoint_curvatures(const Trajectory& trajectory);

/// Cumulative arc length at each waypoint (m); 0 at the start.
std::vector<double> cumulative_arc_length(const Trajectory& trajectory);

/// Total path length (m).
double path_length(const Trajectory& trajectory);

/// Position on the trajectory at time t (s), linear between waypoints, clamped to the ends.
Vec2 position_at_time(const Trajectory& trajectory, double t);

}  // namespace fleetbed
