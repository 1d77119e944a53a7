// fleetbed.batch(): sim::run_batch() over a generator or a list of scenarios, as
// `fleetbed batch` builds it (app/cmd_batch.cpp), without the terminal output.
#include "bindings.h"

#include "fleetbed/scenario/generators.h"
#include "fleetbed/sim/batch.h"

#include <pybind11/stl.h>

#include <memory>
#include <utility>
#include <vector>

namespace fleetbed::python {
namespace {

/// The planner settings for batch.json, as the command line writes them.
nlohmann::json overrides_json(const ScenarioOverrides& o) {
  return nlohmann::json{{"preset", o.preset},
                        {"interference", o.interference},
                        {"max_iterations", o.max_iterations},
                        {"sets", o.sets}};
}

/// A generator batch: run i is KIND with seed + i, the overrides applied.
void generator_spec(sim::BatchSpec& spec, const std::string& generator, long count,
                    std::uint64_t seed, const ScenarioOverrides& overrides) {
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
  nlohmann::json settings = nlohmann::json::array();
  for (const auto& [key, value] : base.settings) settings.push_back({key, value});
  spec.manifest["source"] = {{"generator", base.kind},
                             {"settings", settings},
                             {"vehicles", base.vehicles},
                             {"seed", seed},
                             {"count", count}};
}

/// A batch over given scenarios (`ids` name them in results.csv), each run with its plan
/// file when `plan_files` is not empty ("" for a scenario without one).
void scenarios_spec(sim::BatchSpec& spec, const std::vector<Scenario>& scenarios,
                    const std::vector<std::string>& ids, const std::vector<std::string>& plan_files,
                    const ScenarioOverrides& overrides) {
  auto prepared = std::make_shared<std::vector<Scenario>>();
  for (const Scenario& scenario : scenarios) {
    Scenario s = scenario;
    if (auto error = apply_scenario_overrides(s, overrides, PlacementCheck::off))
      raise_scenario_error(*error);
    if (auto problem = sim::execution_problem(s)) throw py::value_error(s.source + ": " + *problem);
    prepared->push_back(std::move(s));
  }
  spec.count = static_cast<long>(prepared->size());
  const bool external = !plan_files.empty();
  if (external) spec.planner = sim::PlannerChoice::external;
  spec.make_run = [prepared, ids, plan_files, external](long index) {
    const auto i = static_cast<std::size_t>(index);
    sim::RunInput input;
    input.scenario_id = ids[i];
    input.scenario = (*prepared)[i];
    if (external) {
      input.plan_file = plan_files[i];
      input.plan_missing = input.plan_file.empty();
    }
    return input;
  };
  spec.manifest["source"] = {{"files", ids}};
}

/// Runs the batch; returns (summary.json text, results.csv text).
std::pair<std::string, std::string> batch(
    const std::string& generator, long count, std::uint64_t seed,
    const std::vector<Scenario>& scenarios, const std::vector<std::string>& ids,
    const std::vector<std::string>& plan_files, const std::string& plans_dir, double step_time,
    int jobs, const std::string& out, const std::string& planner, const std::string& preset,
    const std::string& interference, int max_iterations, const std::vector<std::string>& sets,
    const std::string& shard_text, bool resume, bool progress) {
  ScenarioOverrides overrides;
  overrides.preset = preset;
  overrides.interference = interference;
  overrides.max_iterations = max_iterations;
  overrides.sets = sets;
  std::string shard_error;
  const auto shard = sim::parse_shard(shard_text, shard_error);
  if (!shard) throw py::value_error("batch: shard: " + shard_error);

  sim::BatchSpec spec;
  spec.planner = planner_from_name(planner);
  spec.manifest = overrides_json(overrides);
  spec.plan_options.step_time = step_time;
  if (!generator.empty()) {
    generator_spec(spec, generator, count, seed, overrides);
  } else {
    scenarios_spec(spec, scenarios, ids, plan_files, overrides);
    if (!plan_files.empty())
      spec.manifest["plans"] = {{"folder", plans_dir}, {"step_time", step_time}};
  }
  sim::BatchOptions options;
  options.jobs = jobs;
  options.out_dir = out;
  options.shard = *shard;
  options.resume = resume;
  options.progress = progress;
  sim::BatchOutcome outcome;
  std::string refused;  // a folder the batch may not use as asked (BatchInputError)
  {
    py::gil_scoped_release release;
    try {
      outcome = sim::run_batch(spec, options);
    } catch (const sim::BatchInputError& e) {
      refused = e.what();
    }
  }
  if (!refused.empty()) throw py::value_error("batch: " + refused);
  return {outcome.summary.dump(), sim::results_csv_text(outcome.rows)};
}

}  // namespace

void bind_batch(py::module_& m) {
  m.def("_batch", &batch, py::arg("generator"), py::arg("count"), py::arg("seed"),
        py::arg("scenarios"), py::arg("ids"), py::arg("plan_files"), py::arg("plans_dir"),
        py::arg("step_time"), py::arg("jobs"), py::arg("out"), py::arg("planner"),
        py::arg("preset"), py::arg("interference"), py::arg("max_iterations"), py::arg("sets"),
        py::arg("shard"), py::arg("resume"), py::arg("progress"));
}

}  // namespace fleetbed::python
