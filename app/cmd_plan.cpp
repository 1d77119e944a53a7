// `fleetbed plan SCENARIO`: plan every vehicle with CHOMP and write plan.csv,
// convergence.csv, scenario.yaml and report.json, without executing anything.
#include "commands.h"
#include "common.h"
#include "report.h"

#include "fleetbed/plan/chomp.h"
#include "fleetbed/record/output.h"
#include "fleetbed/scenario/scenario_loader.h"

#include <cstdio>
#include <iostream>
#include <memory>

namespace fleetbed::app {
namespace {

struct PlanOptions {
  std::string scenario;
  std::string out = "out";
  ScenarioOverrides overrides;
};

int run_plan(const PlanOptions& opt) {
  const auto scenario = load_scenario_for_command(opt.scenario, opt.overrides);
  if (!scenario) return kExitBadInput;

  const PlanResult plan = plan_chomp(*scenario);
  if (plan.status == PlannerStatus::invalid_input) {
    std::cerr << scenario->source << ": planner: " << plan.message << '\n';
    return kExitBadInput;
  }

  nlohmann::json report;
  report["scenario"] = scenario->name;
  report["planner"] = planner_section(*scenario, plan);
  report["plan"] = plan_section(*scenario, plan);
  report["vehicles"] = plan_vehicle_entries(*scenario, plan);

  ensure_directory(opt.out);
  write_file_atomic(join_path(opt.out, "scenario.yaml"), scenario_to_yaml(*scenario));
  write_file_atomic(join_path(opt.out, "plan.csv"), plan_csv(*scenario, plan));
  write_file_atomic(join_path(opt.out, "convergence.csv"), convergence_csv(plan));
  write_file_atomic(join_path(opt.out, "report.json"), dump_report(report));

  const auto& m = report["plan"];
  std::printf("%s: %zu vehicles, preset %s, interference %s\n", scenario->name.c_str(), scenario->vehicles.size(),
              scenario->planner.preset.c_str(), enum_name(scenario->planner.interference));
  std::printf("planner: %s after %d iterations, |grad U| = %.4g, %.3f s\n", enum_name(plan.status), plan.iterations,
              plan.final_grad_norm, plan.wall_time_s);
  auto show = [](const nlohmann::json& v) { return v.is_null() ? std::string("-") : std::to_string(v.get<double>()); };
  std::printf("plan: min separation %s m, min obstacle clearance %s m, %d curvature violations\n",
              show(m["min_separation"]).c_str(), show(m["min_obstacle_clearance"]).c_str(), m["violations"].get<int>());
  std::printf("wrote %s/{plan.csv,convergence.csv,scenario.yaml,report.json}\n", opt.out.c_str());
  return kExitOk;
}

}  // namespace

void add_plan_command(CLI::App& app, CommandFn& selected) {
  auto opt = std::make_shared<PlanOptions>();
  CLI::App* sub = app.add_subcommand("plan", "plan every vehicle of a scenario with multi-vehicle CHOMP (no execution)");
  sub->add_option("scenario", opt->scenario, "scenario file (YAML); omitted: the built-in port-terminal scenario");
  sub->add_option("--out,-o", opt->out, "output folder")->capture_default_str();
  add_planner_override_options(sub, opt->overrides);
  sub->callback([opt, &selected] { selected = [opt] { return run_plan(*opt); }; });
}

}  // namespace fleetbed::app
