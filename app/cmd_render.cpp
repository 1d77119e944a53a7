// `fleetbed render RUN_DIR`: render a finished run again from its files (scenario.yaml,
// plan.csv, trace.csv, report.json, convergence.csv) without planning or simulating.
#include "commands.h"
#include "common.h"
#include "fleetbed/record/run_files.h"
#include "fleetbed/scenario/scenario_loader.h"
#include "render_options.h"

#include <sys/stat.h>

#include <algorithm>
#include <iostream>
#include <memory>

namespace fleetbed::app {
namespace {

struct RenderCommandOptions {
  std::string run_dir;
  std::string out;                 // empty: the run folder
  RenderOptions render;
};

bool file_exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// Reads an optional run file into `text`; false (with a message) only if it exists but
// cannot be read.
bool read_optional(const std::string& path, std::string& text, bool& present) {
  present = file_exists(path);
  if (!present) return true;
  std::string error;
  if (!read_text_file(path, text, error)) {
    std::cerr << "fleetbed render: " << error << '\n';
    return false;
  }
  return true;
}

int run_render_command(const RenderCommandOptions& opt) {
  // The scenario is required: it holds the world and the vehicles.
  const std::string scenario_path = join_path(opt.run_dir, "scenario.yaml");
  if (!file_exists(scenario_path)) {
    std::cerr << "fleetbed render: " << scenario_path << " not found (is " << opt.run_dir << " a run folder?)\n";
    return kExitBadInput;
  }
  ScenarioLoad load = load_scenario_file(scenario_path);
  if (!load.ok()) {
    std::cerr << load.error->to_string() << '\n';
    return kExitBadInput;
  }
  const Scenario& scenario = *load.scenario;
  std::vector<std::string> names;
  for (const VehicleSpec& v : scenario.vehicles) names.push_back(v.name);

  // The rest is optional: a `fleetbed plan` folder has no trace, an old one no report.
  std::string text;
  bool present = false;
  std::vector<Trajectory> plan;
  Trace trace;
  std::vector<IterationRecord> history;
  std::vector<CollisionEvent> collisions;
  const auto bad = [](const std::string& error) {
    std::cerr << error << '\n';
    return kExitBadInput;
  };
  const std::string plan_path = join_path(opt.run_dir, "plan.csv");
  if (!read_optional(plan_path, text, present)) return kExitFailure;
  if (present) {
    auto read = parse_plan_csv(text, plan_path);
    if (!read.ok()) return bad(read.error);
    plan = std::move(read.value);
  }
  const std::string trace_path = join_path(opt.run_dir, "trace.csv");
  if (!read_optional(trace_path, text, present)) return kExitFailure;
  if (present) {
    auto read = parse_trace_csv(text, names, trace_path);
    if (!read.ok()) return bad(read.error);
    trace = std::move(read.value);
  }
  const std::string convergence_path = join_path(opt.run_dir, "convergence.csv");
  if (!read_optional(convergence_path, text, present)) return kExitFailure;
  if (present) {
    auto read = parse_convergence_csv(text, convergence_path);
    if (!read.ok()) return bad(read.error);
    history = std::move(read.value);
  }
  const std::string report_path = join_path(opt.run_dir, "report.json");
  if (!read_optional(report_path, text, present)) return kExitFailure;
  if (present) {
    auto read = parse_report_collisions(text, report_path);
    if (!read.ok()) return bad(read.error);
    collisions = std::move(read.value);
    // plan.csv does not say which plans had their end headings planned; the report does,
    // and the scenario holds the headings (the ends' curvature markers depend on it).
    auto ends = parse_report_end_headings(text, report_path);
    if (!ends.ok()) return bad(ends.error);
    for (Trajectory& tr : plan) {
      if (std::find(ends.value.begin(), ends.value.end(), tr.vehicle) == ends.value.end()) continue;
      for (const VehicleSpec& v : scenario.vehicles)
        if (v.name == tr.vehicle) tr.end_headings = EndHeadings{v.start.heading, v.goal.heading};
    }
  }
  if (plan.empty() && trace.empty()) std::cerr << "fleetbed render: no plan.csv or trace.csv in " << opt.run_dir
                                               << ": drawing the world and the vehicles at their starts\n";

  RenderOptions render = opt.render;
  if (!render.any()) {  // nothing asked for: what a user usually wants, the video and the figures
    render.video = true;
    render.figures = true;
  }
  return render_run_outputs(render, scenario, plan, history, trace, collisions, opt.out.empty() ? opt.run_dir : opt.out);
}

}  // namespace

void add_render_command(CLI::App& app, CommandFn& selected) {
  auto opt = std::make_shared<RenderCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "render", "render a finished run folder again (no planning, no simulation); default: --video --figures");
  sub->add_option("run_dir", opt->run_dir, "folder written by `fleetbed run` or `fleetbed plan`")->required();
  sub->add_option("--out,-o", opt->out, "output folder (default: the run folder)");
  add_render_flags(sub, opt->render);
  sub->callback([opt, &selected]() { selected = [opt]() { return run_render_command(*opt); }; });
}

}  // namespace fleetbed::app
