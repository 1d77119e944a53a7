// report.json (DESIGN.md, Measurement): its one builder, report_json(), and its one reader,
// parse_report_json(), side by side, both driven by the field tables below (as fields.h
// drives the scenario keys). The plan measurements are derived (measure_plan), so they are
// written and never read.
#include "fleetbed/plan/plan_metrics.h"
#include "fleetbed/record/run_folder.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fleetbed {
namespace {

using nlohmann::json;

// ---- Field tables: one list of keys per object, for the writer and the reader alike.

/// The planner's own keys of report.json's "planner" object.
template <class Plan, class F>
void visit_planner(Plan& p, F&& f) {
  f("status", p.status);
  f("message", p.message);
  f("iterations", p.iterations);
  f("final_grad_norm", p.final_grad_norm);
  f("wall_time_s", p.wall_time_s);
}

/// The execution's scalar keys at report.json's top level.
template <class Execution, class F>
void visit_execution(Execution& e, F&& f) {
  f("planner_choice", e.planner_choice);
  f("status", e.status);
  f("message", e.message);
  f("success", e.success);
  f("simulated_time", e.simulated_time);
  f("min_vehicle_separation", e.min_vehicle_separation);
  f("min_obstacle_clearance", e.min_obstacle_clearance);
}

template <class Warnings, class F>
void visit_warnings(Warnings& e, F&& f) {
  f("non_finite_state", e.non_finite_state);
  f("non_finite_command", e.non_finite_command);
}

template <class Collision, class F>
void visit_collision(Collision& c, F&& f) {
  f("t", c.t);
  f("a", c.a);
  f("b", c.b);
  f("kind", c.kind);
  f("x", c.x);
  f("y", c.y);
  f("relative_speed", c.relative_speed);
}

template <class Vehicle, class F>
void visit_vehicle(Vehicle& v, F&& f) {
  f("name", v.name);
  f("reached_goal", v.reached_goal);
  f("time_to_goal", v.time_to_goal);
  f("path_length", v.path_length);
  f("cross_track_rms", v.cross_track_rms);
  f("cross_track_max", v.cross_track_max);
  f("schedule_error_max", v.schedule_error_max);
  f("plan_curvature_waypoints", v.plan_violations);
  f("plan_curvature_ratio_max", v.plan_curvature_ratio_max);
  f("steer_saturation_s", v.steer_saturation_s);
  f("demanded_curvature_max", v.demanded_curvature_max);
  f("goal_distance", v.goal_distance);
  f("heading_error", v.heading_error);
  f("at_rest", v.at_rest);
  f("collisions", v.collisions);
  f("succeeded", v.succeeded);
  f("failures", v.failures);
}

template <class Timing, class F>
void visit_timing(Timing& t, F&& f) {
  f("plan_s", t.plan_s);
  f("setup_s", t.setup_s);
  f("sense_s", t.sense_s);
  f("track_s", t.track_s);
  f("record_s", t.record_s);
  f("measure_s", t.measure_s);
  f("actuate_s", t.actuate_s);
  f("step_s", t.step_s);
  f("contacts_s", t.contacts_s);
  f("total_s", t.total_s);
  f("steps", t.steps);
}

// ---- Values to JSON and back. A non-finite double is written as null (nothing to
// measure, or a diverged plan) and read back as NaN.

json to_json(const std::string& v) { return v; }
json to_json(bool v) { return v; }
json to_json(int v) { return v; }
json to_json(long v) { return v; }
json to_json(double v) { return std::isfinite(v) ? json(v) : json(); }
json to_json(const std::optional<double>& v) { return v ? to_json(*v) : json(); }
json to_json(const std::vector<std::string>& v) { return v; }
json to_json(CollisionKind v) { return collision_kind_name(v); }
json to_json(PlannerStatus v) { return enum_name(v); }

bool from_json(const json& j, std::string& v) {
  if (!j.is_string()) return false;
  v = j.get<std::string>();
  return true;
}
bool from_json(const json& j, bool& v) {
  if (!j.is_boolean()) return false;
  v = j.get<bool>();
  return true;
}
template <class Integer>
bool integer_from_json(const json& j, Integer& v) {
  if (!j.is_number_integer()) return false;
  v = j.get<Integer>();
  return true;
}
bool from_json(const json& j, int& v) { return integer_from_json(j, v); }
bool from_json(const json& j, long& v) { return integer_from_json(j, v); }
bool from_json(const json& j, double& v) {
  if (j.is_null())
    v = std::numeric_limits<double>::quiet_NaN();
  else if (j.is_number())
    v = j.get<double>();
  else
    return false;
  return true;
}
bool from_json(const json& j, std::optional<double>& v) {
  if (j.is_null()) {
    v.reset();
    return true;
  }
  double value = 0.0;
  if (!from_json(j, value)) return false;
  v = value;
  return true;
}
bool from_json(const json& j, std::vector<std::string>& v) {
  if (!j.is_array()) return false;
  v.clear();
  for (const json& item : j) {
    if (!item.is_string()) return false;
    v.push_back(item.get<std::string>());
  }
  return true;
}
bool from_json(const json& j, CollisionKind& v) {
  for (CollisionKind k : {CollisionKind::vehicle_vehicle, CollisionKind::vehicle_obstacle,
                          CollisionKind::vehicle_wall})
    if (j.is_string() && j.get<std::string>() == collision_kind_name(k)) {
      v = k;
      return true;
    }
  return false;
}
bool from_json(const json& j, PlannerStatus& v) {
  return j.is_string() && parse_enum(j.get<std::string>(), v);
}

/// The writer's visitor: each key of a table into one JSON object.
struct Put {
  json& object;
  template <class T>
  void operator()(const char* key, const T& value) const {
    object[key] = to_json(value);
  }
};

/// The reader's visitor: each key of a table from one JSON object; a missing key keeps
/// its default, the first key of the wrong type fills `error`.
struct Get {
  const json& object;
  const std::string& where;
  std::string& error;
  template <class T>
  void operator()(const char* key, T& value) const {
    if (!error.empty() || !object.contains(key)) return;
    if (!from_json(object[key], value))
      error = where + "." + key + ": unexpected value " + object[key].dump(-1).substr(0, 40);
  }
};

/// Reads the keys of `table` from the member `key` of `parent` (an object when present).
template <class Value, class Table>
std::string get_object(const json& parent, const char* key, const std::string& where, Value& value,
                       Table&& table) {
  if (!parent.contains(key)) return "";
  const json& object = parent[key];
  const std::string here = where + "." + key;
  if (!object.is_object()) return here + " is not an object";
  std::string error;
  table(value, Get{object, here, error});
  return error;
}

// ---- The plan part, measured from the scenario and the plan.

json planner_section(const Scenario& scenario, const PlanResult& plan) {
  json j;
  if (plan.status == PlannerStatus::external) {  // read from a file: no planner setting applies
    j["name"] = "external";
    j["source"] = plan.source;
    visit_planner(plan, Put{j});
    j["dt"] = plan.trajectories.empty() ? 0.0 : plan.trajectories.front().dt;
    return j;
  }
  j["preset"] = scenario.planner.preset;
  j["interference"] = enum_name(scenario.planner.interference);
  visit_planner(plan, Put{j});
  j["grad_tolerance"] = scenario.planner.grad_tolerance;
  j["waypoints"] = scenario.planner.waypoints;
  j["dt"] = plan.trajectories.empty() ? 0.0 : plan.trajectories.front().dt;
  return j;
}

json plan_section(const PlanResult& plan, const PlanMetrics& m) {
  json j;
  j["min_separation"] = to_json(m.min_separation);
  j["min_footprint_separation"] = to_json(m.min_footprint_separation);
  j["min_obstacle_clearance"] = to_json(m.min_obstacle_clearance);
  int violations = 0;
  for (const auto& v : m.vehicles) violations += v.violations;
  j["violations"] = violations;
  j["duration"] = plan.trajectories.empty() ? 0.0 : plan.trajectories.front().duration();
  return j;
}

/// Per planned vehicle: "name", "model", "max_curvature", "plan_curvature_max" (1/m),
/// "plan_curvature_ratio_max" (largest |kappa| R_min), "plan_curvature_waypoints",
/// "plan_end_headings" (the start and goal are among the counted waypoints),
/// "plan_start_curvature_ratio" and "plan_goal_curvature_ratio" (|kappa| R_min of the arcs
/// joining the end headings to the path, counted or not; 0 for a point), "plan_length".
json plan_vehicle_entries(const Scenario& scenario, const PlanMetrics& m) {
  json list = json::array();
  for (size_t r = 0; r < m.vehicles.size(); ++r) {
    const VehicleSpec& v = scenario.vehicles[r];
    const PlanVehicleMetrics& p = m.vehicles[r];
    const double r_min = v.model.min_turning_radius();
    list.push_back({{"name", v.name},
                    {"model", v.model.name},
                    {"plan_curvature_max", p.curvature_max},
                    {"plan_curvature_waypoints", p.violations},
                    {"plan_curvature_ratio_max", p.worst_violation},
                    {"plan_end_headings", p.ends_counted},
                    {"plan_start_curvature_ratio", p.start_curvature * r_min},
                    {"plan_goal_curvature_ratio", p.goal_curvature * r_min},
                    {"max_curvature", to_json(v.model.max_curvature())},
                    {"plan_length", p.length}});
  }
  return list;
}

// ---- The execution part, as sim measured it.

void put_execution(const ExecutionReport& e, json& report, json& vehicles) {
  visit_execution(e, Put{report});
  report["collision_count"] = e.collisions.size();
  json counts = json::object();
  for (CollisionKind kind : {CollisionKind::vehicle_vehicle, CollisionKind::vehicle_obstacle,
                             CollisionKind::vehicle_wall})
    counts[collision_kind_name(kind)] =
        std::count_if(e.collisions.begin(), e.collisions.end(),
                      [kind](const CollisionEvent& c) { return c.kind == kind; });
  report["collision_counts"] = counts;
  json collisions = json::array();
  for (const CollisionEvent& c : e.collisions) {
    json object;
    visit_collision(c, Put{object});
    collisions.push_back(object);
  }
  report["collisions"] = collisions;
  json warnings{{"total", e.non_finite_state + e.non_finite_command}};
  visit_warnings(e, Put{warnings});
  report["warnings"] = warnings;
  // Each vehicle's object holds its plan entries and its execution metrics; a run without
  // a plan has only the latter.
  const bool planned = !vehicles.empty();
  for (size_t i = 0; i < e.vehicles.size() && (!planned || i < vehicles.size()); ++i) {
    if (!planned) vehicles.push_back(json::object());
    visit_vehicle(e.vehicles[i], Put{vehicles[i]});
  }
  json timing;
  visit_timing(e.timing, Put{timing});
  const double sim_wall = e.timing.total_s - e.timing.plan_s;
  timing["real_time_factor"] = sim_wall > 0.0 ? json(e.simulated_time / sim_wall) : json();
  report["timing"] = timing;
}

/// Restores Trajectory::end_headings of the plans whose report entry says
/// "plan_end_headings": true, from the scenario's start and goal headings.
std::string get_end_headings(const json& vehicles, const std::string& source, RunRecord& record) {
  for (size_t i = 0; i < vehicles.size(); ++i) {
    const json& v = vehicles[i];
    const std::string where = source + ": vehicles[" + std::to_string(i) + "]";
    if (!v.is_object() || !v.contains("name") || !v["name"].is_string())
      return where + " has no name";
    if (!v.contains("plan_end_headings")) continue;
    if (!v["plan_end_headings"].is_boolean())
      return where + ".plan_end_headings is not true or false";
    if (!v["plan_end_headings"].get<bool>()) continue;
    const std::string name = v["name"].get<std::string>();
    for (Trajectory& tr : record.plan.trajectories) {
      if (tr.vehicle != name) continue;
      for (const VehicleSpec& spec : record.scenario.vehicles)
        if (spec.name == name) tr.end_headings = EndHeadings{spec.start.heading, spec.goal.heading};
    }
  }
  return "";
}

std::string get_execution(const json& report, const std::string& source, ExecutionReport& e) {
  std::string error;
  visit_execution(e, Get{report, source, error});
  if (error.empty())
    error =
        get_object(report, "warnings", source, e, [](auto& v, auto&& f) { visit_warnings(v, f); });
  if (error.empty())
    error = get_object(report, "timing", source, e.timing,
                       [](auto& v, auto&& f) { visit_timing(v, f); });
  if (!error.empty()) return error;
  if (report.contains("collisions")) {
    const json& list = report["collisions"];
    if (!list.is_array()) return source + ": collisions is not an array";
    for (size_t i = 0; i < list.size() && error.empty(); ++i) {
      const std::string where = source + ": collisions[" + std::to_string(i) + "]";
      if (!list[i].is_object()) return where + " is not an object";
      if (!list[i].contains("t")) return where + " has no t";
      CollisionEvent c;
      visit_collision(c, Get{list[i], where, error});
      e.collisions.push_back(c);
    }
  }
  if (report.contains("vehicles"))
    for (size_t i = 0; i < report["vehicles"].size() && error.empty(); ++i) {
      const json& v = report["vehicles"][i];
      if (!v.contains("reached_goal")) continue;  // planned only
      VehicleExecution vehicle;
      visit_vehicle(vehicle, Get{v, source + ": vehicles[" + std::to_string(i) + "]", error});
      e.vehicles.push_back(vehicle);
    }
  return error;
}

json plan_check_section(const PlanVerdict& verdict) {
  json out;
  out["valid"] = verdict.valid();
  out["vehicles_checked"] = verdict.vehicles_checked;
  json counts = json::object();
  for (const PlanViolationKind kind :
       {PlanViolationKind::start_pose, PlanViolationKind::goal_pose, PlanViolationKind::curvature,
        PlanViolationKind::speed, PlanViolationKind::acceleration,
        PlanViolationKind::vehicle_overlap, PlanViolationKind::obstacle_overlap,
        PlanViolationKind::wall_overlap})
    counts[plan_violation_name(kind)] = 0;
  json list = json::array();
  for (const PlanViolation& v : verdict.violations) {
    counts[plan_violation_name(v.kind)] = counts[plan_violation_name(v.kind)].get<int>() + 1;
    json entry;
    entry["kind"] = plan_violation_name(v.kind);
    entry["vehicles"] = v.vehicles;
    if (v.kind == PlanViolationKind::obstacle_overlap) entry["obstacle"] = v.obstacle;
    entry["t"] = to_json(v.time);
    entry["x"] = to_json(v.place.x());
    entry["y"] = to_json(v.place.y());
    entry["amount"] = to_json(v.amount);
    list.push_back(entry);
  }
  out["violation_counts"] = counts;
  out["violations"] = list;
  return out;
}

}  // namespace

std::string plan_verdict_json(const PlanVerdict& verdict) {
  return plan_check_section(verdict).dump(2) + "\n";
}

std::string report_json(const RunRecord& record) {
  const Scenario& scenario = record.scenario;
  const PlanMetrics metrics = measure_plan(scenario, record.plan);
  json report;
  report["scenario"] = scenario.name;
  report["planner"] = planner_section(scenario, record.plan);
  report["plan"] = plan_section(record.plan, metrics);
  report["plan_check"] = plan_check_section(check_plan(scenario, record.plan.trajectories));
  json vehicles = plan_vehicle_entries(scenario, metrics);
  if (record.execution) put_execution(*record.execution, report, vehicles);
  report["vehicles"] = vehicles;
  return report.dump(2) + "\n";
}

std::string parse_report_json(const std::string& text, RunRecord& record,
                              const std::string& source) {
  const json report = json::parse(text, nullptr, false);
  if (report.is_discarded() || !report.is_object()) return source + ": not a JSON object";
  std::string error = get_object(report, "planner", source, record.plan,
                                 [](auto& v, auto&& f) { visit_planner(v, f); });
  if (!error.empty()) return error;
  if (const auto planner = report.find("planner"); planner != report.end()) {
    const auto file = planner->find("source");  // the file an external plan was read from
    if (file != planner->end() && file->is_string()) record.plan.source = file->get<std::string>();
  }
  if (report.contains("vehicles")) {
    if (!report["vehicles"].is_array()) return source + ": vehicles is not an array";
    error = get_end_headings(report["vehicles"], source, record);
    if (!error.empty()) return error;
  }
  record.execution.reset();
  if (!report.contains("status")) return "";  // a plan alone
  ExecutionReport execution;
  error = get_execution(report, source, execution);
  if (error.empty()) record.execution = std::move(execution);
  return error;
}

}  // namespace fleetbed
