#pragma once
/// \file import_clcbs.h
/// Imports instances of the CL-CBS benchmark (APRIL-ZJU/CL-CBS, `benchmark/map*/agents*/`)
/// as fleetbed scenarios.
///
/// CL-CBS's conventions (its `src/config.yaml` and `src/cl_cbs.cpp`): an agent's pose
/// `[x, y, yaw]` is the pose of its rear axle, yaw in radians measured clockwise (the car
/// faces (cos yaw, -sin yaw)); the car is 2 m wide and reaches 2 m ahead of the rear axle and
/// 1 m behind it; its minimum turning radius is 3 m; obstacles are discs of radius 0.8 m at
/// the listed centres; only the rear axle must stay inside the map `[0, w] x [0, h]`.
/// fleetbed's poses are body centres with headings counter-clockwise, so the importer
/// negates yaw and moves the point 0.5 m forward along the heading.

#include "fleetbed/core/geometry.h"
#include "fleetbed/scenario/scenario.h"
#include "fleetbed/scenario/scenario_loader.h"

#include <optional>
#include <string>
#include <vector>

namespace fleetbed {

/// Radius of CL-CBS's disc obstacles (m, `obsRadius`).
inline constexpr double kClcbsObstacleRadius = 0.8;

/// The CL-CBS car as a fleetbed model (named `clcbs`): 3 m x 2 m, rear axle 1 m from the back,
/// minimum turning radius 3 m. fleetbed puts the rear axle wheelbase / 2 behind the body
/// centre, so the wheelbase is 1 m and the steering lock atan(1 / 3); the rear axle, which
/// pure pursuit steers, then drives exactly CL-CBS's circles.
VehicleModel clcbs_vehicle_model();

/// fleetbed's body-centre pose of a CL-CBS rear-axle pose (x, y in m; yaw in rad, clockwise).
Pose clcbs_pose_to_fleetbed(double x, double y, double yaw);

/// The CL-CBS rear-axle pose [x, y, yaw] of a fleetbed body-centre pose (the inverse).
Pose fleetbed_pose_to_clcbs(const Pose& pose);

/// World bounds that contain the footprint of every pose CL-CBS accepts in a map of size
/// `width` x `height` (rear axle anywhere inside the map, any heading).
Bounds clcbs_world_bounds(double width, double height);

/// An imported instance: the scenario, and why it cannot be executed (a start or goal
/// overlapping or touching an obstacle or another vehicle's start or goal, footprint_conflicts();
/// empty when it can). CL-CBS itself accepts such instances; fleetbed reports them instead.
struct ClcbsImport {
  Scenario scenario;
  std::vector<std::string> infeasible;
  bool valid() const { return infeasible.empty(); }
};

/// The outcome of reading a CL-CBS instance: an import, or an error with file, line, column
/// and key.
struct ClcbsImportResult {
  std::optional<ClcbsImport> import;
  std::optional<ScenarioError> error;
  bool ok() const { return import.has_value(); }
};

/// Reads a CL-CBS instance from YAML text; `file` names it in errors and the scenario is
/// named after the file's stem.
ClcbsImportResult import_clcbs_text(const std::string& text, const std::string& file);

/// Reads the CL-CBS instance file at `path`.
ClcbsImportResult import_clcbs_file(const std::string& path);

/// The reasons a scenario's starts and goals cannot be executed: a car standing at its start
/// or goal that overlaps or touches an obstacle or the world's bounds, two starts or two goals
/// that do. Touching is what the simulation counts as contact: footprints nearer than Box2D's
/// contact distance (physics::car_obstacle_contact_distance(), kCarCarContactDistance,
/// kCarWallContactDistance; 1 or 2 cm), so a car standing there collides whatever its plan.
/// Empty when none.
std::vector<std::string> footprint_conflicts(const Scenario& scenario);

}  // namespace fleetbed
