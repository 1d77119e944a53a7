// `fleetbed batch` and `fleetbed merge`: headless parallel batches of runs, their
// statistics, shards and their merge (docs/batch.md).
#include "batch_steps.h"
#include "cli_checks.h"
#include "commands.h"
#include "common.h"
#include "plan_file_flags.h"
#include "render_options.h"

#include "fleetbed/record/external_plan.h"
#include "fleetbed/record/files.h"
#include "fleetbed/record/run_folder.h"
#include "fleetbed/scenario/generators.h"
#include "fleetbed/scenario/overrides.h"
#include "fleetbed/sim/batch.h"
#include "fleetbed/sim/run_report.h"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <memory>

namespace fleetbed::app {
namespace {

struct BatchCommandOptions {
  std::string generator;  ///< KIND[:key=value,...]
  long count = 0;
  std::uint64_t seed = 0;
  std::vector<std::string> scenarios;  ///< scenario files instead of a generator
  std::string plans;                   ///< folder of external plans, one per scenario file
  PlanFileFlags plan_flags;            ///< --step-time, --retime
  int jobs = 0;
  std::string out = "batch";
  ScenarioOverrides overrides;
  std::string shard = "1/1";
  bool resume = false;
  int render_failures = 0;
  std::string gl;  ///< --gl: the GL context of summary.png and the failures' videos
  bool quiet = false;
};

std::string interval_text(const nlohmann::json& p) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%ld/%ld = %.3f [%.3f, %.3f]", p["count"].get<long>(),
                p["runs"].get<long>(), p["rate"].get<double>(), p["wilson95"][0].get<double>(),
                p["wilson95"][1].get<double>());
  return buf;
}

/// "p50 / p90 / max" of a quantiles object, or "-" when it is null.
std::string quantiles_text(const nlohmann::json& q) {
  if (q.is_null()) return "-";
  char buf[96];
  std::snprintf(buf, sizeof buf, "p50 %.3f s, p90 %.3f s, max %.3f s", q["p50"].get<double>(),
                q["p90"].get<double>(), q["max"].get<double>());
  return buf;
}

void print_summary(const nlohmann::json& s) {
  std::printf("runs: %ld of %ld (%ld executed, %ld invalid instances outside the rates)\n",
              s["runs"].get<long>(), s["expected_runs"].get<long>(), s["executed_runs"].get<long>(),
              s["invalid_instances"].get<long>());
  std::printf("collision rate:   %s (95%% Wilson)\n", interval_text(s["collision"]).c_str());
  std::printf("success rate:     %s\n", interval_text(s["success"]).c_str());
  std::printf("timeout rate:     %s\n", interval_text(s["timeout"]).c_str());
  const auto& v = s["per_vehicle"];
  std::printf("per vehicle:      success %s, collision %s, timeout %s, heading off %s\n",
              interval_text(v["success"]).c_str(), interval_text(v["collision"]).c_str(),
              interval_text(v["timeout"]).c_str(), interval_text(v["heading_off"]).c_str());
  std::printf("plan valid:       %s (plan checker)\n", interval_text(s["plan_valid"]).c_str());
  std::printf("plan R_min viol.: %s\n", interval_text(s["plan_turning_radius_violation"]).c_str());
  std::printf("valid, collided:  %s (of the runs with a valid plan)\n",
              interval_text(s["plan_valid_collided"]).c_str());
  std::printf("makespan:         %s; flowtime %s (successful runs)\n",
              quantiles_text(s["makespan_s"]).c_str(), quantiles_text(s["flowtime_s"]).c_str());
  std::printf("planner failures: %ld, generator failures: %ld\n", s["planner_failures"].get<long>(),
              s["generator_failures"].get<long>());
  const auto& t = s["timing"]["planning_s"];
  std::printf("planning time:    p50 %.3f s, p90 %.3f s, p99 %.3f s, max %.3f s\n",
              t["p50"].get<double>(), t["p90"].get<double>(), t["p99"].get<double>(),
              t["max"].get<double>());
}

/// Reruns the first `k` failed runs (index order) and writes their outputs, rendered as a
/// video, into OUT/failures/run-INDEX/. Runs are deterministic, so the rerun is the run.
int render_failures(const sim::BatchSpec& spec, const std::vector<sim::RunRow>& rows, int k,
                    const std::string& out, const std::string& gl) {
  int status = kExitOk, rendered = 0;
  for (const sim::RunRow& row : rows) {
    if (rendered >= k) break;
    if (row.success || row.invalid_instance()) continue;
    const sim::RunInput input = spec.make_run(row.index);
    if (!input.scenario || input.plan_missing) continue;
    ++rendered;
    const Scenario& scenario = *input.scenario;
    char name[32];
    std::snprintf(name, sizeof name, "run-%05ld", row.index);
    const std::string dir = join_path(join_path(out, "failures"), name);
    const RunRecord record = sim::run_record(
        input.plan_file.empty()
            ? scenario
            : with_plan_file_resolution(scenario, input.plan_file, spec.plan_options),
        input.plan_file.empty() ? sim::run_scenario(scenario, spec.planner)
                                : sim::run_plan_file(scenario, input.plan_file, spec.plan_options));
    write_run_folder(dir, record);
    RenderOptions video;
    video.video = true;
    video.gl = gl;
    video.report_json = join_path(dir, "report.json");
    const int rc = render_run_outputs(video, record, dir);
    if (rc != kExitOk && status == kExitOk) status = rc;
  }
  return status;
}

int run_batch_command(const BatchCommandOptions& opt) {
  auto fail = [](const std::string& message) {
    std::cerr << "command line: " << message << '\n';
    return kExitBadInput;
  };
  if (opt.generator.empty() == opt.scenarios.empty())
    return fail("give either --generator KIND --count N, or scenario files (not both)");
  if (!opt.plans.empty() && opt.scenarios.empty())
    return fail("--plans needs scenario files: the plan of NAME.yaml is PLANS/NAME.yaml or .csv");
  if (!opt.plans.empty() && !std::filesystem::is_directory(opt.plans))
    return fail("--plans " + opt.plans + ": no such folder");
  std::string shard_error;
  const auto shard = sim::parse_shard(opt.shard, shard_error);
  if (!shard) return fail(shard_error);

  std::string gl;  // summary.png is always drawn: its GL context is checked before any run
  if (auto problem = gl_backend_problem(opt.gl, gl)) return fail(*problem);
  RenderOptions failure_video;  // what --render-failures renders: checked before any run
  failure_video.video = opt.render_failures > 0;
  sim::BatchSpec spec;
  if (!opt.generator.empty()) {
    if (opt.count < 1) return fail("--generator needs --count N (N >= 1)");
    // Run i has seed --seed + i: the last one must not wrap past 2^64 - 1.
    if (opt.seed >
        std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(opt.count - 1))
      return fail("--seed " + std::to_string(opt.seed) + " with --count " +
                  std::to_string(opt.count) +
                  ": the last run's seed would pass 18446744073709551615; give a smaller --seed");
    GeneratorRequest base;
    if (auto error = parse_generator_spec(opt.generator, base))
      return fail("--generator: " + *error);
    spec.count = opt.count;
    spec.make_run =
        sim::generated_runs(base, opt.overrides, opt.seed, "command line: --generator: ");
    // Keys, values and overrides are the same for every run: check them once, up front.
    const sim::RunInput probe = spec.make_run(0);
    if (!probe.scenario) {
      std::cerr << probe.error << '\n';  // the overrides' messages name the command line
      return kExitBadInput;
    }
    if (auto problem = sim::execution_problem(*probe.scenario)) return fail(*problem);
    if (auto problem = render_request_problem(failure_video, *probe.scenario))
      return fail(*problem);
    spec.manifest = sim::generator_batch_manifest(opt.overrides, base, opt.seed, opt.count);
  } else {
    std::vector<Scenario> scenarios;
    std::vector<std::string> plan_files;
    spec.plan_options = plan_file_options(opt.plan_flags);
    for (const std::string& path : opt.scenarios) {
      // Placement unchecked: an instance whose starts or goals conflict becomes a row
      // "invalid_instance" (run_batch(), footprint_conflicts()), not a refused batch.
      auto scenario = load_scenario_for_command(path, opt.overrides, PlacementCheck::off);
      if (!scenario) return kExitBadInput;
      if (auto problem = sim::execution_problem(*scenario)) return fail(path + ": " + *problem);
      if (auto problem = render_request_problem(failure_video, *scenario))
        return fail(path + ": " + *problem);
      if (!opt.plans.empty()) {  // every plan is read once up front: a bad one stops the batch
        std::string error;
        plan_files.push_back(find_plan_file(opt.plans, path, *scenario, spec.plan_options, error));
        if (!error.empty()) {
          std::cerr << error << '\n';
          return kExitBadInput;
        }
      }
      scenarios.push_back(std::move(*scenario));
    }
    set_scenario_file_runs(spec, std::move(scenarios), opt.scenarios, opt.plans,
                           std::move(plan_files), opt.overrides);
  }

  sim::BatchOptions options;
  options.jobs = opt.jobs;
  options.out_dir = opt.out;
  options.shard = *shard;
  options.resume = opt.resume;
  options.progress = !opt.quiet;
  sim::BatchOutcome outcome;
  try {
    outcome = sim::run_batch(spec, options);
  } catch (const sim::BatchInputError& e) {
    std::cerr << e.what() << '\n';  // about the folder's files: each message names its file
    return kExitBadInput;
  }
  if (!outcome.warning.empty())
    std::fprintf(stderr, "batch: warning: %s\n", outcome.warning.c_str());
  std::printf("batch %s: %ld runs in shard %s, %ld resumed, %ld executed in %.1f s\n",
              opt.out.c_str(), outcome.shard_runs, shard->to_string().c_str(), outcome.resumed,
              outcome.executed, outcome.wall_s);
  print_summary(outcome.summary);
  if (!opt.plans.empty())  // outside every rate but success's (a run without a plan fails)
    std::printf("plans missing:    %ld (row status plan_missing)\n",
                outcome.summary["run_status"].value("plan_missing", 0L));
  std::printf("wrote %s/{batch.json,results.csv,summary.json}\n", opt.out.c_str());
  return write_batch_outputs(spec, outcome, opt.out, opt.render_failures, opt.gl);
}

struct MergeCommandOptions {
  std::vector<std::string> dirs;
  std::string out = "merged";
};

int run_merge_command(const MergeCommandOptions& opt) {
  sim::MergeOutcome outcome;
  try {
    outcome = sim::merge_batches(opt.dirs, opt.out);
  } catch (const sim::BatchInputError& e) {
    std::cerr << "merge: " << e.what() << '\n';
    return kExitBadInput;
  }
  std::printf("merged %zu folders into %s: %zu runs\n", opt.dirs.size(), opt.out.c_str(),
              outcome.rows.size());
  if (outcome.missing > 0)
    std::fprintf(stderr,
                 "merge: warning: %ld of the batch's %ld runs are in no folder (summary.json says "
                 "complete: false)\n",
                 outcome.missing, outcome.expected_runs);
  print_summary(outcome.summary);
  return write_batch_summary_figure(outcome.rows, outcome.summary, opt.out, "");
}

}  // namespace

std::string find_plan_file(const std::string& plans, const std::string& scenario_path,
                           const Scenario& scenario, const ExternalPlanOptions& options,
                           std::string& error) {
  const std::string stem = std::filesystem::path(scenario_path).stem().string();
  const std::string yaml = join_path(plans, stem + ".yaml"), csv = join_path(plans, stem + ".csv");
  const bool has_yaml = std::filesystem::is_regular_file(yaml);
  const bool has_csv = std::filesystem::is_regular_file(csv);
  if (has_yaml && has_csv) {
    error = scenario_path + ": two plans, " + yaml + " and " + csv + "; keep one";
    return "";
  }
  if (!has_yaml && !has_csv) return "";
  const std::string path = has_yaml ? yaml : csv;
  const std::optional<std::string> text = read_file_if_exists(path);
  const bool empty = text && text->find_first_not_of(" \t\r\n") == std::string::npos;
  if (!empty) {
    const ExternalPlanRead read = read_external_plan_file(scenario, path, options);
    if (!read.ok()) error = read.error;
  }
  return path;
}

void set_scenario_file_runs(sim::BatchSpec& spec, std::vector<Scenario> scenarios,
                            const std::vector<std::string>& paths, const std::string& plans,
                            std::vector<std::string> plan_files,
                            const ScenarioOverrides& overrides) {
  spec.count = static_cast<long>(scenarios.size());
  const bool external = !plans.empty();
  if (external) spec.planner = sim::PlannerChoice::external;
  auto shared = std::make_shared<const std::vector<Scenario>>(std::move(scenarios));
  spec.make_run = [shared, paths, plan_files = std::move(plan_files), external](long index) {
    const auto i = static_cast<std::size_t>(index);
    sim::RunInput input;
    input.scenario_id = paths[i];
    input.scenario = (*shared)[i];
    if (external) {
      input.plan_file = plan_files[i];
      input.plan_missing = input.plan_file.empty();
    }
    return input;
  };
  spec.manifest = sim::files_batch_manifest(overrides, paths, plans, spec.plan_options);
}

int write_batch_outputs(const sim::BatchSpec& spec, const sim::BatchOutcome& outcome,
                        const std::string& out_dir, int failures, const std::string& gl) {
  const int figure = write_batch_summary_figure(outcome.rows, outcome.summary, out_dir, gl);
  if (failures > 0) {
    const int rc = render_failures(spec, outcome.rows, failures, out_dir, gl);
    if (rc != kExitOk) return rc;
  }
  return figure;
}

void add_batch_command(CLI::App& app, CommandFn& selected) {
  auto opt = std::make_shared<BatchCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "batch",
      "plan and execute many scenarios headless, in parallel; results.csv and summary.json");
  sub->add_option("scenarios", opt->scenarios, "scenario files (instead of --generator)");
  sub->add_option("--generator,-g", opt->generator,
                  "KIND[:key=value,...], e.g. antipodal:radius=8,vehicles=6");
  sub->add_option("--count,-c", opt->count, "runs of a generator batch")
      ->check(whole_number_between(1, sim::kMaxBatchRuns));
  sub->add_option("--seed", opt->seed, "seed of run 0; run i uses seed + i")
      ->check(seed_number())
      ->capture_default_str();
  sub->add_option("--jobs,-j", opt->jobs, "runs at once (default: the number of cores)")
      ->check(whole_number_between(0, 4096));
  sub->add_option("--out,-o", opt->out, "output folder")->capture_default_str();
  CLI::Option* planner = add_planner_choice_option(sub, opt->overrides);
  CLI::Option* plans =
      sub->add_option("--plans", opt->plans,
                      "folder of external plans: scenario NAME.yaml runs DIR/NAME.yaml (a CL-CBS "
                      "solution) or DIR/NAME.csv (plan.csv); none: row status plan_missing")
          ->excludes(planner);
  add_plan_file_flags(sub, opt->plan_flags, plans);
  add_planner_override_options(sub, opt->overrides);
  sub->add_option("--shard", opt->shard,
                  "K/N: run only the runs with index % N == K - 1 (K is 1-based)")
      ->capture_default_str();
  sub->add_flag("--resume", opt->resume,
                "skip the runs already in OUT/results.csv (same batch only)");
  sub->add_option("--render-failures", opt->render_failures,
                  "render the first K failed runs as videos into OUT/failures/")
      ->check(whole_number_between(0, 1000000000));
  add_gl_flag(sub, opt->gl);
  sub->add_flag("--quiet,-q", opt->quiet, "no progress on stderr");
  sub->callback([opt, &selected] { selected = [opt] { return run_batch_command(*opt); }; });
}

void add_merge_command(CLI::App& app, CommandFn& selected) {
  auto opt = std::make_shared<MergeCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "merge", "combine the shards of one batch into one results.csv and summary.json");
  sub->add_option("dirs", opt->dirs, "batch folders (the shards)")->required();
  sub->add_option("--out,-o", opt->out, "output folder")->capture_default_str();
  sub->callback([opt, &selected] { selected = [opt] { return run_merge_command(*opt); }; });
}

}  // namespace fleetbed::app
