#include "plan/chomp_costs.h"

#include <cmath>

namespace fleetbed {

CostValue cubic_cost(double d, double gain, double range) {
  if (d >= range) return {};
  if (d <= 0.0) return {gain * range / 3.0 - gain * d, -gain};
  const double u = 1.0 - d / range;
  return {gain * range / 3.0 * u * u * u, -gain * u * u};
}

CostValue chomp_cost(double d, double epsilon) {
  if (d < 0.0) return {-d + 0.5 * epsilon, -1.0};
  if (d <= epsilon) {
    const double e = d - epsilon;
    return {e * e / (2.0 * epsilon), e / epsilon};
  }
  return {};
}

CostValue distance_cost(const CostShape& shape, double d) {
  if (shape.function == CostFunction::cubic) return cubic_cost(d, shape.gain, shape.range);
  return chomp_cost(d, shape.epsilon);
}

WaypointMotion waypoint_motion(const Vec2& previous, const Vec2& current, const Vec2& next,
                               double dt, VelocityScheme scheme) {
  WaypointMotion m;
  m.velocity = scheme == VelocityScheme::forward ? Vec2((next - current) / dt)
                                                 : Vec2((next - previous) / (2.0 * dt));
  m.acceleration = (next - 2.0 * current + previous) / (dt * dt);
  return m;
}

Vec2 curvature_vector(const WaypointMotion& motion) {
  const double speed2 = motion.velocity.squaredNorm();
  const Vec2 unit = motion.velocity / std::sqrt(speed2);
  const Vec2 projected = motion.acceleration - unit * unit.dot(motion.acceleration);
  return projected / speed2;
}

Vec2 arc_length_functional_gradient(const WaypointMotion& motion, double cost,
                                    const Vec2& workspace_gradient) {
  const double speed = motion.velocity.norm();
  const Vec2 unit = motion.velocity / speed;
  const Vec2 projected = workspace_gradient - unit * unit.dot(workspace_gradient);
  return speed * (projected - cost * curvature_vector(motion));
}

}  // namespace fleetbed
