// fleetbed.batch(): sim::run_batch() over a generator or a list of scenarios, as
// `fleetbed batch` builds it (app/cmd_batch.cpp), with the command's steps around it
// (app/batch_steps.h: the plan files read before any run; summary.png and the failed runs'
// videos after), without the terminal summary.
#include "bindings.h"

#include "batch_steps.h"
#include "commands.h"
#include "plan_file_flags.h"
#include "render_options.h"

#include "fleetbed/scenario/generators.h"
#include "fleetbed/sim/batch.h"

#include <pybind11/stl.h>

#include <memory>
#include <tuple>
#include <utility>
#include <vector>

namespace fleetbed::python {
namespace {

/// A generator batch: run i is KIND with seed + i, the overrides applied.
void generator_spec(sim::BatchSpec& spec, const std::string& generator, long count,
                    std::uint64_t seed, const ScenarioOverrides& overrides,
                    const app::RenderOptions& failure_video) {
  GeneratorRequest base;
  if (auto error = parse_generator_spec(generator, base))
    raise_scenario_error("batch: generator: " + *error);
  if (count < 1) throw py::value_error("batch: a generator needs count >= 1");
  spec.count = count;
  spec.make_run = sim::generated_runs(base, overrides, seed, "generator: ");
  // Keys, values and overrides are the same for every run: check them once, up front.
  const sim::RunInput probe = spec.make_run(0);
  if (!probe.scenario) raise_scenario_error("batch: " + probe.error);
  if (auto problem = sim::execution_problem(*probe.scenario))
    throw py::value_error("batch: " + *problem);
  if (auto problem = app::render_request_problem(failure_video, *probe.scenario))
    throw py::value_error("batch: render_failures: " + *problem);
  spec.manifest = sim::generator_batch_manifest(overrides, base, seed, count);
}

/// A batch over given scenarios (`ids` name them in results.csv: the files' paths), each
/// run with its plan file from the folder `plans_dir` when it is not empty (found and read
/// by app::find_plan_file(); ScenarioError for a bad one).
void scenarios_spec(sim::BatchSpec& spec, const std::vector<Scenario>& scenarios,
                    const std::vector<std::string>& ids, const std::string& plans_dir,
                    const ScenarioOverrides& overrides, const app::RenderOptions& failure_video) {
  std::vector<Scenario> prepared;
  std::vector<std::string> plan_files;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    Scenario s = scenarios[i];
    if (auto error = apply_scenario_overrides(s, overrides, PlacementCheck::off))
      raise_scenario_error(*error);
    if (auto problem = sim::execution_problem(s)) throw py::value_error(s.source + ": " + *problem);
    if (auto problem = app::render_request_problem(failure_video, s))
      throw py::value_error("batch: render_failures: " + s.source + ": " + *problem);
    if (!plans_dir.empty()) {  // every plan is read once up front: a bad one stops the batch
      std::string error;
      plan_files.push_back(app::find_plan_file(plans_dir, ids[i], s, spec.plan_options, error));
      if (!error.empty()) raise_plan_error(error, plan_files.back());
    }
    prepared.push_back(std::move(s));
  }
  app::set_scenario_file_runs(spec, std::move(prepared), ids, plans_dir, std::move(plan_files),
                              overrides);
}

/// Runs the batch and writes what the command writes after it; returns (summary.json text,
/// results.csv text, the exit status of app::write_batch_outputs()).
std::tuple<std::string, std::string, int> batch(
    const std::string& generator, long count, std::uint64_t seed,
    const std::vector<Scenario>& scenarios, const std::vector<std::string>& ids,
    const std::string& plans_dir, double step_time, bool retime, int jobs, const std::string& out,
    const std::string& planner, const std::string& preset, const std::string& interference,
    int max_iterations, const std::vector<std::string>& sets, const std::string& shard_text,
    bool resume, bool progress, int render_failures, const std::string& gl) {
  ScenarioOverrides overrides;  // as the command's: --planner is one of them
  overrides.preset = preset;
  overrides.planner = planner;
  overrides.interference = interference;
  overrides.max_iterations = max_iterations;
  overrides.sets = sets;
  std::string shard_error;
  const auto shard = sim::parse_shard(shard_text, shard_error);
  if (!shard) throw py::value_error("batch: shard: " + shard_error);
  if (render_failures < 0) throw py::value_error("batch: render_failures must be >= 0");
  std::string gl_name;  // summary.png is always drawn: its GL context is checked before any run
  if (auto problem = app::gl_backend_problem(gl, gl_name))
    throw py::value_error("batch: gl: " + *problem);
  app::RenderOptions failure_video;  // what render_failures renders: checked before any run
  failure_video.video = render_failures > 0;
  failure_video.gl = gl;

  sim::BatchSpec spec;
  spec.plan_options = app::plan_file_options({step_time, retime});
  if (!generator.empty())
    generator_spec(spec, generator, count, seed, overrides, failure_video);
  else
    scenarios_spec(spec, scenarios, ids, plans_dir, overrides, failure_video);
  sim::BatchOptions options;
  options.jobs = jobs;
  options.out_dir = out;
  options.shard = *shard;
  options.resume = resume;
  options.progress = progress;
  sim::BatchOutcome outcome;
  std::string refused;  // a folder the batch may not use as asked (BatchInputError)
  int status = app::kExitOk;
  {
    py::gil_scoped_release release;
    try {
      outcome = sim::run_batch(spec, options);
    } catch (const sim::BatchInputError& e) {
      refused = e.what();
    }
    if (refused.empty()) status = app::write_batch_outputs(spec, outcome, out, render_failures, gl);
  }
  if (!refused.empty()) throw py::value_error("batch: " + refused);
  return {outcome.summary.dump(), sim::results_csv_text(outcome.rows), status};
}

}  // namespace

void bind_batch(py::module_& m) {
  m.def("_batch", &batch, py::arg("generator"), py::arg("count"), py::arg("seed"),
        py::arg("scenarios"), py::arg("ids"), py::arg("plans_dir"), py::arg("step_time"),
        py::arg("retime"), py::arg("jobs"), py::arg("out"), py::arg("planner"), py::arg("preset"),
        py::arg("interference"), py::arg("max_iterations"), py::arg("sets"), py::arg("shard"),
        py::arg("resume"), py::arg("progress"), py::arg("render_failures"), py::arg("gl"));
}

}  // namespace fleetbed::python
