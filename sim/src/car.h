#pragma once
// Private to fleetbed::sim: the car-like body as a bicycle (DESIGN.md, Execution;
// docs/execution.md, "Car"): the steering actuator, and the velocity that makes a Box2D
// rectangle roll on its axles and follow the commanded speed within the acceleration limit.

#include "fleetbed/core/vehicle_model.h"
#include "fleetbed/track/tracker.h"

#include <box2d/box2d.h>

namespace fleetbed::sim {

/// The steering angle after one step of dt (s): it moves toward `command` (rad) by at most
/// max_steer_rate dt and stays within +/- max_steer.
double steer_toward(double current, double command, const VehicleModel& model, double dt);

/// The signed speed along the heading after one step (m/s; negative in reverse): it moves
/// toward `command`, held within [-max_reverse_speed, max_speed], by at most max_accel dt.
double speed_toward(double current, double command, const VehicleModel& model, double dt);

/// tan(steer) for the steering angle `steer` (rad) the actuator reached after `decision`:
/// at the demanded angle atan(L kappa) (neither rate nor lock held it back) it is L kappa
/// exactly, L = model.wheelbase; elsewhere std::tan(steer).
double steering_tangent(double steer, const TrackerOutput& decision, const VehicleModel& model);

/// Applies, before a world step, the three constraints of the bicycle at once: no lateral
/// velocity at the rear axle, none at the front axle (across the front wheel turned by an
/// angle of tangent `tan_steer`), and the rear axle's signed speed along the heading brought
/// to speed_toward(current, speed_command): a negative command drives the car backwards. Three
/// constraints on the three velocities of a planar body leave exactly one velocity, the kinematic
/// bicycle's (docs/execution.md, eq. CAR-1 and CAR-2): the body's linear and angular velocity are
/// set to it, which is what the constraint impulses would do, without solving for them. The body is
/// the car's rectangle, its centre of mass at its centre.
void apply_bicycle_velocity(b2Body& body, const VehicleModel& model, double tan_steer,
                            double speed_command, double dt);

/// apply_bicycle_velocity() for a steering angle `steer` (rad, |steer| < 90 deg).
void apply_bicycle_impulses(b2Body& body, const VehicleModel& model, double steer,
                            double speed_command, double dt);

/// The car's state as the tracker sees it: centre pose, signed speed along the heading,
/// the steering angle the caller keeps, and the heading's unit vector as Box2D keeps it.
VehicleState read_car_state(const b2Body& body, double steer);

}  // namespace fleetbed::sim
