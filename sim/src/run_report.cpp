#include "fleetbed/sim/run_report.h"

#include <cmath>
#include <utility>

namespace fleetbed::sim {

namespace {

/// A distance that was not measured, or is not finite, is left out.
std::optional<double> finite(const std::optional<double>& value) {
  if (value && std::isfinite(*value)) return value;
  return std::nullopt;
}

VehicleExecution vehicle_execution(const VehicleMetrics& m) {
  VehicleExecution v;
  v.name = m.name;
  v.reached_goal = m.reached_goal;
  if (m.reached_goal) v.time_to_goal = m.time_to_goal;
  v.path_length = m.path_length;
  v.cross_track_rms = m.cross_track_rms;
  v.cross_track_max = m.cross_track_max;
  v.schedule_error_max = m.schedule_error_max;
  v.plan_violations = m.plan_violations;
  v.plan_curvature_ratio_max = m.plan_curvature_ratio_max;
  v.steer_saturation_s = m.steer_saturation_s;
  v.demanded_curvature_max = m.demanded_curvature_max;
  v.goal_distance = m.outcome.goal_distance;
  v.heading_error = m.outcome.heading_error;
  v.at_rest = m.outcome.at_rest;
  v.collisions = m.outcome.collisions;
  v.succeeded = m.outcome.succeeded();
  for (VehicleFailure f : m.outcome.failures) v.failures.emplace_back(enum_name(f));
  return v;
}

RunTiming run_timing(const RunProfile& p) {
  RunTiming t;
  t.plan_s = p.plan_s;
  t.setup_s = p.setup_s;
  t.sense_s = p.sense_s;
  t.track_s = p.track_s;
  t.record_s = p.record_s;
  t.measure_s = p.measure_s;
  t.actuate_s = p.actuate_s;
  t.step_s = p.step_s;
  t.contacts_s = p.contacts_s;
  t.total_s = p.total_s;
  t.steps = p.steps;
  return t;
}

}  // namespace

ExecutionReport execution_report(const RunResult& run) {
  ExecutionReport e;
  e.planner_choice = enum_name(run.planner);
  e.status = enum_name(run.status);
  e.message = run.message;
  e.success = run.success;
  e.simulated_time = run.simulated_time;
  e.collisions = run.collisions;
  e.min_vehicle_separation = finite(run.min_vehicle_separation);
  e.min_obstacle_clearance = finite(run.min_obstacle_clearance);
  e.non_finite_state = run.warnings.non_finite_state;
  e.non_finite_command = run.warnings.non_finite_command;
  for (const VehicleMetrics& m : run.vehicles) e.vehicles.push_back(vehicle_execution(m));
  e.timing = run_timing(run.profile);
  return e;
}

RunRecord run_record(const Scenario& scenario, RunResult run) {
  RunRecord record;
  record.scenario = scenario;
  record.execution = execution_report(run);
  record.plan = std::move(run.plan);
  record.trace = std::move(run.trace);
  return record;
}

}  // namespace fleetbed::sim
