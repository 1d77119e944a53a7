// The bicycle on a Box2D body (docs/execution.md, "Car").
#include "fleetbed/sim/car.h"

#include <algorithm>
#include <cmath>

namespace fleetbed::sim {

void apply_bicycle_impulses(b2Body& body, const VehicleModel& model, double steer, double speed_command, double dt) {
  apply_bicycle_velocity(body, model, std::tan(steer), speed_command, dt);
}

}  // namespace fleetbed::sim
