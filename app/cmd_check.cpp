// `fleetbed check SCENARIO --plan FILE`: judge a plan (plan.csv or a CL-CBS solution) before
// it is executed (poses, curvature, speed, footprints continuously in time). Exit 0 valid,
// 4 invalid.
#include "check_report.h"
#include "commands.h"
#include "common.h"

#include "cli_checks.h"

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
  double step_time = 0.0;  ///< s per CL-CBS step; 0 = the smallest within max_speed
  bool json = false;
  bool retime = false;  ///< retime a CL-CBS solution (ExternalPlanOptions::retime)
  ScenarioOverrides overrides;
};

int run_check(const CheckOptions& opt) {
  const auto scenario = load_scenario_for_command(opt.scenario, opt.overrides);
  if (!scenario) return kExitBadInput;
  ExternalPlanOptions options;
  options.step_time = opt.step_time;
  if (opt.retime) options.retime = RetimeOptions{};
  options.require_every_vehicle = false;  // a vehicle without a plan is the checker's verdict
  const ExternalPlanRead plan = read_external_plan_file(*scenario, opt.plan, options);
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
  sub->add_option("--step-time", opt->step_time,
                  "s per step of a CL-CBS solution (default: the smallest at which no step "
                  "needs more than the vehicle's max_speed)")
      ->check(number_between(0.0, 3600.0, true));
  sub->add_flag("--retime", opt->retime,
                "retime a CL-CBS solution: rest to rest per stretch between cusps and waits, at "
                "0.9 max_accel (docs/interop.md)");
  sub->add_flag("--json", opt->json, "print the verdict and every violation as JSON");
  add_planner_override_options(sub, opt->overrides);
  sub->callback([opt, &selected] { selected = [opt] { return run_check(*opt); }; });
}

}  // namespace fleetbed::app
