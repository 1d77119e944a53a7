// fleetbed.Scenario, fleetbed.ScenarioError and fleetbed.generate(): the loader, the writer,
// the command line's overrides and the seeded generators (scenario_loader.h, overrides.h,
// generators.h).
#include "bindings.h"

#include "fleetbed/scenario/generators.h"

#include <yaml-cpp/yaml.h>

#include <pybind11/stl.h>

#include <regex>
#include <utility>
#include <vector>

namespace fleetbed::python {
namespace {

/// fleetbed.ScenarioError, created once by bind_scenario().
py::handle scenario_error_type;

/// Raises a ScenarioError carrying `message` and the given attributes.
[[noreturn]] void raise_with(const std::string& message, py::object file, py::object line,
                             py::object column, py::object key, const std::string& what) {
  py::object error = scenario_error_type(message);
  error.attr("file") = std::move(file);
  error.attr("line") = std::move(line);
  error.attr("column") = std::move(column);
  error.attr("key") = std::move(key);
  error.attr("message") = what;
  PyErr_SetObject(scenario_error_type.ptr(), error.ptr());
  throw py::error_already_set();
}

/// A scalar of the resolved YAML as the Python value it stands for: a quoted scalar is a
/// string; otherwise null, true/false, an integer, a float, or else a string.
py::object yaml_scalar(const YAML::Node& node) {
  const std::string& text = node.Scalar();
  if (node.Tag() == "!") return py::str(text);
  if (text == "~" || text == "null") return py::none();
  if (text == "true") return py::bool_(true);
  if (text == "false") return py::bool_(false);
  long long whole = 0;
  if (YAML::convert<long long>::decode(node, whole)) return py::int_(whole);
  double number = 0.0;
  if (YAML::convert<double>::decode(node, number)) return py::float_(number);
  return py::str(text);
}

/// A YAML document as dicts, lists and scalars.
py::object yaml_to_python(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      py::dict d;
      for (const auto& item : node) d[py::str(item.first.Scalar())] = yaml_to_python(item.second);
      return std::move(d);
    }
    case YAML::NodeType::Sequence: {
      py::list l;
      for (const auto& item : node) l.append(yaml_to_python(item));
      return std::move(l);
    }
    case YAML::NodeType::Scalar:
      return yaml_scalar(node);
    default:
      return py::none();
  }
}

Scenario loaded(ScenarioLoad load) {
  if (!load.ok()) raise_scenario_error(*load.error);
  return std::move(*load.scenario);
}

std::vector<std::string> vehicle_names(const Scenario& s) {
  std::vector<std::string> names;
  for (const VehicleSpec& v : s.vehicles) names.push_back(v.name);
  return names;
}

}  // namespace

void raise_scenario_error(const ScenarioError& e) {
  const auto number_or_none = [](int n) { return n > 0 ? py::object(py::int_(n)) : py::none(); };
  const auto text_or_none = [](const std::string& text) {
    return text.empty() ? py::object(py::none()) : py::object(py::str(text));
  };
  raise_with(e.to_string(), text_or_none(e.file), number_or_none(e.line), number_or_none(e.column),
             text_or_none(e.key), e.message);
}

void raise_scenario_error(const std::string& message) {
  raise_with(message, py::none(), py::none(), py::none(), py::none(), message);
}

void raise_plan_error(const std::string& error, const std::string& source) {
  const std::string prefix = source + ":";
  if (source.empty() || error.rfind(prefix, 0) != 0) raise_scenario_error(error);
  const std::string rest = error.substr(prefix.size());
  // "LINE:COLUMN: KEY: MESSAGE" (KEY "(file)" when there is none), else " MESSAGE".
  static const std::regex placed(R"(^(\d+):(\d+): (.*?): ([\s\S]*)$)");
  std::smatch m;
  if (!std::regex_match(rest, m, placed))
    raise_with(error, py::str(source), py::none(), py::none(), py::none(),
               rest.rfind(" ", 0) == 0 ? rest.substr(1) : rest);
  const std::string key = m[3].str();
  raise_scenario_error(ScenarioError{source, std::stoi(m[1].str()), std::stoi(m[2].str()),
                                     key == "(file)" ? "" : key, m[4].str()});
}

Scenario with_overrides(const Scenario& scenario, const ScenarioOverrides& overrides) {
  Scenario s = scenario;
  if (auto error = apply_scenario_overrides(s, overrides)) raise_scenario_error(*error);
  return s;
}

void bind_scenario(py::module_& m) {
  static py::exception<ScenarioError> type(m, "ScenarioError", PyExc_ValueError);
  type.doc() =
      "A scenario (file, dict, override or generator request) that fleetbed refuses. str() is "
      "the command line's 'file:line:column: key: message'; the attributes file, line, "
      "column and key are None where the error has none.";
  scenario_error_type = type;

  py::class_<Scenario>(m, "Scenario",
                       "A validated scenario: world, vehicles and every setting "
                       "(scenarios/README.md). Immutable from Python.")
      .def_static(
          "_from_file",
          [](const std::string& path, bool check_placement) {
            return loaded(load_scenario_file(
                path, check_placement ? PlacementCheck::on : PlacementCheck::off));
          },
          py::arg("path"), py::arg("check_placement"))
      .def_static(
          "from_yaml",
          [](const std::string& text, const std::string& file) {
            return loaded(load_scenario_text(text, file));
          },
          py::arg("text"), py::arg("file") = "<string>",
          "Loads and validates scenario text (YAML or JSON); `file` names it in errors.")
      .def("to_yaml", &scenario_to_yaml,
           "The resolved scenario as YAML, every default written out (scenario.yaml).")
      .def(
          "to_dict",
          [](const Scenario& s) { return yaml_to_python(YAML::Load(scenario_to_yaml(s))); },
          "The resolved scenario as a dict of the YAML schema; from_dict() of it gives it back.")
      .def(
          "with_overrides",
          [](const Scenario& s, const std::string& preset, const std::string& interference,
             int max_iterations, const std::string& vehicle_model, double duration,
             const std::vector<std::string>& sets, const std::string& planner) {
            ScenarioOverrides o;
            o.preset = preset;
            o.planner = planner;
            o.interference = interference;
            o.max_iterations = max_iterations;
            o.vehicle_model = vehicle_model;
            o.duration = duration;
            o.sets = sets;
            return with_overrides(s, o);
          },
          py::arg("preset") = "", py::arg("interference") = "", py::arg("max_iterations") = -1,
          py::arg("vehicle_model") = "", py::arg("duration") = -1.0,
          py::arg("sets") = std::vector<std::string>{}, py::arg("planner") = "",
          "A copy with the command line's overrides applied (--preset, --planner, "
          "--interference, --max-iterations, --vehicle-model, --duration, --set key=value); "
          "raises ScenarioError.")
      .def_property_readonly("name", [](const Scenario& s) { return s.name; })
      .def_property_readonly(
          "source", [](const Scenario& s) { return s.source; },
          "The file it was loaded from (or '<dict>', '<generated>').")
      .def_property_readonly("vehicles", &vehicle_names, "The vehicles' names, in order.")
      .def("__repr__", [](const Scenario& s) {
        return "<fleetbed.Scenario '" + s.name + "', " + std::to_string(s.vehicles.size()) +
               " vehicles>";
      });

  m.def(
      "_generate",
      [](const std::string& kind, std::uint64_t seed, int vehicles,
         const std::vector<std::pair<std::string, std::string>>& settings) {
        GeneratorRequest request;
        request.kind = kind;
        request.seed = seed;
        request.vehicles = vehicles;
        request.settings = settings;
        GeneratorResult result = generate_scenario(request);
        if (!result.ok()) raise_scenario_error("generate: " + result.error);
        return std::move(*result.scenario);
      },
      py::arg("kind"), py::arg("seed"), py::arg("vehicles"), py::arg("settings"));
  m.def("generator_names", &generator_names, "The generator kinds.");
}

}  // namespace fleetbed::python
