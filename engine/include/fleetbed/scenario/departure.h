#pragma once
/// \file departure.h
/// Whether a car can leave a start, or reach a goal, driving forward: the footprint swept
/// along an arc of the minimum turning radius (left or right at full lock) or straight,
/// checked against obstacles, walls and other footprints. The generators
/// (generators.h) place only starts and goals that pass unleaveable_end(). Forward only:
/// the default planner does not plan reverse segments, so a start that can only be left
/// in reverse would trap it.

#include "fleetbed/core/geometry.h"
#include "fleetbed/core/vehicle_model.h"
#include "fleetbed/scenario/scenario.h"

#include <optional>
#include <string>
#include <vector>

namespace fleetbed {

/// The steering of a departure or arrival arc: full lock left, straight, full lock right.
enum class ArcTurn { left, straight, right };

/// Which end of its trip a pose is. At a start the arc begins (the car drives away from
/// it, forward); at a goal the arc ends (the car arrives at it, forward).
enum class TripEnd { start, goal };

/// The three turns, in the order departure checks try them.
constexpr ArcTurn kArcTurns[] = {ArcTurn::left, ArcTurn::straight, ArcTurn::right};

/// m: the sweep is sampled so that no point of the body moves more than twice this
/// between two samples, and every sampled footprint is grown by this, so the grown
/// samples cover the continuous sweep. A sweep that passes within this of something may
/// be called blocked; a sweep that touches something is never called clear.
constexpr double kSweepTolerance = 0.01;

/// The length (m, travelled by the rear axle) over which a generated start must be
/// leaveable and a generated goal reachable: a quarter turn at full lock,
/// pi/2 * min_turning_radius() (1.795 m for the agv). Zero for the point model, which
/// has no turning limit.
double departure_distance(const VehicleModel& model);

/// The body-centre poses of a car driving `distance` m forward out of `pose`
/// (TripEnd::start) or the last `distance` m forward into `pose` (TripEnd::goal), its rear
/// axle on a circle of radius min_turning_radius() (the bicycle at full lock; the body
/// centre, wheelbase / 2 ahead of the axle, then runs on a circle of radius
/// hypot(R_min, wheelbase / 2)) or on a straight line. `samples` + 1 poses evenly spaced
/// in rear-axle travel, from the start pose onward, or ending at the goal pose;
/// `samples` >= 1. The point model drives straight whatever `turn` says.
std::vector<Pose> arc_poses(const VehicleModel& model, const Pose& pose, TripEnd end, ArcTurn turn,
                            double distance, int samples);

/// True if the footprint (vehicle_footprint()) swept along the arc of arc_poses() over
/// `distance` m keeps clear of every obstacle of `world`, inside its bounds (when it has
/// walls), and clear of every convex counter-clockwise polygon of `keep_out` (e.g. other
/// vehicles' footprints at their starts and goals); conservative by kSweepTolerance.
/// Touching counts as blocked.
bool leave_arc_clear(const VehicleModel& model, const Pose& pose, TripEnd end, ArcTurn turn,
                     double distance, const World& world,
                     const std::vector<std::vector<Vec2>>& keep_out);

/// True if at least one of the three arcs (left, straight, right) is leave_arc_clear().
bool departure_clear(const VehicleModel& model, const Pose& pose, TripEnd end, double distance,
                     const World& world, const std::vector<std::vector<Vec2>>& keep_out);

/// The first vehicle end of `scenario` that a car cannot leave (start) or reach (goal)
/// forward over departure_distance() on any of the three arcs, with its sweep clear of the
/// obstacles, the walls and the footprints of the cars standing there at that moment:
/// every other vehicle at its start when this one leaves, at its goal when this one
/// arrives (a start on another's way in, or a goal on another's way out, only asks for an
/// order, as in an antipodal swap, where each goal is another vehicle's start). As
/// "vehicle 'agv2' goal cannot be reached forward ..."; starts are checked first.
/// nullopt when every start can be left and every goal reached.
std::optional<std::string> unleaveable_end(const Scenario& scenario);

}  // namespace fleetbed
