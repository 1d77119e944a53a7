#pragma once
/// \file car.h
/// The car-like body as a bicycle (DESIGN.md, Execution; docs/execution.md): the steering
/// actuator, and the impulses that make a Box2D rectangle roll on its axles and follow
/// the commanded speed within the acceleration limit.

#include "fleetbed/tracker.h"
#include "fleetbed/vehicle_model.h"

#include <box2d/box2d.h>

namespace fleetbed::sim {

/// The steering angle after one step of dt (s): it moves toward `command` (rad) by at most
/// max_steer_rate dt and stays within +/- max_steer.
double steer_toward(double current, double command, const VehicleModel& model, double dt);

/// The speed along the heading after one step (m/s): it moves toward `command` by at most
/// max_accel dt.
double speed_toward(double current, double command, const VehicleModel& model, double dt);

/// Applies, before a world step, the three impulses of the bicycle at once (one 3x3
/// solve): they cancel the lateral velocity at the rear axle and at the front axle (along
/// the front wheel turned by `steer`, rad), and set the rear axle's speed along the
/// heading to speed_toward(current, speed_command). The last one is the drive force
/// (impulse / dt). The body is the car's rectangle, its centre of mass at its centre.
void apply_bicycle_impulses(b2Body& body, const VehicleModel& model, double steer, double speed_command, double dt);

/// The same with (cos, sin) of the body's angle, as a double, computed by the caller (the
/// tracker has it): `forward` must be exactly that, or the impulses are wrong.
void apply_bicycle_impulses(b2Body& body, const VehicleModel& model, double steer, double speed_command, double dt,
                            const Vec2& forward);

/// The car's state as the tracker sees it: centre pose, signed speed along the heading,
/// and the steering angle the caller keeps.
VehicleState read_car_state(const b2Body& body, double steer);

}  // namespace fleetbed::sim
