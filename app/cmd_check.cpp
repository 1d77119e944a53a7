// `fleetbed check SCENARIO --plan FILE`: judge a plan before it is executed (poses,
// curvature, speed, footprints continuously in time). Exit 0 valid, 4 invalid.
#include "check_report.h"
#include "commands.h"
#include "common.h"

#include "fleetbed/plan/plan_check.h"
#include "fleetbed/record/files.h"
#include "fleetbed/record/output.h"
#include "fleetbed/record/run_folder.h"

#include <iostream>
#include <map>
#include <memory>

namespace fleetbed::app {
namespace {

struct CheckOptions {
  std::string scenario;
  std::string plan;
  bool json = false;
  ScenarioOverrides overrides;
};

/// The plan's trajectories in the scenario's vehicle order (an empty trajectory for a
/// vehicle the plan leaves out); nullopt and a message for a vehicle the scenario lacks.
std::optional<std::vector<Trajectory>> in_scenario_order(const Scenario& scenario,
                                                         std::vector<Trajectory> plan,
                                                         const std::string& source) {
  std::map<std::string, Trajectory> by_name;
  for (Trajectory& t : plan) {
    const std::string name = t.vehicle;
    by_name.emplace(name, std::move(t));
  }
  std::vector<Trajectory> ordered;
  for (const VehicleSpec& v : scenario.vehicles) {
    auto it = by_name.find(v.name);
    ordered.push_back(it == by_name.end() ? Trajectory{} : std::move(it->second));
    if (it != by_name.end()) by_name.erase(it);
  }
  if (!by_name.empty()) {
    std::cerr << source << ": vehicle '" << by_name.begin()->first << "' is not in the scenario\n";
    return std::nullopt;
  }
  return ordered;
}

int run_check(const CheckOptions& opt) {
  const auto scenario = load_scenario_for_command(opt.scenario, opt.overrides);
  if (!scenario) return kExitBadInput;
  const std::optional<std::string> text = read_file_if_exists(opt.plan);
  if (!text) {
    std::cerr << opt.plan << ": no such plan file\n";
    return kExitBadInput;
  }
  RunFileRead<std::vector<Trajectory>> plan = parse_plan_csv(*text, opt.plan);
  if (!plan.ok()) {
    std::cerr << plan.error << '\n';
    return kExitBadInput;
  }
  const auto ordered = in_scenario_order(*scenario, std::move(plan.value), opt.plan);
  if (!ordered) return kExitBadInput;

  const PlanVerdict verdict = check_plan(*scenario, *ordered);
  if (opt.json) {
    std::cout << plan_verdict_json(verdict);
  } else {
    std::cout << plan_check_summary(verdict);
  }
  return verdict.valid() ? kExitOk : kExitInvalidPlan;
}

}  // namespace

void add_check_command(CLI::App& app, CommandFn& selected) {
  auto opt = std::make_shared<CheckOptions>();
  CLI::App* sub = app.add_subcommand(
      "check", "check a plan against a scenario before execution; exit 0 valid, 4 invalid");
  sub->add_option("scenario", opt->scenario, "scenario file")->required();
  sub->add_option("--plan", opt->plan, "the plan: fleetbed's plan.csv")->required();
  sub->add_flag("--json", opt->json, "print the verdict and every violation as JSON");
  add_planner_override_options(sub, opt->overrides);
  sub->callback([opt, &selected] { selected = [opt] { return run_check(*opt); }; });
}

}  // namespace fleetbed::app
