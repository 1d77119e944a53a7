// The bicycle on a Box2D body (docs/execution.md, "Car").
#include "car.h"

#include <algorithm>
#include <cmath>

namespace fleetbed::sim {

double steer_toward(double current, double command, const VehicleModel& model, double dt) {
  const double max_change = model.max_steer_rate * dt;
  const double change = command - current;
  // Within reach the command itself (current + (command - current) need not round to it).
  const double next = std::abs(change) <= max_change
                          ? command
                          : current + std::clamp(change, -max_change, max_change);
  return std::clamp(next, -model.max_steer, model.max_steer);
}

double speed_toward(double current, double command, const VehicleModel& model, double dt) {
  const double max_change = model.max_accel * dt;
  const double target = std::clamp(command, -model.max_reverse_speed, model.max_speed);
  return current + std::clamp(target - current, -max_change, max_change);
}

double steering_tangent(double steer, const TrackerOutput& decision, const VehicleModel& model) {
  return steer == decision.steer_demanded ? model.wheelbase * decision.curvature_demanded
                                          : std::tan(steer);
}

void apply_bicycle_velocity(b2Body& body, const VehicleModel& model, double tan_steer,
                            double speed_command, double dt) {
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
  body.SetLinearVelocity(
      b2Vec2(static_cast<float>(u * fx - lateral * fy), static_cast<float>(u * fy + lateral * fx)));
  body.SetAngularVelocity(static_cast<float>(w));
}

void apply_bicycle_impulses(b2Body& body, const VehicleModel& model, double steer,
                            double speed_command, double dt) {
  apply_bicycle_velocity(body, model, std::tan(steer), speed_command, dt);
}

VehicleState read_car_state(const b2Body& body, double steer) {
  VehicleState s;
  const b2Vec2 p = body.GetPosition();
  s.pose.x = p.x;
  s.pose.y = p.y;
  s.pose.heading = wrap_angle(body.GetAngle());
  const b2Rot& q = body.GetTransform().q;  // (cos, sin) of the angle, kept by Box2D
  const b2Vec2 v = body.GetLinearVelocity();
  s.speed = static_cast<double>(q.c) * v.x + static_cast<double>(q.s) * v.y;
  s.steer = steer;
  s.forward = Vec2(q.c, q.s);
  return s;
}

}  // namespace fleetbed::sim
