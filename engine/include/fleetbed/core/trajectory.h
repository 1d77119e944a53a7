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

/// +1 for forward, -1 for reverse: the sign of the speed along the heading in that gear.
inline double gear_sign(Gear gear) { return gear == Gear::reverse ? -1.0 : 1.0; }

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

/// A maximal run of segments driven in one gear: waypoints `first` ... `last` (segments
/// first ... last - 1). Consecutive stretches share their cusp waypoint.
struct GearStretch {
  std::size_t first = 0;
  std::size_t last = 0;
  Gear gear = Gear::forward;
};

/// The stretches between the cusps of `trajectory`, in order: one forward stretch over the
/// whole trajectory when it has no gears, none when it has fewer than two waypoints.
/// `trajectory.gears` must be empty or hold one gear per segment.
std::vector<GearStretch> gear_stretches(const Trajectory& trajectory);

/// True if interior waypoint k is a cusp: the segments before and after it have different
/// gears (the vehicle stops there and changes gear).
bool is_cusp(const Trajectory& trajectory, std::size_t k);

/// Heading of the car at each waypoint (rad): the start and goal headings at the two ends;
/// inside, the direction of the chord through its neighbours, plus pi where the waypoint is
/// driven in reverse (the car faces away from its motion). At a cusp the chord is that of
/// the unfolded path (the waypoint after it mirrored through it, unfolded_next()), in the
/// gear the car arrives in. Zero-length chords keep the previous heading.
///
/// `wheelbase` > 0 (a car-like vehicle): the points are the body centre's, which leads the
/// rear axle by wheelbase / 2, and the heading is the bicycle's: on an arc the centre moves
/// bicycle_slip() off the body's heading, towards the inside of the turn forward and the
/// outside in reverse, so the chord direction is turned back by it (interior_curvature() of
/// the waypoint). Exact on every arc of the rear axle, the straight included; 0: the chord.
std::vector<double> waypoint_headings(const Trajectory& trajectory, double start_heading,
                                      double goal_heading, double wheelbase = 0.0);

/// The angle (rad, signed as the curvature) between the direction a car's body centre moves
/// in and its heading when the centre runs a circle of curvature `kappa_centre` (1/m) and
/// the rear axle lies wheelbase / 2 behind it: asin(kappa_centre * wheelbase / 2), the
/// centre's radius R_c against the rear axle's sqrt(R_c^2 - wheelbase^2 / 4). 0 for
/// wheelbase 0; |kappa_centre| >= 2 / wheelbase, which no car can drive, gives +-pi / 2.
double bicycle_slip(double kappa_centre, double wheelbase);

/// The waypoint after cusp k mirrored through it, 2 points[k] - points[k + 1]: the path
/// unfolded at the cusp, along which the car's heading turns as it does on the folded path.
Vec2 unfolded_next(const Trajectory& trajectory, std::size_t k);

/// Curvature at the two ends against the given car headings (1/m, signed): at the start the
/// arc leaving it along `start_heading` through the first waypoint that differs from it, at
/// the goal the arc through the last such waypoint arriving along `goal_heading`
/// (tangent_arc_curvature). An end driven in reverse leaves or arrives along the heading +
/// pi. 0 at an end with no distinct waypoint.
struct EndCurvatures {
  double start = 0.0;
  double goal = 0.0;
};
EndCurvatures end_curvatures(const Trajectory& trajectory, double start_heading,
                             double goal_heading);

/// Curvature at interior waypoint k (1/m, signed, 0 < k < last): Menger of it and its neighbours;
/// at a cusp of the last earlier waypoint apart from it (a car may wait there), it and
/// unfolded_next(). The one rule of waypoint_curvatures() and the plan checker.
double interior_curvature(const Trajectory& trajectory, std::size_t k);

/// Curvature at each waypoint (1/m, signed, of the path in the direction of motion),
/// measured per stretch between cusps: the Menger curvature of it and its two neighbours
/// inside a stretch; at a cusp, whose folded corner is no curve, the Menger curvature of the
/// unfolded path (the previous waypoint, the cusp, unfolded_next()), which is what the car's
/// heading must turn through there; at the two ends end_curvatures() against
/// trajectory.end_headings when the trajectory carries them, otherwise 0 (a plan that fixes
/// only positions asks nothing of the heading there).
std::vector<double> waypoint_curvatures(const Trajectory& trajectory);

/// Cumulative arc length at each waypoint (m); 0 at the start.
std::vector<double> cumulative_arc_length(const Trajectory& trajectory);

/// Total path length (m).
double path_length(const Trajectory& trajectory);

/// Position on the trajectory at time t (s), linear between waypoints, clamped to the ends.
Vec2 position_at_time(const Trajectory& trajectory, double t);

}  // namespace fleetbed
