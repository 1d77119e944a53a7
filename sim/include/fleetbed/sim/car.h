#pragma once
/// \file car.h
/// The car-like body as a bicycle (DESIGN.md, Execution; docs/execution.md): the steering
/// actuator, and the impulses that make a Box2D rectangle roll on its axles and follow
/// the commanded speed within the acceleration limit.

#include "fleetbed/track/tracker.h"
#include "fleetbed/core/vehicle_model.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>

namespace fleetbed::sim {

/// The steering angle after one step of dt (s): it moves toward `command` (rad) by at most
/// max_steer_rate dt and stays within +/- max_steer. Inline, as the two below: a simulation
/// runs them for every car at every step.
inline double steer_toward(double current, double command, const VehicleModel& model, double dt) {
  const double max_change = model.max_steer_rate * dt;
  const double change = command - current;
  // Within reach the command itself (current + (command - current) need not round to it).
  const double next = std::abs(change) <= max_change ? command : current + std::clamp(change, -max_change, max_change);
  return std::clamp(next, -model.max_steer, model.max_steer);
}

/// The speed along the heading after one step (m/s): it moves toward `command` by at most
/// max_accel dt.
inline double speed_toward(double current, double command, const VehicleModel& model, double dt) {
  const double max_change = model.max_accel * dt;
  return current + std::clamp(command - current, -max_change, max_change);
}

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
inline void apply_bicycle_velocity(b2Body& body, const VehicleModel& model, double tan_steer, double speed_command,
                                   double dt) {
  // The body's rotation holds (cos, sin) of its angle already: no trigonometry here.
  const b2Rot& q = body.GetTransform().q;
  const double fx = q.c;
  const double fy = q.s;
  const b2Vec2 lv = body.GetLinearVelocity();
  // Drive: the rear axle's speed along the heading (w x r adds only a lateral part there).
  const double u = speed_toward(fx * lv.x + fy * lv.y, speed_command, model, dt);
  // The three constraints of eq. CAR-1 leave one velocity, the kinematic bicycle's (eq.
  // CAR-2): rear axle along f at u, w = u tan(delta) / L, so the centre, L/2 ahead of the
  // rear axle, moves at u f + w (L/2) n with n = (-fy, fx). Their impulses change the
  // velocity to exactly that, whatever the mass and inertia.
  const double w = u * tan_steer / model.wheelbase;
  const double lateral = 0.5 * model.wheelbase * w;
  body.SetLinearVelocity(b2Vec2(static_cast<float>(u * fx - lateral * fy), static_cast<float>(u * fy + lateral * fx)));
  body.SetAngularVelocity(static_cast<float>(w));
}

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
