#pragma once
/// \file tracker.h
/// Pure-pursuit tracking of a planned trajectory by a car-like vehicle (DESIGN.md,
/// Tracking; docs/execution.md). A pure function of the vehicle's state, its plan, the
/// time and the parameters: no physics engine here. The only memory between calls is a
/// TrackerMemory (monotone progress along the path, goal latch) that the caller keeps.

#include "fleetbed/core/geometry.h"
#include "fleetbed/core/trajectory.h"
#include "fleetbed/core/vehicle_model.h"
#include "fleetbed/scenario/run_params.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace fleetbed {

/// One segment of a tracked path, laid out for the projection that every car runs at
/// every step: the segment is start + f delta, f in [0, 1].
struct PathSegment {
  Vec2 start = Vec2::Zero();          ///< m, waypoint k
  Vec2 delta = Vec2::Zero();          ///< m, waypoint k + 1 - waypoint k
  double inverse_squared_length = 0;  ///< 1/m^2, 1 / |delta|^2; 0 for a degenerate segment
  double length = 0.0;                ///< m, |delta|
  double arc_start = 0.0;             ///< m, arc length of the path at start
};

/// A stretch of a tracked path driven in one gear, between two cusps or a cusp and an end
/// (gear_stretches()): segments first_segment ... end_segment - 1.
struct PathStretch {
  std::size_t first_segment = 0;
  std::size_t end_segment = 0;  ///< one past its last segment
  Gear gear = Gear::forward;
  double end_arc = 0.0;                 ///< m, arc length at its last waypoint
  Vec2 end_point = Vec2::Zero();        ///< m, its last waypoint (a cusp or the goal)
  Vec2 end_direction = Vec2(1.0, 0.0);  ///< unit vector of travel continued past its end
  /// The same end on the rear-axle path (TrackedPath::rear_segments).
  double rear_end_arc = 0.0;                 ///< m, rear-axle arc length at its end
  Vec2 rear_end_point = Vec2::Zero();        ///< m
  Vec2 rear_end_direction = Vec2(1.0, 0.0);  ///< unit vector of travel past its end
};

/// A planned trajectory prepared for tracking: its segments with their arc length, the
/// time step, the direction in which the path is continued past its end (the last
/// non-degenerate segment's, else the goal heading), and its stretches between cusps (one
/// for a plan without reverse). Build it with make_tracked_path().
///
/// Besides the body centre's path (`segments`, which the cross-track and schedule errors
/// are measured on) it holds the path the rear axle of a bicycle of wheelbase `wheelbase`
/// drives when its centre follows the plan (`rear_segments`, one per segment, in the same
/// stretches): the rear axle is pulled along at L/2 behind the centre, moving along the
/// body's heading (a tractrix; make_tracked_path()). The tracker steers the rear axle
/// along it. With wheelbase 0 the two paths coincide.
struct TrackedPath {
  std::vector<PathSegment> segments;       ///< segment k joins waypoints k and k + 1
  std::vector<PathSegment> rear_segments;  ///< the rear axle's, segment k at time k dt
  double wheelbase = 0.0;                  ///< m, of the rear-axle path
  std::vector<PathStretch> stretches;      ///< in order; empty only without segments
  Vec2 end_point = Vec2::Zero();           ///< m, the last waypoint (zero without waypoints)
  double total_length = 0.0;               ///< m, arc length at the last waypoint
  double dt = 1.0;                         ///< s between waypoints
  Vec2 end_direction = Vec2(1.0, 0.0);     ///< unit vector
  bool has_waypoints = false;              ///< false for a trajectory without points

  /// Total length (m).
  double length() const { return total_length; }
  /// Number of segments (waypoints - 1, or 0).
  std::size_t segment_count() const { return segments.size(); }
  /// The first waypoint (zero without waypoints).
  Vec2 start_point() const { return segments.empty() ? end_point : segments.front().start; }
};

/// Prepares `trajectory` for tracking. `goal_heading` (rad) continues a path (or a stretch)
/// whose every segment has zero length. `trajectory.gears` must be empty or hold one gear
/// per segment. Without a wheelbase the rear-axle path is the centre's path itself.
TrackedPath make_tracked_path(const Trajectory& trajectory, double goal_heading);

/// Prepares `trajectory` for a car of wheelbase L (m) that starts facing `start_heading`
/// (rad): also the rear-axle path, integrated as the bicycle's (the rear axle r stays L/2
/// behind the centre c and moves towards it, r <- c - (L/2) (c - r) / |c - r|, in steps of
/// at most 5 mm along the centre's path). A forward stretch is integrated from its start,
/// the rear axle at L/2 behind the centre along the start heading (the first stretch) or
/// the stretch's first direction of travel; a reverse stretch, in which the rear axle
/// leads, from its end backwards, along the goal heading (the last stretch) or the
/// stretch's last direction of travel reversed. On an arc of radius R >= L/2 the rear
/// axle settles on the concentric circle of radius sqrt(R^2 - L^2/4), as a bicycle's does.
TrackedPath make_tracked_path(const Trajectory& trajectory, double start_heading,
                              double goal_heading, double wheelbase);

/// Where a point projects onto a path.
struct PathProjection {
  std::size_t segment = 0;  ///< index of the segment (waypoints segment .. segment + 1)
  double arc_length = 0.0;  ///< m from the path's start to the projected point
  Vec2 point = Vec2::Zero();
  double distance = 0.0;  ///< m from the query point to the projected point (cross-track)
};

/// Closest point of the path to `p`, searched only from segment `hint` forward and only
/// over segments that begin within `window` metres of path after the hint's start, and
/// always the segment after the hint (so that a segment longer than the window cannot stop
/// progress). This keeps progress monotone: a vehicle on a self-crossing path never jumps to
/// a later pass.
PathProjection project_onto_path(const TrackedPath& path, const Vec2& p, std::size_t hint,
                                 double window);

/// The point at arc length `s` (m) on the path, interpolated along its segment; before the
/// start it is the start, past the end it continues along end_direction.
Vec2 point_at_arc_length(const TrackedPath& path, double s);

/// Where the plan wants the vehicle at time t: arc length s_plan (m) and speed v_plan
/// (m/s), both linear-in-time between waypoints; v_plan = 0 before 0 and after the end.
struct PlanSchedule {
  double arc_length = 0.0;
  double speed = 0.0;
};

/// The plan's schedule at time t (s).
PlanSchedule plan_schedule_at(const TrackedPath& path, double t);

/// Lookahead distance l_d = clamp(k_v |v|, l_min, l_max) (m) for speed v (m/s).
double lookahead_distance(double speed, const TrackerParams& params);

/// Pure-pursuit curvature of the arc from the rear axle, tangent to the heading, through a
/// point at distance `distance` (m) and bearing `alpha` (rad, in the vehicle frame):
/// kappa = 2 sin(alpha) / distance (1/m). Zero for a non-positive distance.
double pure_pursuit_curvature(double alpha, double distance);

/// Steering angle of a bicycle of wheelbase L (m) that drives that arc:
/// delta = atan(2 L sin(alpha) / distance) (rad), not yet clamped to the lock.
double pure_pursuit_steer(double alpha, double distance, double wheelbase);

/// Schedule-keeping speed: v_plan + k_s (s_plan - s_vehicle), clamped to [0, v_max] (m/s).
/// A magnitude: in reverse the tracker commands its negative, v_max the max_reverse_speed.
double schedule_speed(double plan_speed, double plan_arc_length, double vehicle_arc_length,
                      double speed_gain, double max_speed);

/// Highest speed from which braking at `decel` (m/s^2) stops within `remaining` metres:
/// sqrt(2 decel remaining) (m/s); 0 when nothing remains.
double stopping_speed(double remaining, double decel);

/// The state of a vehicle as the tracker sees it. Pose of the body centre.
struct VehicleState {
  Pose pose;
  double speed = 0.0;  ///< m/s along the heading, signed
  double steer = 0.0;  ///< rad, current steering angle
  /// The unit vector (cos, sin) of pose.heading as the sensor has it, when it has one: a
  /// physics engine keeps it with the body's rotation (Box2D in float), and the tracker
  /// steers from it then. Empty: the tracker takes cos and sin of pose.heading.
  std::optional<Vec2> forward;
};

/// What the tracker remembers between calls; start from a default-constructed one. Valid
/// for one path and one set of TrackerParams.
struct TrackerMemory {
  std::size_t segment = 0;  ///< segment of the last projection (progress hint, never decreases)
  bool arrived = false;     ///< latched once the vehicle reached its goal
  /// A certificate that spares the projection its search (docs/execution.md, "Projection"):
  /// when the last full search, from `anchor`, found `segment` strictly closest, every other
  /// segment of the window was at least `margin` (m) farther. Distances to segments move by
  /// at most as much as the point, so while the centre stays within margin / 2 of the
  /// anchor no other segment can come as close, and only `segment` is projected on. The
  /// result is the full search's, bit for bit. Negative: no certificate.
  Vec2 anchor = Vec2::Zero();
  double margin = -1.0;
  std::size_t stretch = 0;  ///< the stretch being tracked (TrackedPath::stretches)
  /// The same for the rear axle's projection onto the rear-axle path.
  std::size_t rear_segment = 0;
  Vec2 rear_anchor = Vec2::Zero();
  double rear_margin = -1.0;
};

/// Slower than this (m/s) a vehicle at a cusp (within goal_tolerance of it along the path)
/// has stopped and changes gear.
constexpr double kCuspStopSpeed = 0.01;

/// One tracker decision and what it measured on the way.
struct TrackerOutput {
  double steer_cmd = 0.0;               ///< rad, demanded steering clamped to +/- max_steer
  double speed_cmd = 0.0;               ///< m/s, in [-max_reverse_speed, max_speed]
  double steer_demanded = 0.0;          ///< rad, before the clamp
  double curvature_demanded = 0.0;      ///< 1/m, signed, pure_pursuit_curvature()
  bool saturated = false;               ///< |curvature_demanded| > kappa_max
  double lookahead = 0.0;               ///< m, l_d (after the shrink towards a stretch's end)
  Vec2 lookahead_point = Vec2::Zero();  ///< on the rear-axle path
  PathProjection projection;            ///< of the body centre onto the centre's path
  PathProjection rear_projection;       ///< of the rear axle onto the rear-axle path
  double plan_arc_length = 0.0;         ///< m, s_plan(t)
  double schedule_error = 0.0;          ///< m, s_plan(t) - s_vehicle
  bool arrived = false;                 ///< at the goal: speed_cmd is 0, steering held
  TrackerMemory memory;                 ///< to pass to the next call
};

/// Shortest lookahead (m) near a stretch's end (docs/execution.md, "Lookahead"), as a
/// fraction of tracker.lookahead: the lookahead shrinks to the distance left, not below this.
constexpr double kLookaheadFloorFraction = 0.25;

/// One pure-pursuit step for a vehicle of `model` at time t (s) (DESIGN.md, Tracking;
/// docs/execution.md, "Tracker"): project the centre onto the centre's path of the stretch
/// being tracked (the cross-track and schedule errors) and the rear axle onto the rear-axle
/// path (both monotone), put the lookahead point l_d further along the rear-axle path (in
/// the direction of travel, behind the car in reverse), l_d shrunk to what is left of the
/// stretch, steer the rear-axle arc through it, keep the schedule with the speed (negative
/// in reverse), brake to rest at the stretch's end (eq. PP-4). At a cusp, stopped (below
/// kCuspStopSpeed) within tracker.goal_tolerance of it along the path, the vehicle takes
/// the next stretch in the other gear; at the goal it latches arrival within goal_tolerance
/// and stops for good. `model` must not be a point model; its wheelbase should be the
/// path's (make_tracked_path()).
TrackerOutput pure_pursuit(const TrackedPath& path, const VehicleModel& model,
                           const TrackerParams& params, const VehicleState& state, double t,
                           const TrackerMemory& memory);

}  // namespace fleetbed
