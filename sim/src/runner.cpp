#include "fleetbed/sim/runner.h"

#include "fleetbed/plan/planners.h"
#include "fleetbed/sim/simulation.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace fleetbed::sim {

int RunResult::collision_count(CollisionKind kind) const {
  int n = 0;
  for (const CollisionEvent& e : collisions) n += e.kind == kind ? 1 : 0;
  return n;
}

std::optional<std::string> execution_problem(const Scenario& scenario) {
  for (const VehicleSpec& v : scenario.vehicles) {
    const VehicleModel& m = v.model;
    if (m.point)
      return "vehicle " + v.name + " uses the point model '" + m.name +
             "', which has no body to drive; replace every model with --vehicle-model agv";
    const bool sane = std::isfinite(m.length) && m.length > 0.0 && std::isfinite(m.width) &&
                      m.width > 0.0 && std::isfinite(m.wheelbase) && m.wheelbase > 0.0 &&
                      valid_steering_lock(m.max_steer) && m.max_speed > 0.0 && m.max_accel > 0.0 &&
                      m.max_steer_rate > 0.0 && m.mass > 0.0 && std::isfinite(m.max_speed) &&
                      std::isfinite(m.max_accel) && std::isfinite(m.max_steer_rate) &&
                      std::isfinite(m.mass);
    if (!sane)
      return "vehicle " + v.name +
             ": the model needs positive, finite length, width, wheelbase, max_speed, max_accel, "
             "max_steer_rate, mass "
             "and a steering lock between 0 and 90 degrees";
  }
  const SimParams& p = scenario.sim;
  if (!(p.dt > 0.0) || !std::isfinite(p.dt) || !(p.trace_dt > 0.0) || !std::isfinite(p.duration) ||
      p.duration < 0.0 || p.velocity_iterations < 1 || p.position_iterations < 1)
    return "sim: dt and trace_dt must be positive, duration finite and not negative, iterations at "
           "least 1";
  const TrackerParams& t = scenario.tracker;
  if (!(t.lookahead > 0.0) || !(t.lookahead_max >= t.lookahead) || !(t.goal_tolerance > 0.0) ||
      !(t.projection_window > 0.0) || !(t.goal_decel_fraction > 0.0) ||
      !(t.goal_decel_fraction <= 1.0) || !std::isfinite(t.lookahead_max) ||
      !std::isfinite(t.lookahead_gain) || !std::isfinite(t.speed_gain) ||
      !std::isfinite(t.projection_window))
    return "tracker: lookahead, goal_tolerance and projection_window must be positive, "
           "lookahead_max at least "
           "lookahead, goal_decel_fraction in (0, 1], every value finite";
  return std::nullopt;
}

RunResult execute_plan(const Scenario& scenario, const PlanResult& plan) {
  RunResult failed;
  failed.plan = plan;
  if (plan.status == PlannerStatus::invalid_input || plan.status == PlannerStatus::failed) {
    failed.status = RunStatus::plan_failed;
    failed.message =
        std::string("the planner gave no plan (") + enum_name(plan.status) + "): " + plan.message;
    return failed;
  }
  if (const auto problem = execution_problem(scenario)) {
    failed.status = RunStatus::invalid_input;
    failed.message = *problem;
    return failed;
  }
  try {
    Simulation simulation(scenario, plan);
    while (!simulation.finished()) simulation.step();
    return simulation.finish();
  } catch (const std::invalid_argument& e) {
    failed.status = RunStatus::invalid_input;
    failed.message = e.what();
    return failed;
  }
}

RunResult run_scenario(const Scenario& scenario, std::optional<PlannerChoice> choice) {
  const PlannerChoice planner = choice.value_or(scenario.planner.algorithm);
  if (planner == PlannerChoice::external) {
    RunResult failed;
    failed.planner = planner;
    failed.message = "run_scenario: an external plan has no planner to call; use run_plan_file()";
    return failed;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const PlanResult plan = plan_scenario(scenario, planner);
  const double plan_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RunResult run = execute_plan(scenario, plan);
  run.planner = planner;
  run.profile.plan_s = plan_s;
  run.profile.total_s += plan_s;
  return run;
}

RunResult run_external_plan(const Scenario& scenario, const PlanResult& plan) {
  RunResult run = execute_plan(scenario, plan);
  run.planner = PlannerChoice::external;
  return run;
}

RunResult run_plan_file(const Scenario& scenario, const std::string& path,
                        const ExternalPlanOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  ExternalPlanRead read = read_external_plan_file(scenario, path, options);
  const double read_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RunResult run;
  if (read.ok()) {
    read.plan->wall_time_s = read_s;
    run = run_external_plan(with_plan_resolution(scenario, read), *read.plan);
  } else {
    run.planner = PlannerChoice::external;
    run.status = RunStatus::plan_failed;
    run.message = read.error;
    run.plan.status = PlannerStatus::invalid_input;
    run.plan.message = read.error;
    run.plan.source = path;
  }
  run.profile.plan_s = read_s;
  run.profile.total_s += read_s;
  return run;
}

}  // namespace fleetbed::sim
