// `fleetbed run [SCENARIO] [--plan FILE]`: plan (or read a plan made elsewhere), execute the
// plan in Box2D with car-like bodies steered by pure pursuit, measure, and write
// scenario.yaml, plan.csv, convergence.csv, trace.csv and report.json (DESIGN.md, Execution
// and Measurement; docs/interop.md for external plans).
#include "cli_checks.h"
#include "commands.h"
#include "common.h"
#include "plan_file_flags.h"
#include "render_options.h"

#include "fleetbed/record/files.h"
#include "fleetbed/record/run_folder.h"
#include "fleetbed/sim/run_report.h"
#include "fleetbed/sim/runner.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <utility>

namespace fleetbed::app {
namespace {

struct RunOptions {
  std::string scenario;
  std::string out = "out";
  std::string plan;          ///< an external plan file (plan.csv or a CL-CBS solution)
  PlanFileFlags plan_flags;  ///< --step-time, --retime
  ScenarioOverrides overrides;
  RenderOptions render;  ///< --video, --frames, --figures, --fps, --size
};

std::string metres(const std::optional<double>& v) {
  if (!v) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f m", *v);
  return buf;
}

int collisions_of_kind(const ExecutionReport& e, CollisionKind kind) {
  return static_cast<int>(
      std::count_if(e.collisions.begin(), e.collisions.end(),
                    [kind](const CollisionEvent& c) { return c.kind == kind; }));
}

void print_summary(const RunRecord& record, const std::string& out) {
  const Scenario& scenario = record.scenario;
  const PlanResult& plan = record.plan;
  const ExecutionReport& run = *record.execution;
  if (plan.status == PlannerStatus::external)
    std::printf("%s: %zu vehicles, external plan %s: %s\n", scenario.name.c_str(),
                scenario.vehicles.size(), plan.source.c_str(), plan.message.c_str());
  else
    std::printf("%s: %zu vehicles, planner %s (preset %s): %s after %d iterations, %.3f s\n",
                scenario.name.c_str(), scenario.vehicles.size(), run.planner_choice.c_str(),
                scenario.planner.preset.c_str(), enum_name(plan.status), plan.iterations,
                plan.wall_time_s);
  const double sim_wall = run.timing.total_s - run.timing.plan_s;
  std::printf("run: %s, %.2f s simulated in %.3f s (%.0fx real time)%s%s\n", run.status.c_str(),
              run.simulated_time, sim_wall, sim_wall > 0.0 ? run.simulated_time / sim_wall : 0.0,
              run.message.empty() ? "" : ": ", run.message.c_str());
  std::printf("collisions: %zu (vehicle-vehicle %d, vehicle-obstacle %d, vehicle-wall %d)\n",
              run.collisions.size(), collisions_of_kind(run, CollisionKind::vehicle_vehicle),
              collisions_of_kind(run, CollisionKind::vehicle_obstacle),
              collisions_of_kind(run, CollisionKind::vehicle_wall));
  for (const CollisionEvent& e : run.collisions)
    std::printf("  t = %.2f s  %s  %s / %s at (%.2f, %.2f), %.2f m/s\n", e.t,
                collision_kind_name(e.kind), e.a.c_str(), e.b.c_str(), e.x, e.y, e.relative_speed);
  std::printf("min vehicle separation %s, min obstacle clearance %s\n",
              metres(run.min_vehicle_separation).c_str(),
              metres(run.min_obstacle_clearance).c_str());
  for (const VehicleExecution& v : run.vehicles) {
    char goal[48];
    if (v.time_to_goal)
      std::snprintf(goal, sizeof goal, "goal at %.2f s", *v.time_to_goal);
    else
      std::snprintf(goal, sizeof goal, "goal NOT reached");
    std::string outcome = v.succeeded ? "succeeded" : "failed:";
    for (const std::string& why : v.failures) outcome += " " + why;
    std::printf(
        "  %-12s %s, cross-track rms %.3f max %.3f m, schedule error max %.3f m, steer "
        "saturation %.2f s (worst kappa R_min %.2f); at the end %.3f m and %.1f deg off the "
        "goal%s: %s\n",
        v.name.c_str(), goal, v.cross_track_rms, v.cross_track_max, v.schedule_error_max,
        v.steer_saturation_s, v.demanded_curvature_max, v.goal_distance,
        rad_to_deg(v.heading_error), v.at_rest ? ", at rest" : ", moving", outcome.c_str());
  }
  const int warnings = run.non_finite_state + run.non_finite_command;
  if (warnings > 0) std::printf("warnings: %d numerical (see report.json)\n", warnings);
  const PlanVerdict verdict = check_plan(scenario, plan.trajectories);
  std::printf("plan check: %s (%zu violations)\n", verdict.valid() ? "valid" : "invalid",
              verdict.violations.size());
  std::printf("success: %s (goal within %.3f m and %.1f deg, at rest, no contact)\n",
              run.success ? "yes" : "no", scenario.tracker.goal_tolerance,
              rad_to_deg(scenario.tracker.heading_tolerance));
  std::printf("wrote %s/{scenario.yaml,plan.csv,convergence.csv,trace.csv,report.json}\n",
              out.c_str());
}

int run_run(const RunOptions& opt) {
  const auto scenario = load_scenario_for_command(opt.scenario, opt.overrides);
  if (!scenario) return kExitBadInput;
  if (const auto problem = sim::execution_problem(*scenario)) {
    std::cerr << scenario->source << ": " << *problem << '\n';
    return kExitBadInput;
  }
  if (const auto problem = render_request_problem(opt.render, *scenario)) {  // before any file
    std::cerr << "command line: " << *problem << '\n';
    return kExitBadInput;
  }

  const ExternalPlanOptions plan_options = plan_file_options(opt.plan_flags);
  sim::RunResult run = opt.plan.empty() ? sim::run_scenario(*scenario)
                                        : sim::run_plan_file(*scenario, opt.plan, plan_options);
  if (run.status == sim::RunStatus::plan_failed || run.status == sim::RunStatus::invalid_input) {
    // The plan reader's errors name the plan file; the others concern the scenario.
    const bool plan_file_error = !opt.plan.empty() && run.status == sim::RunStatus::plan_failed;
    std::cerr << (plan_file_error ? "" : scenario->source + ": ") << run.message << '\n';
    return kExitBadInput;
  }

  const RunRecord record = sim::run_record(
      opt.plan.empty() ? *scenario : with_plan_file_resolution(*scenario, opt.plan, plan_options),
      std::move(run));
  write_run_folder(opt.out, record);
  print_summary(record, opt.out);
  // A collision or a missed goal is a result, not an error: exit 0 unless rendering failed.
  RenderOptions render = opt.render;
  render.report_json = join_path(opt.out, "report.json");  // gains the GL context used
  return render_run_outputs(render, record, opt.out);
}

}  // namespace

void add_run_command(CLI::App& app, CommandFn& selected) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand(
      "run", "plan a scenario, execute it in Box2D with car-like bodies, and measure it");
  sub->add_option("scenario", opt->scenario,
                  "scenario file (YAML); omitted: the built-in port-terminal scenario");
  sub->add_option("--out,-o", opt->out, "output folder")->capture_default_str();
  CLI::Option* planner = add_planner_choice_option(sub, opt->overrides);
  CLI::Option* plan =
      sub->add_option("--plan", opt->plan,
                      "execute this plan instead of planning: fleetbed's plan.csv (FILE.csv) or "
                      "a CL-CBS solution (YAML); docs/interop.md")
          ->excludes(planner);
  add_plan_file_flags(sub, opt->plan_flags, plan);
  sub->add_option("--vehicle-model", opt->overrides.vehicle_model,
                  "replace every vehicle's model by a named one (e.g. agv: drive the point-robot "
                  "thesis cases)");
  sub->add_option("--duration", opt->overrides.duration,
                  "simulated seconds (default: the plan's duration + 20 s)")
      ->check(number_between(0.0, limits::kMaxSimDuration, true));
  add_planner_override_options(sub, opt->overrides);
  add_render_flags(sub, opt->render);
  sub->callback([opt, &selected] { selected = [opt] { return run_run(*opt); }; });
}

}  // namespace fleetbed::app
