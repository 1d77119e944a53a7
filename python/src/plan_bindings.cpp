// fleetbed.Plan, planning and the plan checker: plan_scenario() (planners.h), plans read as
// plan.csv text (external_plan.h), check_plan().
#include "bindings.h"
#include "plan_file_flags.h"

#include "fleetbed/plan/chomp.h"
#include "fleetbed/plan/plan_check.h"
#include "fleetbed/plan/planners.h"
#include "fleetbed/record/external_plan.h"
#include "fleetbed/record/output.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <stdexcept>
#include <vector>

namespace fleetbed::python {
namespace {

/// Rows t, x, y, heading, curvature, direction of one trajectory: the numbers of its rows of
/// plan.csv, computed by the functions plan_csv() calls.
py::array_t<double> trajectory_rows(const Trajectory& tr, const VehicleSpec& vehicle) {
  const auto headings = waypoint_headings(tr, vehicle.start.heading, vehicle.goal.heading,
                                          vehicle.model.heading_wheelbase());
  const auto curvatures = waypoint_curvatures(tr);
  const py::ssize_t n = static_cast<py::ssize_t>(tr.points.size());
  py::array_t<double> rows({n, py::ssize_t{6}});
  auto r = rows.mutable_unchecked<2>();
  for (py::ssize_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    // The gear of the segment that leaves waypoint k; the last row repeats the last one's.
    const std::size_t segment = i + 1 < tr.points.size() ? i : (i > 0 ? i - 1 : 0);
    r(k, 0) = tr.dt * static_cast<double>(k);
    r(k, 1) = tr.points[i].x();
    r(k, 2) = tr.points[i].y();
    r(k, 3) = headings[i];
    r(k, 4) = curvatures[i];
    r(k, 5) = tr.points.size() >= 2 ? static_cast<double>(tr.gear(segment)) : 1.0;
  }
  return rows;
}

py::dict plan_arrays(const Plan& plan) {
  py::dict arrays;
  const auto& trajectories = plan.result.trajectories;
  for (std::size_t r = 0; r < trajectories.size() && r < plan.scenario->vehicles.size(); ++r)
    arrays[py::str(trajectories[r].vehicle)] =
        trajectory_rows(trajectories[r], plan.scenario->vehicles[r]);
  return arrays;
}

/// The convergence history as one array per column of convergence.csv.
py::dict convergence_arrays(const PlanResult& plan) {
  const auto n = static_cast<py::ssize_t>(plan.history.size());
  py::array_t<long long> iteration(n);
  auto it = iteration.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) it(i) = plan.history[static_cast<std::size_t>(i)].iteration;
  py::dict columns;
  columns["iteration"] = iteration;
  const auto column = [&](const char* name, double IterationRecord::*field) {
    py::array_t<double> values(n);
    auto v = values.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < n; ++i) v(i) = plan.history[static_cast<std::size_t>(i)].*field;
    columns[name] = values;
  };
  column("grad_norm", &IterationRecord::grad_norm);
  column("cost_total", &IterationRecord::cost_total);
  column("cost_smooth", &IterationRecord::cost_smooth);
  column("cost_obstacle", &IterationRecord::cost_obstacle);
  column("cost_interference", &IterationRecord::cost_interference);
  column("cost_curvature", &IterationRecord::cost_curvature);
  column("cost_speed", &IterationRecord::cost_speed);
  return columns;
}

Plan plan_with(const Scenario& scenario, const std::string& planner_name) {
  const sim::PlannerChoice planner = planner_for(scenario, planner_name);
  if (planner == sim::PlannerChoice::external)
    throw py::value_error("plan: 'external' is not a planner (use Plan.from_arrays)");
  Plan plan{std::make_shared<const Scenario>(scenario), {}, planner};
  {
    py::gil_scoped_release release;
    plan.result = plan_scenario(scenario, planner);
  }
  return plan;
}

/// The plan `read` gave, or ScenarioError with the reader's message.
Plan external(const Scenario& scenario, const ExternalPlanRead& read, const std::string& source) {
  if (!read.ok()) raise_plan_error(read.error, source);
  return Plan{std::make_shared<const Scenario>(scenario), *read.plan, sim::PlannerChoice::external,
              read.coordinate_resolution};
}

/// A plan made elsewhere, as plan.csv text: read by the reader of `fleetbed run --plan`.
Plan plan_from_csv(const Scenario& scenario, const std::string& text, const std::string& source) {
  return external(scenario, read_external_plan_text(scenario, text, source), source);
}

/// A plan file (plan.csv or a CL-CBS solution), read as `fleetbed run --plan FILE` reads it.
Plan plan_from_file(const Scenario& scenario, const std::string& path, double step_time,
                    bool retime) {
  ExternalPlanRead read;
  {
    py::gil_scoped_release release;
    read = read_external_plan_file(scenario, path, app::plan_file_options({step_time, retime}));
  }
  return external(scenario, read, path);
}

std::string verdict_json(const Scenario& scenario, const std::vector<Trajectory>& trajectories) {
  PlanVerdict verdict;
  {
    py::gil_scoped_release release;
    verdict = check_plan(scenario, trajectories);
  }
  return plan_verdict_json(verdict);
}

std::string check(const Scenario& scenario, const Plan& plan) {
  return verdict_json(with_resolution(scenario, plan), plan.result.trajectories);
}

/// `fleetbed check SCENARIO --plan FILE [--step-time S] [--retime] --json`: a vehicle the
/// file has no plan for is the checker's verdict, not an error.
std::string check_file(const Scenario& scenario, const std::string& path, double step_time,
                       bool retime) {
  ExternalPlanRead read;
  {
    py::gil_scoped_release release;
    read = app::read_plan_file_to_check(scenario, path, {step_time, retime});
  }
  if (!read.ok()) raise_plan_error(read.error, path);
  return verdict_json(with_plan_resolution(scenario, read), read.plan->trajectories);
}

}  // namespace

Scenario with_resolution(const Scenario& scenario, const Plan& plan) {
  ExternalPlanRead read;
  read.coordinate_resolution = plan.coordinate_resolution;
  return with_plan_resolution(scenario, read);
}

sim::PlannerChoice planner_from_name(const std::string& name) {
  sim::PlannerChoice planner = sim::PlannerChoice::chomp;
  if (!parse_enum(name, planner))
    throw py::value_error("unknown planner '" + name +
                          "' (expected search, search-chomp, chomp or straight)");
  return planner;
}

sim::PlannerChoice planner_for(const Scenario& scenario, const std::string& name) {
  return name.empty() ? scenario.planner.algorithm : planner_from_name(name);
}

void bind_plan(py::module_& m) {
  py::class_<Plan>(m, "Plan",
                   "One trajectory per vehicle, in the scenario's order, with the planner's "
                   "status and convergence history (plan.csv, convergence.csv).")
      .def_property_readonly(
          "status", [](const Plan& p) { return enum_name(p.result.status); },
          "converged, max_iterations, diverged, invalid_input or external.")
      .def_property_readonly("message", [](const Plan& p) { return p.result.message; })
      .def_property_readonly("planner", [](const Plan& p) { return enum_name(p.planner); })
      .def_property_readonly("iterations", [](const Plan& p) { return p.result.iterations; })
      .def_property_readonly("final_grad_norm",
                             [](const Plan& p) { return p.result.final_grad_norm; })
      .def_property_readonly("wall_time_s", [](const Plan& p) { return p.result.wall_time_s; })
      .def_property_readonly(
          "vehicles",
          [](const Plan& p) {
            std::vector<std::string> names;
            for (const Trajectory& t : p.result.trajectories) names.push_back(t.vehicle);
            return names;
          },
          "The planned vehicles' names, in the scenario's order.")
      .def_property_readonly(
          "scenario", [](const Plan& p) { return *p.scenario; },
          "The scenario it was planned for (a copy).")
      .def("arrays", &plan_arrays,
           "{vehicle: array of rows t, x, y, heading, curvature, direction}: the numbers of "
           "plan.csv (s, m, rad, 1/m; direction 1 forward, -1 reverse).")
      .def_property_readonly(
          "convergence", [](const Plan& p) { return convergence_arrays(p.result); },
          "{column of convergence.csv: array}, one entry per iteration.")
      .def(
          "to_csv", [](const Plan& p) { return plan_csv(*p.scenario, p.result); },
          "The plan as plan.csv text.")
      .def_static("_from_csv", &plan_from_csv, py::arg("scenario"), py::arg("text"),
                  py::arg("source"))
      .def_static("_from_file", &plan_from_file, py::arg("scenario"), py::arg("path"),
                  py::arg("step_time"), py::arg("retime"))
      .def_property_readonly(
          "coordinate_resolution", [](const Plan& p) { return p.coordinate_resolution; },
          "m, the rounding of the file the plan was read from (0 for plan.csv and plans "
          "made here): its checks and runs raise check.coordinate_resolution to it.")
      .def("__repr__", [](const Plan& p) {
        return "<fleetbed.Plan " + std::string(enum_name(p.result.status)) + ", " +
               std::to_string(p.result.trajectories.size()) + " vehicles>";
      });
  m.def("_plan", &plan_with, py::arg("scenario"), py::arg("planner"));
  m.def("_check", &check, py::arg("scenario"), py::arg("plan"));
  m.def("_check_file", &check_file, py::arg("scenario"), py::arg("path"), py::arg("step_time"),
        py::arg("retime"));
}

}  // namespace fleetbed::python
