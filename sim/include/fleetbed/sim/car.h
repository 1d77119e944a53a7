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

/// Applies, before a world step, the three constraints of the bicycle at once: no lateral
/// velocity at the rear axle, none at the front axle (across the front wheel turned by
/// `steer`, rad), and the rear axle's speed along the heading brought to
/// speed_toward(current, speed_command). Three constraints on the three velocities of a
/// planar body leave exactly one velocity, the kinematic bicycle's (docs/execution.md, eq.
/// CAR-1 and CAR-2): the body's linear and angular velocity are set to it, which is what
/// the constraint impulses would do, without solving for them. The body is the car's
/// rectangle, its centre of mass at its centre; |steer| < 90 deg.
void apply_bicycle_impulses(b2Body& body, const VehicleModel& model, double steer, double speed_command, double dt);

/// The same with tan(steer) given: a tracker that demanded the curvature kappa has tan of
/// its steering command at hand, L kappa, and the steering actuator is at that command
/// whenever neither its rate nor the lock held it back.
void apply_bicycle_velocity(b2Body& body, const VehicleModel& model, double tan_steer, double speed_command, double dt);

/// The car's state as the tracker sees it: centre pose, signed speed along the heading,
/// and the steering angle the caller keeps. Inline: a simulation reads every car every step.
inline VehicleState read_car_state(const b2Body& body, double steer) {
  VehicleState s;
  const b2Vec2 p = body.GetPosition();
  s.pose.x = p.x;
  s.pose.y = p.y;
  s.pose.heading = wrap_angle(body.GetAngle());
  const b2Rot& q = body.GetTransform().q;  // (cos, sin) of the angle, kept by Box2D
  const b2Vec2 v = body.GetLinearVelocity();
  s.speed = static_cast<double>(q.c) * v.x + static_cast<double>(q.s) * v.y;
  s.steer = steer;
  return s;
}

}  // namespace fleetbed::sim
