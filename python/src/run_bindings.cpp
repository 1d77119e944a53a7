// fleetbed.Run: execution in Box2D (runner.h), the record of a run folder (run_folder.h,
// run_report.h) and its renders (run_render.h).
#include "bindings.h"
#include "plan_file_flags.h"

#include "fleetbed/record/files.h"
#include "fleetbed/sim/run_report.h"
#ifdef FLEETBED_HAVE_RENDERS
#include "fleetbed/renders/run_render.h"
#endif

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace fleetbed::python {
namespace {

/// Raises for a run that executed nothing, as the command line exits 2 for it.
Run finished(const Scenario& scenario, sim::RunResult run) {
  if (run.status == sim::RunStatus::plan_failed || run.status == sim::RunStatus::invalid_input)
    throw py::value_error(scenario.source + ": " + run.message);
  const sim::PlannerChoice planner = run.planner;
  return Run{sim::run_record(scenario, std::move(run)), planner};
}

Run run_planned(const Scenario& scenario, const std::string& planner_name) {
  const sim::PlannerChoice planner = planner_for(scenario, planner_name);
  if (const auto problem = sim::execution_problem(scenario))
    throw py::value_error(scenario.source + ": " + *problem);
  sim::RunResult run;
  {
    py::gil_scoped_release release;
    run = sim::run_scenario(scenario, planner);
  }
  return finished(scenario, std::move(run));
}

/// Executes a given plan: as `fleetbed run --plan` for an external plan, as the second half
/// of `fleetbed run` for one fleetbed planned.
Run run_given(const Scenario& scenario, const Plan& plan) {
  if (const auto problem = sim::execution_problem(scenario))
    throw py::value_error(scenario.source + ": " + *problem);
  sim::RunResult run;
  {
    py::gil_scoped_release release;
    if (plan.planner == sim::PlannerChoice::external) {
      run = sim::run_external_plan(scenario, plan.result);
    } else {
      run = sim::execute_plan(scenario, plan.result);
      run.planner = plan.planner;
    }
  }
  return finished(with_resolution(scenario, plan), std::move(run));
}

/// `fleetbed run SCENARIO --plan FILE [--step-time S] [--retime]`: read by run_plan_file(),
/// recorded with the file's coordinate resolution. A file that cannot be read raises
/// ScenarioError naming it.
Run run_file(const Scenario& scenario, const std::string& path, double step_time, bool retime) {
  if (const auto problem = sim::execution_problem(scenario))
    throw py::value_error(scenario.source + ": " + *problem);
  const ExternalPlanOptions options = app::plan_file_options({step_time, retime});
  sim::RunResult run;
  Scenario recorded;
  {
    py::gil_scoped_release release;
    run = sim::run_plan_file(scenario, path, options);
    if (run.status != sim::RunStatus::plan_failed)
      recorded = with_plan_file_resolution(scenario, path, options);
  }
  if (run.status == sim::RunStatus::plan_failed) raise_plan_error(run.message, path);
  return finished(recorded, std::move(run));
}

/// The trace as a read-only structured array over the Run's own samples (no copy): fields
/// t, vehicle, x, y, heading, speed, steer, steer_cmd, speed_cmd.
py::array trace_view(py::object self) {
  const Run& run = self.cast<const Run&>();
  const Trace& trace = run.record.trace;
  if (trace.empty()) return py::array_t<TraceSample>(0);
  py::array_t<TraceSample> view(static_cast<py::ssize_t>(trace.size()), trace.data(), self);
  view.attr("setflags")(py::arg("write") = false);
  return std::move(view);
}

py::dict render(const Run& run, const std::string& dir, bool video, bool frames, bool figures,
                double fps, std::optional<std::pair<int, int>> size) {
#ifndef FLEETBED_HAVE_RENDERS
  (void)run, (void)dir, (void)video, (void)frames, (void)figures, (void)fps, (void)size;
  throw std::runtime_error("render: this build has no renderer (FLEETBED_BUILD_RENDERS=OFF)");
#else
  const Scenario& scenario = run.record.scenario;
  renders::RenderRequest request;
  request.video = video;
  request.frames = frames;
  request.figures = figures;
  request.params = scenario.render;
  request.out_dir = dir;
  if (fps > 0.0) request.params.fps = fps;
  if (size) {
    request.params.width = size->first;
    request.params.height = size->second;
  }
  if (request.params.width <= 0 || request.params.height <= 0 || request.params.width > 8192 ||
      request.params.height > 8192 ||
      (video && (request.params.width % 2 != 0 || request.params.height % 2 != 0)))
    throw py::value_error("render: size must be positive, at most 8192, even for a video");
  renders::RenderOutcome outcome;
  {
    py::gil_scoped_release release;
    create_folders(dir);
    remove_stale_run_temporaries(dir);
    static const std::vector<CollisionEvent> no_collisions;
    const RunRecord& r = run.record;
    const std::vector<CollisionEvent>& collisions =
        r.execution ? r.execution->collisions : no_collisions;
    outcome = renders::render_run(
        request, {scenario, r.plan.trajectories, r.plan.history, r.trace, collisions});
  }
  if (outcome.status == renders::RenderStatus::failed)
    throw std::runtime_error("render failed: " + outcome.message);
  py::dict result;
  result["status"] = outcome.status == renders::RenderStatus::ok ? "ok" : "no_ffmpeg";
  result["message"] = outcome.message;
  result["frames"] = outcome.frames;
  result["files"] = outcome.files;
  return result;
#endif
}

/// Seconds of `repeats` calls of sim::run_scenario() timed in C++ with the GIL released:
/// the baseline of the Python call overhead (python/bench/overhead.py).
std::vector<double> time_cpp_run(const Scenario& scenario, const std::string& planner_name,
                                 int repeats) {
  const sim::PlannerChoice planner = planner_for(scenario, planner_name);
  std::vector<double> seconds;
  py::gil_scoped_release release;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    sim::RunResult run = sim::run_scenario(scenario, planner);
    const RunRecord record = sim::run_record(scenario, std::move(run));
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return seconds;
}

}  // namespace

void bind_run(py::module_& m) {
  // The trace's dtype: TraceSample's fields at their offsets, padding included.
  PYBIND11_NUMPY_DTYPE(TraceSample, t, vehicle, x, y, heading, speed, steer, steer_cmd, speed_cmd);
  py::class_<Run>(m, "Run", py::dynamic_attr(),
                  "An executed run: its scenario, plan, trace and measured report "
                  "(report.json), as a run folder holds them.")
      .def_property_readonly("scenario", [](const Run& r) { return r.record.scenario; })
      .def_property_readonly(
          "plan",
          [](const Run& r) {
            return Plan{std::make_shared<const Scenario>(r.record.scenario), r.record.plan,
                        r.planner};
          },
          "The executed plan (a copy).")
      .def_property_readonly("trace", &trace_view,
                             "The trace, sampled every sim.trace_dt: a read-only numpy "
                             "structured array over the run's memory (no copy) with fields t, "
                             "vehicle (index), x, y, heading, speed, steer, steer_cmd, "
                             "speed_cmd (s, m, rad, m/s; body centre).")
      .def("_report_json", [](const Run& r) { return report_json(r.record); })
      .def(
          "_save",
          [](const Run& r, const std::string& dir) {
            py::gil_scoped_release release;
            write_run_folder(dir, r.record);
          },
          py::arg("dir"))
      .def("_render", &render, py::arg("dir"), py::arg("video"), py::arg("frames"),
           py::arg("figures"), py::arg("fps"), py::arg("size"));
  m.def("_run", &run_planned, py::arg("scenario"), py::arg("planner"));
  m.def("_run_plan", &run_given, py::arg("scenario"), py::arg("plan"));
  m.def("_run_file", &run_file, py::arg("scenario"), py::arg("path"), py::arg("step_time"),
        py::arg("retime"));
  m.def("_time_cpp_run", &time_cpp_run, py::arg("scenario"), py::arg("planner"),
        py::arg("repeats"));
}

}  // namespace fleetbed::python
