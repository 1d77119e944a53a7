#include "plan_file_flags.h"

#include "cli_checks.h"

namespace fleetbed::app {

ExternalPlanOptions plan_file_options(const PlanFileFlags& flags) {
  ExternalPlanOptions options;
  options.step_time = flags.step_time;
  if (flags.retime) options.retime = RetimeOptions{};
  return options;
}

ExternalPlanRead read_plan_file_to_check(const Scenario& scenario, const std::string& path,
                                         const PlanFileFlags& flags) {
  ExternalPlanOptions options = plan_file_options(flags);
  options.require_every_vehicle = false;  // a vehicle without a plan is the checker's verdict
  return read_external_plan_file(scenario, path, options);
}

void add_plan_file_flags(CLI::App* sub, PlanFileFlags& flags, CLI::Option* plan) {
  sub->add_flag("--retime", flags.retime,
                "retime CL-CBS solutions: rest to rest per stretch between cusps and waits, at "
                "0.9 max_accel (docs/interop.md)");
  CLI::Option* step_time =
      sub->add_option("--step-time", flags.step_time,
                      "s per step of a CL-CBS solution (default: the smallest at which no step "
                      "needs more than the vehicle's max_speed)")
          ->check(number_between(0.0, 3600.0, true));
  if (plan) step_time->needs(plan);
}

}  // namespace fleetbed::app
