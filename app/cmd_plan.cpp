// `fleetbed plan SCENARIO`: plan every vehicle with the scenario's planner (or --planner)
// and write plan.csv, convergence.csv, scenario.yaml and report.json, executing nothing.
#include "commands.h"
#include "common.h"

#include "fleetbed/plan/plan_metrics.h"
#include "fleetbed/plan/planners.h"
#include "fleetbed/record/run_folder.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

namespace fleetbed::app {
namespace {

struct PlanOptions {
  std::string scenario;
  std::string out = "out";
  ScenarioOverrides overrides;
};

/// A measured distance, or "-" when there was nothing to measure.
std::string distance_text(double v) {
  return std::isfinite(v) ? std::to_string(v) : std::string("-");
}

int run_plan(const PlanOptions& opt) {
  const auto scenario = load_scenario_for_command(opt.scenario, opt.overrides);
  if (!scenario) return kExitBadInput;

  RunRecord record;
  record.scenario = *scenario;
  record.plan = plan_scenario(*scenario);
  const PlanResult& plan = record.plan;
  if (plan.status == PlannerStatus::invalid_input) {
    std::cerr << scenario->source << ": planner: " << plan.message << '\n';
    return kExitBadInput;
  }
  write_run_folder(opt.out, record);

  const PlanMetrics m = measure_plan(*scenario, plan);
  int violations = 0;
  for (const PlanVehicleMetrics& v : m.vehicles) violations += v.violations;
  std::printf("%s: %zu vehicles, planner %s (preset %s), interference %s\n", scenario->name.c_str(),
              scenario->vehicles.size(), enum_name(scenario->planner.algorithm),
              scenario->planner.preset.c_str(), enum_name(scenario->planner.interference));
  std::printf("planner: %s after %d iterations, |grad U| = %.4g, %.3f s\n", enum_name(plan.status),
              plan.iterations, plan.final_grad_norm, plan.wall_time_s);
  std::printf("plan: min separation %s m, min obstacle clearance %s m, %d curvature violations\n",
              distance_text(m.min_separation).c_str(),
              distance_text(m.min_obstacle_clearance).c_str(), violations);
  std::printf("wrote %s/{plan.csv,convergence.csv,scenario.yaml,report.json}\n", opt.out.c_str());
  return kExitOk;
}

}  // namespace

void add_plan_command(CLI::App& app, CommandFn& selected) {
  auto opt = std::make_shared<PlanOptions>();
  CLI::App* sub = app.add_subcommand("plan", "plan every vehicle of a scenario (no execution)");
  sub->add_option("scenario", opt->scenario,
                  "scenario file (YAML); omitted: the built-in port-terminal scenario");
  sub->add_option("--out,-o", opt->out, "output folder")->capture_default_str();
  add_planner_choice_option(sub, opt->overrides);
  add_planner_override_options(sub, opt->overrides);
  sub->callback([opt, &selected] { selected = [opt] { return run_plan(*opt); }; });
}

}  // namespace fleetbed::app
