#include "report.h"

#include "fleetbed/plan/plan_metrics.h"

#include <cmath>

namespace fleetbed::app {
namespace {

/// Infinite or NaN distances ("nothing to measure") are written as null.
nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

}  // namespace

nlohmann::json planner_section(const Scenario& scenario, const PlanResult& plan) {
  nlohmann::json j;
  j["preset"] = scenario.planner.preset;
  j["interference"] = enum_name(scenario.planner.interference);
  j["status"] = enum_name(plan.status);
  j["message"] = plan.message;
  j["iterations"] = plan.iterations;
  j["final_grad_norm"] = finite_or_null(plan.final_grad_norm);
  j["grad_tolerance"] = scenario.planner.grad_tolerance;
  j["wall_time_s"] = plan.wall_time_s;
  j["waypoints"] = scenario.planner.waypoints;
  j["dt"] = plan.trajectories.empty() ? 0.0 : plan.trajectories.front().dt;
  return j;
}

nlohmann::json plan_section(const Scenario& scenario, const PlanResult& plan) {
  const PlanMetrics m = measure_plan(scenario, plan);
  nlohmann::json j;
  j["min_separation"] = finite_or_null(m.min_separation);
  j["min_footprint_separation"] = finite_or_null(m.min_footprint_separation);
  j["min_obstacle_clearance"] = finite_or_null(m.min_obstacle_clearance);
  int violations = 0;
  for (const auto& v : m.vehicles) violations += v.violations;
  j["violations"] = violations;
  j["duration"] = plan.trajectories.empty() ? 0.0 : plan.trajectories.front().duration();
  return j;
}

nlohmann::json plan_vehicle_entries(const Scenario& scenario, const PlanResult& plan) {
  const PlanMetrics m = measure_plan(scenario, plan);
  nlohmann::json list = nlohmann::json::array();
  for (size_t r = 0; r < m.vehicles.size(); ++r) {
    const VehicleSpec& v = scenario.vehicles[r];
    nlohmann::json e;
    e["name"] = v.name;
    e["model"] = v.model.name;
    e["plan_curvature_max"] = m.vehicles[r].curvature_max;
    e["plan_violations"] = m.vehicles[r].violations;
    e["plan_curvature_ratio_max"] = m.vehicles[r].worst_violation;
    e["plan_end_headings"] = m.vehicles[r].ends_counted;
    const double r_min = v.model.min_turning_radius();
    e["plan_start_curvature_ratio"] = m.vehicles[r].start_curvature * r_min;
    e["plan_goal_curvature_ratio"] = m.vehicles[r].goal_curvature * r_min;
    e["max_curvature"] = finite_or_null(v.model.max_curvature());
    e["plan_length"] = m.vehicles[r].length;
    list.push_back(e);
  }
  return list;
}

std::string dump_report(const nlohmann::json& report) { return report.dump(2) + "\n"; }

}  // namespace fleetbed::app
