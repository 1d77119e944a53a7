#include "scenario/scenario_checks.h"

#include <cmath>
#include <set>

namespace fleetbed::detail {
namespace {

/// Collects the problems of a list of named numbers.
struct RangeChecker {
  std::string section;
  std::optional<ScenarioIssue> issue;

  void finite(const char* key, double v) {
    if (!issue && !std::isfinite(v)) issue = ScenarioIssue{section + "." + key, "must be a finite number"};
  }
  void positive(const char* key, double v) {
    finite(key, v);
    if (!issue && !(v > 0.0)) issue = ScenarioIssue{section + "." + key, "must be greater than 0"};
  }
  void non_negative(const char* key, double v) {
    finite(key, v);
    if (!issue && v < 0.0) issue = ScenarioIssue{section + "." + key, "must not be negative"};
  }
};

}  // namespace

std::optional<ScenarioIssue> check_vehicle_model(const VehicleModel& m, const std::string& key) {
  RangeChecker c{key, std::nullopt};
  c.positive("length", m.length);
  c.positive("width", m.width);
  c.positive("wheelbase", m.wheelbase);
  c.positive("max_steer_deg", m.max_steer);
  c.positive("max_speed", m.max_speed);
  c.positive("max_accel", m.max_accel);
  c.positive("max_steer_rate_deg", m.max_steer_rate);
  c.positive("mass", m.mass);
  if (!c.issue && !valid_steering_lock(m.max_steer))
    c.issue = ScenarioIssue{key + ".max_steer_deg", "must be below 90 degrees"};
  if (!c.issue && m.wheelbase > m.length)
    c.issue = ScenarioIssue{key + ".wheelbase", "must not exceed the body length"};
  return c.issue;
}

std::optional<ScenarioIssue> check_obstacle(const Obstacle& o, const std::string& key) {
  for (const Vec2& p : o.vertices)
    if (!p.allFinite()) return ScenarioIssue{key, "points must be finite numbers"};
  if (!o.center.allFinite()) return ScenarioIssue{key + ".center", "must be finite numbers"};
  switch (o.kind) {
    case ShapeKind::circle:
      if (!(o.radius > 0.0) || !std::isfinite(o.radius))
        return ScenarioIssue{key + ".radius", "must be a finite number greater than 0"};
      break;
    case ShapeKind::box:
      if (!(o.size.x() > 0.0) || !(o.size.y() > 0.0) || !o.size.allFinite())
        return ScenarioIssue{key + ".size", "both sides must be finite numbers greater than 0"};
      if (!std::isfinite(o.angle)) return ScenarioIssue{key + ".angle_deg", "must be a finite number"};
      break;
    case ShapeKind::polygon:
      if (o.vertices.size() < 3) return ScenarioIssue{key + ".points", "a polygon needs at least 3 points"};
      if (!is_convex_polygon(o.vertices))
        return ScenarioIssue{key + ".points", "the polygon must be convex, with no repeated or collinear points"};
      break;
  }
  return std::nullopt;
}

std::optional<ScenarioIssue> check_settings(const Scenario& s) {
  {
    const PlannerParams& p = s.planner;
    RangeChecker c{"planner", std::nullopt};
    if (p.waypoints < 1) c.issue = ScenarioIssue{"planner.waypoints", "must be at least 1"};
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
    if (!c.issue && p.max_iterations < 0) c.issue = ScenarioIssue{"planner.max_iterations", "must not be negative"};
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
    if (!c.issue && t.lookahead_max < t.lookahead)
      c.issue = ScenarioIssue{"tracker.lookahead_max", "must not be smaller than tracker.lookahead"};
    if (c.issue) return c.issue;
  }
  {
    const SimParams& m = s.sim;
    RangeChecker c{"sim", std::nullopt};
    c.positive("dt", m.dt);
    c.non_negative("duration", m.duration);
    c.positive("trace_dt", m.trace_dt);
    if (!c.issue && m.velocity_iterations < 1) c.issue = ScenarioIssue{"sim.velocity_iterations", "must be at least 1"};
    if (!c.issue && m.position_iterations < 1) c.issue = ScenarioIssue{"sim.position_iterations", "must be at least 1"};
    if (c.issue) return c.issue;
  }
  {
    const RenderParams& r = s.render;
    RangeChecker c{"render", std::nullopt};
    if (r.width < 16 || r.width > 8192) c.issue = ScenarioIssue{"render.width", "must be between 16 and 8192 pixels"};
    if (!c.issue && (r.height < 16 || r.height > 8192))
      c.issue = ScenarioIssue{"render.height", "must be between 16 and 8192 pixels"};
    c.positive("fps", r.fps);
    c.non_negative("margin", r.margin);
    if (c.issue) return c.issue;
  }
  return std::nullopt;
}

static std::optional<ScenarioIssue> check_pose(const Scenario& s, size_t i, const char* which, const Pose& pose) {
  const VehicleSpec& v = s.vehicles[i];
  const std::string key = "vehicles[" + std::to_string(i) + "]." + which;
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.heading))
    return ScenarioIssue{key, "must be finite numbers"};
  const auto footprint = vehicle_footprint(v.model, pose);
  if (s.world.bounds) {
    for (const Vec2& p : footprint)
      if (!s.world.bounds->contains(p))
        return ScenarioIssue{key, std::string("vehicle '") + v.name + "' " + which + " lies outside the world bounds"};
  }
  for (size_t k = 0; k < s.world.obstacles.size(); ++k) {
    if (polygon_obstacle_distance(footprint, s.world.obstacles[k]) <= 0.0)
      return ScenarioIssue{key, std::string("vehicle '") + v.name + "' " + which + " overlaps obstacle " +
                                    std::to_string(k) + " (world.obstacles[" + std::to_string(k) + "])"};
  }
  return std::nullopt;
}

std::optional<ScenarioIssue> check_geometry(const Scenario& s) {
  if (s.world.bounds) {
    const Bounds& b = *s.world.bounds;
    if (!b.min.allFinite() || !b.max.allFinite()) return ScenarioIssue{"world.bounds", "must be finite numbers"};
    if (!(b.max.x() > b.min.x()) || !(b.max.y() > b.min.y()))
      return ScenarioIssue{"world.bounds", "must be [xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax"};
  }
  for (size_t k = 0; k < s.world.obstacles.size(); ++k)
    if (auto issue = check_obstacle(s.world.obstacles[k], "world.obstacles[" + std::to_string(k) + "]")) return issue;
  if (s.vehicles.empty()) return ScenarioIssue{"vehicles", "at least one vehicle is needed"};
  std::set<std::string> names;
  for (size_t i = 0; i < s.vehicles.size(); ++i) {
    const VehicleSpec& v = s.vehicles[i];
    const std::string key = "vehicles[" + std::to_string(i) + "]";
    if (v.name.empty()) return ScenarioIssue{key + ".name", "must not be empty"};
    if (!names.insert(v.name).second) return ScenarioIssue{key + ".name", "another vehicle is already named '" + v.name + "'"};
    if (v.name.find_first_of(",\"\n\r") != std::string::npos)
      return ScenarioIssue{key + ".name", "must not contain commas, quotes or line breaks"};
    if (!v.model.point)
      if (auto issue = check_vehicle_model(v.model, key + ".model")) return issue;
    if (auto issue = check_pose(s, i, "start", v.start)) return issue;
    if (auto issue = check_pose(s, i, "goal", v.goal)) return issue;
  }
  for (size_t i = 0; i < s.vehicles.size(); ++i) {
    const auto fi = vehicle_footprint(s.vehicles[i].model, s.vehicles[i].start);
    for (size_t j = 0; j < i; ++j) {
      const auto fj = vehicle_footprint(s.vehicles[j].model, s.vehicles[j].start);
      if (convex_polygon_distance(fi, fj) <= 0.0)
        return ScenarioIssue{"vehicles[" + std::to_string(i) + "].start",
                             "vehicle '" + s.vehicles[i].name + "' overlaps vehicle '" + s.vehicles[j].name + "' at the start"};
    }
  }
  return std::nullopt;
}

}  // namespace fleetbed::detail
