#include "scenario/scenario_checks.h"

#include "fleetbed/core/physics_limits.h"
#include "fleetbed/scenario/scenario_loader.h"

#include <cmath>
#include <cstdio>
#include <set>

namespace fleetbed::detail {

std::string format_limit(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

namespace {

/// Collects the problems of a list of named numbers.
struct RangeChecker {
  std::string section;
  std::optional<ScenarioIssue> issue;

  void finite(const char* key, double v) {
    if (!issue && !std::isfinite(v))
      issue = ScenarioIssue{section + "." + key, "must be a finite number"};
  }
  void positive(const char* key, double v) {
    finite(key, v);
    if (!issue && !(v > 0.0)) issue = ScenarioIssue{section + "." + key, "must be greater than 0"};
  }
  void non_negative(const char* key, double v) {
    finite(key, v);
    if (!issue && v < 0.0) issue = ScenarioIssue{section + "." + key, "must not be negative"};
  }
  /// lo <= v <= hi, with the unit of the key in the message.
  void between(const char* key, double v, double lo, double hi, const char* unit = "") {
    finite(key, v);
    if (!issue && !(v >= lo && v <= hi))
      issue = ScenarioIssue{section + "." + key, "must be between " + format_limit(lo) + " and " +
                                                     format_limit(hi) + unit};
  }
  void at_most(const char* key, double v, double hi, const char* unit = "") {
    if (!issue && v > hi)
      issue = ScenarioIssue{section + "." + key, "must be at most " + format_limit(hi) + unit};
  }
};

bool within_range(const Vec2& p) {
  return physics::within_coordinate_range(p.x()) && physics::within_coordinate_range(p.y());
}

std::string obstacle_key(const Obstacle& o, size_t index) {
  const char* kind = o.kind == ShapeKind::circle ? "circle"
                     : o.kind == ShapeKind::box  ? "box"
                                                 : "polygon";
  return "world.obstacles[" + std::to_string(index) + "]." + kind;
}

}  // namespace

std::string coordinate_message() {
  return "coordinates must lie within +-" + format_limit(physics::kMaxCoordinate) +
         " m (Box2D computes in float)";
}

std::string polygon_size_message() {
  return "a polygon may have at most " + std::to_string(limits::kMaxPolygonPoints) +
         " points (use a circle for a round outline)";
}

std::string obstacle_count_message() {
  return "a scenario may have at most " + std::to_string(limits::kMaxObstacles) + " obstacles";
}

std::string vehicle_count_message() {
  return "a scenario may have at most " + std::to_string(limits::kMaxVehicles) + " vehicles";
}

std::optional<ScenarioIssue> check_vehicle_model(const VehicleModel& m, const std::string& key) {
  RangeChecker c{key, std::nullopt};
  c.positive("length", m.length);
  c.positive("width", m.width);
  c.positive("wheelbase", m.wheelbase);
  c.positive("max_steer_deg", m.max_steer);
  c.positive("max_speed", m.max_speed);
  c.non_negative("max_reverse_speed", m.max_reverse_speed);
  c.positive("max_accel", m.max_accel);
  c.positive("max_steer_rate_deg", m.max_steer_rate);
  c.positive("mass", m.mass);
  if (!c.issue && !valid_steering_lock(m.max_steer))
    c.issue = ScenarioIssue{key + ".max_steer_deg", "must be below 90 degrees"};
  if (!c.issue && m.wheelbase > m.length)
    c.issue = ScenarioIssue{key + ".wheelbase", "must not exceed the body length"};
  c.at_most("length", m.length, limits::kMaxVehicleSize, " m");
  c.at_most("width", m.width, limits::kMaxVehicleSize, " m");
  if (!c.issue && !m.point)
    if (auto problem = physics::rectangle_problem(m.length, m.width))
      c.issue = ScenarioIssue{key + (m.width < m.length ? ".width" : ".length"),
                              "the body is too small for Box2D: " + *problem};
  return c.issue;
}

std::optional<ScenarioIssue> check_obstacle(const Obstacle& o, const std::string& key) {
  for (const Vec2& p : o.vertices)
    if (!p.allFinite()) return ScenarioIssue{key, "points must be finite numbers"};
  if (!o.center.allFinite()) return ScenarioIssue{key + ".center", "must be finite numbers"};
  for (const Vec2& p : o.vertices)
    if (!physics::within_coordinate_range(p.x()) || !physics::within_coordinate_range(p.y()))
      return ScenarioIssue{key, coordinate_message()};
  if (!physics::within_coordinate_range(o.center.x()) ||
      !physics::within_coordinate_range(o.center.y()))
    return ScenarioIssue{key + ".center", coordinate_message()};
  switch (o.kind) {
    case ShapeKind::circle:
      if (!(o.radius > 0.0) || !std::isfinite(o.radius))
        return ScenarioIssue{key + ".radius", "must be a finite number greater than 0"};
      if (!physics::within_coordinate_range(o.radius))
        return ScenarioIssue{key + ".radius", coordinate_message()};
      break;
    case ShapeKind::box:
      if (!(o.size.x() > 0.0) || !(o.size.y() > 0.0) || !o.size.allFinite())
        return ScenarioIssue{key + ".size", "both sides must be finite numbers greater than 0"};
      if (!std::isfinite(o.angle))
        return ScenarioIssue{key + ".angle_deg", "must be a finite number"};
      if (auto problem = physics::rectangle_problem(o.size.x(), o.size.y()))
        return ScenarioIssue{key + ".size", "the box is too thin for Box2D: " + *problem};
      break;
    case ShapeKind::polygon:
      if (o.vertices.size() < 3)
        return ScenarioIssue{key + ".points", "a polygon needs at least 3 points"};
      if (!is_convex_polygon(o.vertices))
        return ScenarioIssue{key + ".points",
                             "the polygon must be convex, with no repeated or collinear points"};
      if (o.vertices.size() > limits::kMaxPolygonPoints)
        return ScenarioIssue{key + ".points", polygon_size_message()};
      if (auto problem = physics::polygon_problem(o.vertices))
        return ScenarioIssue{key + ".points", "the polygon is too thin for Box2D: " + *problem};
      break;
  }
  return std::nullopt;
}

std::optional<ScenarioIssue> check_settings(const Scenario& s) {
  {
    const PlannerParams& p = s.planner;
    RangeChecker c{"planner", std::nullopt};
    if (p.algorithm == PlannerChoice::external)
      c.issue = ScenarioIssue{"planner.algorithm",
                              "external is not a planner: run a plan file with --plan or --plans"};
    if (!c.issue && p.waypoints < 1)
      c.issue = ScenarioIssue{"planner.waypoints", "must be at least 1"};
    c.non_negative("dt", p.dt);
    c.positive("cruise_speed_fraction", p.cruise_speed_fraction);
    c.non_negative("smoothness_weight", p.smoothness_weight);
    c.non_negative("interference_weight", p.interference_weight);
    c.non_negative("curvature_weight", p.curvature_weight);
    c.positive("eta", p.eta);
    c.non_negative("obstacle_gain", p.obstacle_gain);
    c.positive("obstacle_range", p.obstacle_range);
    c.positive("obstacle_epsilon", p.obstacle_epsilon);
    c.non_negative("interference_gain", p.interference_gain);
    c.positive("interference_range", p.interference_range);
    c.positive("interference_epsilon", p.interference_epsilon);
    c.non_negative("safety_margin", p.safety_margin);
    c.positive("grad_tolerance", p.grad_tolerance);
    if (!c.issue && p.max_iterations < 0)
      c.issue = ScenarioIssue{"planner.max_iterations", "must not be negative"};
    c.at_most("waypoints", p.waypoints, limits::kMaxWaypoints);
    c.at_most("max_iterations", p.max_iterations, limits::kMaxPlannerIterations);
    c.at_most("dt", p.dt, limits::kMaxSimDuration, " s");
    if (!c.issue && p.dt != 0.0 && p.dt < limits::kMinSimDt)
      c.issue = ScenarioIssue{"planner.dt", "must be 0 (chosen from the distance) or at least " +
                                                format_limit(limits::kMinSimDt) + " s"};
    c.non_negative("grid_cell", p.grid_cell);
    if (c.issue) return c.issue;
  }
  {
    const TrackerParams& t = s.tracker;
    RangeChecker c{"tracker", std::nullopt};
    c.positive("lookahead", t.lookahead);
    c.positive("lookahead_max", t.lookahead_max);
    c.non_negative("lookahead_gain", t.lookahead_gain);
    c.non_negative("speed_gain", t.speed_gain);
    c.positive("goal_tolerance", t.goal_tolerance);
    c.positive("heading_tolerance", t.heading_tolerance);
    c.at_most("heading_tolerance", t.heading_tolerance, kPi, " rad");
    if (!c.issue && t.lookahead_max < t.lookahead)
      c.issue =
          ScenarioIssue{"tracker.lookahead_max", "must not be smaller than tracker.lookahead"};
    if (c.issue) return c.issue;
  }
  {
    const SimParams& m = s.sim;
    RangeChecker c{"sim", std::nullopt};
    c.positive("dt", m.dt);
    c.non_negative("duration", m.duration);
    c.positive("trace_dt", m.trace_dt);
    if (!c.issue && m.velocity_iterations < 1)
      c.issue = ScenarioIssue{"sim.velocity_iterations", "must be at least 1"};
    if (!c.issue && m.position_iterations < 1)
      c.issue = ScenarioIssue{"sim.position_iterations", "must be at least 1"};
    c.between("dt", m.dt, limits::kMinSimDt, limits::kMaxSimDt, " s");
    c.at_most("duration", m.duration, limits::kMaxSimDuration, " s");
    c.at_most("trace_dt", m.trace_dt, limits::kMaxSimDuration, " s");
    c.at_most("velocity_iterations", m.velocity_iterations, limits::kMaxSolverIterations);
    c.at_most("position_iterations", m.position_iterations, limits::kMaxSolverIterations);
    if (c.issue) return c.issue;
  }
  {
    const RenderParams& r = s.render;
    RangeChecker c{"render", std::nullopt};
    c.between("width", r.width, limits::kMinFrameSize, limits::kMaxFrameSize, " pixels");
    c.between("height", r.height, limits::kMinFrameSize, limits::kMaxFrameSize, " pixels");
    c.between("fps", r.fps, limits::kMinRenderFps, limits::kMaxRenderFps, " frames per second");
    c.non_negative("margin", r.margin);
    if (c.issue) return c.issue;
  }
  {
    const PlanCheckParams& k = s.check;
    RangeChecker c{"check", std::nullopt};
    c.positive("position_tolerance", k.position_tolerance);
    c.positive("heading_tolerance", k.heading_tolerance);
    c.at_most("heading_tolerance", k.heading_tolerance, kPi, " rad");
    c.non_negative("curvature_tolerance", k.curvature_tolerance);
    c.non_negative("speed_tolerance", k.speed_tolerance);
    c.non_negative("accel_tolerance", k.accel_tolerance);
    c.positive("sample_spacing", k.sample_spacing);
    c.between("sample_spacing", k.sample_spacing, limits::kMinSampleSpacing,
              limits::kMaxSampleSpacing, " m");
    c.non_negative("coordinate_resolution", k.coordinate_resolution);
    if (c.issue) return c.issue;
  }
  return std::nullopt;
}

std::optional<ScenarioIssue> check_run_length(const Scenario& s) {
  const PlannerParams& p = s.planner;
  const SimParams& m = s.sim;
  // The plan's duration: (n + 1) dt, or with dt 0 at least the straight distance at the
  // cruise speed (the route may be longer, never shorter).
  double plan = 0.0;
  std::string plan_key = "planner.dt";
  if (p.dt > 0.0) {
    plan = (p.waypoints + 1.0) * p.dt;
  } else {
    for (size_t i = 0; i < s.vehicles.size(); ++i) {
      const VehicleSpec& v = s.vehicles[i];
      const double t = (v.goal.position() - v.start.position()).norm() /
                       (p.cruise_speed_fraction * v.model.max_speed);
      if (!(t <= plan)) {
        plan = t;
        plan_key = "vehicles[" + std::to_string(i) + "].goal";
      }
    }
  }
  const std::string limit = format_limit(limits::kMaxSimDuration) + " s";
  if (!(plan <= limits::kMaxSimDuration))
    return ScenarioIssue{plan_key, "the plan would last " + format_limit(plan) +
                                       " s (waypoints x dt, or distance / cruise speed); at most " +
                                       limit};
  const bool given = m.duration > 0.0;
  const double duration = given ? m.duration : plan + 20.0;  // the simulation's default
  const std::string duration_key = given ? "sim.duration" : plan_key;
  if (!(duration <= limits::kMaxSimDuration))
    return ScenarioIssue{duration_key,
                         "the run would last " + format_limit(duration) + " s; at most " + limit};
  const double steps = duration / m.dt;
  if (!(steps <= limits::kMaxSimSteps))
    return ScenarioIssue{"sim.dt", "the run would take " + format_limit(steps) +
                                       " physics steps (" + format_limit(duration) +
                                       " s / dt); at most " + format_limit(limits::kMaxSimSteps)};
  const double samples = (duration / m.trace_dt + 2.0) * static_cast<double>(s.vehicles.size());
  if (!(samples <= limits::kMaxTraceSamples))
    return ScenarioIssue{"sim.trace_dt", "the trace would hold " + format_limit(samples) +
                                             " samples (duration / trace_dt x vehicles); at most " +
                                             format_limit(limits::kMaxTraceSamples)};
  return std::nullopt;
}

StandingVehicle::StandingVehicle(const VehicleModel& model, const Pose& pose)
    : car(!model.point), footprint(vehicle_footprint(model, pose)) {}

namespace {

std::optional<StandingContact> touching(double gap, double contact) {
  if (gap <= contact) return StandingContact{gap, contact};
  return std::nullopt;
}

}  // namespace

std::optional<StandingContact> standing_contact(const StandingVehicle& v, const Obstacle& o) {
  return touching(polygon_obstacle_distance(v.footprint, o),
                  v.car ? physics::car_obstacle_contact_distance(o) : 0.0);
}

std::optional<StandingContact> standing_contact(const StandingVehicle& v, const Bounds& walls) {
  if (!v.car) return std::nullopt;
  return touching(margin_inside(walls, v.footprint), physics::kCarWallContactDistance);
}

std::optional<StandingContact> standing_contact(const StandingVehicle& a,
                                                const StandingVehicle& b) {
  return touching(convex_polygon_distance(a.footprint, b.footprint),
                  a.car && b.car ? physics::kCarCarContactDistance : 0.0);
}

static std::optional<ScenarioIssue> check_pose(const Scenario& s, size_t i, const char* which,
                                               const Pose& pose, PlacementCheck placement) {
  const VehicleSpec& v = s.vehicles[i];
  const std::string key = "vehicles[" + std::to_string(i) + "]." + which;
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.heading))
    return ScenarioIssue{key, "must be finite numbers"};
  if (!within_range(pose.position())) return ScenarioIssue{key, coordinate_message()};
  const StandingVehicle standing(v.model, pose);
  if (s.world.bounds && margin_inside(*s.world.bounds, standing.footprint) < 0.0)
    return ScenarioIssue{
        key, std::string("vehicle '") + v.name + "' " + which + " lies outside the world bounds"};
  if (placement == PlacementCheck::off) return std::nullopt;
  for (size_t k = 0; k < s.world.obstacles.size(); ++k)
    if (const auto c = standing_contact(standing, s.world.obstacles[k]))
      return ScenarioIssue{key, std::string("vehicle '") + v.name + "' " + which + " " +
                                    physics::contact_verb(c->gap) + " obstacle " +
                                    std::to_string(k) + " (world.obstacles[" + std::to_string(k) +
                                    "])" + physics::contact_detail(c->gap, c->contact)};
  if (s.world.bounds)
    if (const auto c = standing_contact(standing, *s.world.bounds))
      return ScenarioIssue{key, std::string("vehicle '") + v.name + "' " + which +
                                    " touches the world bounds" +
                                    physics::contact_detail(c->gap, c->contact)};
  return std::nullopt;
}

std::optional<ScenarioIssue> check_geometry(const Scenario& s, PlacementCheck placement) {
  if (s.world.bounds) {
    const Bounds& b = *s.world.bounds;
    if (!b.min.allFinite() || !b.max.allFinite())
      return ScenarioIssue{"world.bounds", "must be finite numbers"};
    if (!(b.max.x() > b.min.x()) || !(b.max.y() > b.min.y()))
      return ScenarioIssue{"world.bounds",
                           "must be [xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax"};
    if (!within_range(b.min) || !within_range(b.max))
      return ScenarioIssue{"world.bounds", coordinate_message()};
  }
  if (s.world.obstacles.size() > limits::kMaxObstacles)
    return ScenarioIssue{"world.obstacles", obstacle_count_message()};
  for (size_t k = 0; k < s.world.obstacles.size(); ++k)
    if (auto issue = check_obstacle(s.world.obstacles[k], obstacle_key(s.world.obstacles[k], k)))
      return issue;
  if (s.vehicles.empty()) return ScenarioIssue{"vehicles", "at least one vehicle is needed"};
  if (s.vehicles.size() > limits::kMaxVehicles)
    return ScenarioIssue{"vehicles", vehicle_count_message()};
  std::set<std::string> names;
  for (size_t i = 0; i < s.vehicles.size(); ++i) {
    const VehicleSpec& v = s.vehicles[i];
    const std::string key = "vehicles[" + std::to_string(i) + "]";
    if (v.name.empty()) return ScenarioIssue{key + ".name", "must not be empty"};
    if (!names.insert(v.name).second)
      return ScenarioIssue{key + ".name", "another vehicle is already named '" + v.name + "'"};
    if (v.name.find_first_of(",\"\n\r") != std::string::npos)
      return ScenarioIssue{key + ".name", "must not contain commas, quotes or line breaks"};
    if (!v.model.point)
      if (auto issue = check_vehicle_model(v.model, key + ".model")) return issue;
    if (auto issue = check_pose(s, i, "start", v.start, placement)) return issue;
    if (auto issue = check_pose(s, i, "goal", v.goal, placement)) return issue;
  }
  if (placement == PlacementCheck::off) return std::nullopt;
  std::vector<StandingVehicle> starts;
  for (const VehicleSpec& v : s.vehicles) starts.emplace_back(v.model, v.start);
  for (size_t i = 0; i < s.vehicles.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (const auto c = standing_contact(starts[i], starts[j]))
        return ScenarioIssue{"vehicles[" + std::to_string(i) + "].start",
                             "vehicle '" + s.vehicles[i].name + "' " +
                                 physics::contact_verb(c->gap) + " vehicle '" + s.vehicles[j].name +
                                 "' at the start" + physics::contact_detail(c->gap, c->contact)};
  return std::nullopt;
}

}  // namespace fleetbed::detail
