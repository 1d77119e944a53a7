#pragma once
/// \file plan_check.h
/// The plan checker: does a plan do what a car can do in this scenario, judged before it is
/// executed, the same way for every plan whatever made it (fleetbed's planners, a file, a
/// Python array). In the spirit of CommonRoad's solution checker.
///
/// A plan is valid when every vehicle
///   - starts at its start pose and ends at its goal pose (position within
///     `position_tolerance`; a plan that says which heading it leaves and reaches with,
///     Trajectory::end_headings, within `heading_tolerance` of the scenario's; the curvature
///     is judged with the scenario's headings at both ends, so the turn out of the start
///     heading and into the goal heading is part of what the plan asks);
///   - never asks for a curvature above its model's kappa_max, measured per stretch
///     between cusps (a plan's segments carry their gear, Trajectory::gears): at every
///     interior waypoint of a stretch (Menger curvature of it and its neighbours), at every
///     cusp on the path unfolded there (interior_curvature(): the car's heading must not
///     jump), and on the arcs out of the start heading and into the goal heading (along
///     heading + pi where that end is driven in reverse), within `curvature_tolerance`.
///     The curvature is the rear axle's, which the steering bounds, not the body centre's
///     that the plan lists: inside, the centre's curvature kappa_c converted as on an arc,
///     kappa_c / sqrt(1 - (kappa_c L / 2)^2); at the ends, the tangent arc of the axle itself
///     (its position at the end is exact, at the neighbouring waypoint found with the
///     heading the arc gives there), or, where the neighbour is closer than about L and that
///     does not settle, the centre's tangent arc (end_curvatures()) converted. Waypoints known
///     only to `coordinate_resolution` e (a file's rounding) are judged by the gentlest
///     curvature they allow, (|kappa| a b - 4 e) / ((a + 2 e) (b + 2 e)) for sides a and b
///     (the three points' Menger curvature is 2 h / (a b), h the middle point's offset from
///     the outer chord, and rounding moves h and each side by at most 2 e);
///   - never asks for a speed above its model's max_speed on a forward segment, nor above
///     its max_reverse_speed on a reverse one;
///   - never asks for an acceleration above its model's max_accel: with segment speeds
///     v_k = gear sign * length / dt and the car at rest before its first and after its last
///     segment (one dt each), a_k = (v_k - v_{k-1}) / dt at every waypoint k, within
///     `accel_tolerance`;
/// and no two footprints touch, and no footprint touches an obstacle or the world's bounds, at
/// any time (a footprint faces the car's heading: against its motion in reverse,
/// waypoint_headings()). Touching is what the simulation counts as contact: coming nearer than
/// Box2D's contact distance (1 cm between a car and a circle obstacle, 2 cm to a polygon, a
/// wall or another car; physics_limits.h), so a plan this checker accepts keeps every car
/// clear as Box2D holds it. That check is continuous: the footprints are sampled so that no
/// point of any footprint moves more than `sample_spacing` between samples; a gap that changes
/// at most that much between two samples and stays above the contact distance at both by
/// more than half of it cannot reach it in between, and every other interval is halved until
/// it is settled or its motion is under 1 mm. So no contact is missed, and a gap within 1 mm
/// of the contact distance may count as touching.
#include "fleetbed/core/trajectory.h"
#include "fleetbed/scenario/run_params.h"
#include "fleetbed/scenario/scenario.h"

#include <string>
#include <vector>

namespace fleetbed {

/// What a violation is about.
enum class PlanViolationKind {
  start_pose,        ///< the plan does not begin at the start
  goal_pose,         ///< the plan does not end at the goal
  curvature,         ///< tighter than the model's R_min
  speed,             ///< faster than max_speed (forward) or max_reverse_speed (reverse)
  acceleration,      ///< a speed change faster than max_accel
  vehicle_overlap,   ///< two footprints touch (nearer than Box2D's contact distance)
  obstacle_overlap,  ///< a footprint touches an obstacle (as vehicle_overlap)
  wall_overlap,      ///< a footprint touches or leaves the world's bounds
};

/// Its name in reports ("start_pose", "curvature", ...).
const char* plan_violation_name(PlanViolationKind kind);

/// One violation: what, who, when, where and by how much. For overlaps only the first
/// moment of each contiguous overlap is reported.
struct PlanViolation {
  PlanViolationKind kind = PlanViolationKind::curvature;
  std::vector<std::string> vehicles;  ///< one name, or two for vehicle_overlap
  int obstacle = -1;                  ///< index of the obstacle for obstacle_overlap
  double time = 0.0;                  ///< s into the plan
  Vec2 place = Vec2::Zero();          ///< m, where (the vehicle's reference point)
  /// By how much: m off for poses (rad for an end heading), kappa R_min for curvature (> 1),
  /// |a| / max_accel for acceleration (> 1), v / limit for speed
  /// (> 1; v itself in m/s against a limit of 0, a model that cannot reverse); for overlaps how
  /// far inside the contact distance the footprints came over the contact (m): the contact
  /// distance minus the smallest gap, so a real overlap is deeper than the contact distance.
  double amount = 0.0;
};

/// The checker's verdict.
struct PlanVerdict {
  std::vector<PlanViolation> violations;  ///< in the order vehicles, kinds, time
  int vehicles_checked = 0;
  bool valid() const { return violations.empty(); }
};

/// Checks `plan` (one trajectory per vehicle of `scenario`, in its order) against the
/// scenario. A plan with the wrong number of trajectories, or a trajectory with fewer than
/// two points, a non-positive dt or gears that are neither empty nor one per segment, is
/// reported as a start_pose violation of that vehicle.
/// Point vehicles have no footprint and no turning limit: only their poses and speed are
/// checked.
PlanVerdict check_plan(const Scenario& scenario, const std::vector<Trajectory>& plan,
                       const PlanCheckParams& params);

/// check_plan() with the scenario's own tolerances (Scenario::check, the `check:` section):
/// what `fleetbed check`, every run's `plan_check` and batches use.
PlanVerdict check_plan(const Scenario& scenario, const std::vector<Trajectory>& plan);

}  // namespace fleetbed
