#pragma once
/// \file scenario.h
/// A scenario: the world, the vehicles with their start and goal poses and models, and
/// every setting of the planner, tracker, simulation, renderer and plan checker. Constant
/// during a run.

#include "fleetbed/core/geometry.h"
#include "fleetbed/core/vehicle_model.h"
#include "fleetbed/scenario/planner_params.h"
#include "fleetbed/scenario/run_params.h"

#include <optional>
#include <string>
#include <vector>

namespace fleetbed {

/// One vehicle of the fleet.
struct VehicleSpec {
  std::string name;
  Pose start;
  Pose goal;
  VehicleModel model;
};

/// Static surroundings: optional walls around `bounds` and convex obstacles.
struct World {
  std::optional<Bounds> bounds;
  std::vector<Obstacle> obstacles;
};

/// A complete scenario, as loaded from a YAML file (see scenarios/README.md).
struct Scenario {
  std::string name = "unnamed";
  std::string source;  ///< file it was loaded from, for messages
  World world;
  std::vector<VehicleSpec> vehicles;
  PlannerParams planner;
  TrackerParams tracker;
  SimParams sim;
  RenderParams render;
  PlanCheckParams check;  ///< the plan checker's tolerances
};

/// Visits every key of an inline vehicle model (see fields.h).
template <class V>
void visit_fields(VehicleModel& m, V&& v) {
  v("length", m.length, "m, body length along the heading");
  v("width", m.width, "m, body width");
  v("wheelbase", m.wheelbase, "m, rear axle to front axle");
  v("max_steer_deg", Degrees{m.max_steer}, "deg, steering lock");
  v("max_speed", m.max_speed, "m/s, top speed");
  v("max_reverse_speed", m.max_reverse_speed, "m/s, top speed in reverse (0: cannot reverse)");
  v("max_accel", m.max_accel, "m/s^2, drive and brake limit");
  v("max_steer_rate_deg", Degrees{m.max_steer_rate}, "deg/s, steering rate limit");
  v("mass", m.mass, "kg");
}

}  // namespace fleetbed
