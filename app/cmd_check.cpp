// `fleetbed check SCENARIO --plan FILE`: judge a plan (plan.csv or a CL-CBS solution) before
// it is executed (poses, curvature, speed, footprints continuously in time). Exit 0 valid,
// 4 invalid.
#include "check_report.h"
#include "commands.h"
#include "common.h"
#include "plan_file_flags.h"

#include "fleetbed/plan/plan_check.h"
#include "fleetbed/record/external_plan.h"
#include "fleetbed/record/run_folder.h"

#include <iostream>
#include <memory>

namespace fleetbed::app {
namespace {

struct CheckOptions {
  std::string scenario;
  std::string plan;
  PlanFileFlags plan_flags;  ///< --step-time, --retime
  bool json = false;
  ScenarioOverrides overrides;
};

int run_check(const CheckOptions& opt) {
  const auto scenario = load_scenario_for_command(opt.scenario, opt.overrides);
  if (!scenario) return kExitBadInput;
  const ExternalPlanRead plan = read_plan_file_to_check(*scenario, opt.plan, opt.plan_flags);
  if (!plan.ok()) {
    std::cerr << plan.error << '\n';
    return kExitBadInput;
  }
  const std::vector<Trajectory>& ordered = plan.plan->trajectories;

  const PlanVerdict verdict = check_plan(with_plan_resolution(*scenario, plan), ordered);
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
  sub->add_option("--plan", opt->plan,
                  "the plan: fleetbed's plan.csv (FILE.csv) or a CL-CBS solution (YAML)")
      ->required();
  add_plan_file_flags(sub, opt->plan_flags);  // --plan is required
  sub->add_flag("--json", opt->json, "print the verdict and every violation as JSON");
  add_planner_override_options(sub, opt->overrides);
  sub->callback([opt, &selected] { selected = [opt] { return run_check(*opt); }; });
}

}  // namespace fleetbed::app
