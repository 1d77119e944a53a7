// The bicycle on a Box2D body (docs/execution.md, "Car").
#include "fleetbed/sim/car.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace fleetbed::sim {

double steer_toward(double current, double command, const VehicleModel& model, double dt) {
  const double max_change = model.max_steer_rate * dt;
  const double next = current + std::clamp(command - current, -max_change, max_change);
  return std::clamp(next, -model.max_steer, model.max_steer);
}

double speed_toward(double current, double command, const VehicleModel& model, double dt) {
  const double max_change = model.max_accel * dt;
  return current + std::clamp(command - current, -max_change, max_change);
}

void apply_bicycle_impulses(b2Body& body, const VehicleModel& model, double steer, double speed_command, double dt) {
  const double heading = body.GetAngle();
  apply_bicycle_impulses(body, model, steer, speed_command, dt, Vec2(std::cos(heading), std::sin(heading)));
}

void apply_bicycle_impulses(b2Body& body, const VehicleModel& model, double steer, double speed_command, double dt,
                            const Vec2& heading_unit) {
  const double heading = body.GetAngle();
  const Eigen::Vector2d forward = heading_unit;
  const Eigen::Vector2d left(-forward.y(), forward.x());
  const Eigen::Vector2d front_left(-std::sin(heading + steer), std::cos(heading + steer));
  const b2Vec2 c = body.GetWorldCenter();
  const Eigen::Vector2d centre(c.x, c.y);
  const b2Vec2 lv = body.GetLinearVelocity();
  const Eigen::Vector2d v(lv.x, lv.y);
  const double w = body.GetAngularVelocity();
  const double inv_mass = 1.0 / body.GetMass();
  const double inv_inertia = 1.0 / body.GetInertia();

  // Three velocity constraints j: at the offset r_j from the centre, along n_j, the point's
  // velocity n_j . (v + w x r_j) = n_j . v + w (r_j x n_j) must equal target_j.
  const Eigen::Vector2d rear = -0.5 * model.wheelbase * forward;
  const Eigen::Vector2d front = 0.5 * model.wheelbase * forward;
  const Eigen::Vector2d offsets[3] = {rear, front, rear};
  const Eigen::Vector2d directions[3] = {left, front_left, forward};
  const double rear_speed = forward.dot(v);  // the rear axle's speed along the heading (w x r is lateral)
  const Eigen::Vector3d target(0.0, 0.0, speed_toward(rear_speed, speed_command, model, dt));

  Eigen::Vector3d moment;  // r_j x n_j
  Eigen::Vector3d current;
  for (int j = 0; j < 3; ++j) {
    const Eigen::Vector2d& r = offsets[j];
    const Eigen::Vector2d& n = directions[j];
    moment[j] = r.x() * n.y() - r.y() * n.x();
    current[j] = n.dot(v) + w * moment[j];
  }
  // Effective mass K = J M^-1 J^T; non-singular for |steer| < 90 deg (docs/execution.md).
  Eigen::Matrix3d k;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) k(i, j) = inv_mass * directions[i].dot(directions[j]) + inv_inertia * moment[i] * moment[j];
  const Eigen::Vector3d impulse = k.inverse() * (target - current);  // closed-form 3x3 inverse

  b2Vec2 linear(0.0f, 0.0f);
  double angular = 0.0;
  for (int j = 0; j < 3; ++j) {
    linear.x += static_cast<float>(impulse[j] * directions[j].x());
    linear.y += static_cast<float>(impulse[j] * directions[j].y());
    angular += impulse[j] * moment[j];
  }
  // The summed impulse about the centre is the same as the three applied at their points.
  body.ApplyLinearImpulseToCenter(linear, true);
  body.ApplyAngularImpulse(static_cast<float>(angular), true);
}

VehicleState read_car_state(const b2Body& body, double steer) {
  VehicleState s;
  const b2Vec2 p = body.GetPosition();
  s.pose.x = p.x;
  s.pose.y = p.y;
  s.pose.heading = wrap_angle(body.GetAngle());
  const b2Vec2 v = body.GetLinearVelocity();
  s.speed = std::cos(body.GetAngle()) * v.x + std::sin(body.GetAngle()) * v.y;
  s.steer = steer;
  return s;
}

}  // namespace fleetbed::sim
