#include "fleetbed/record/external_plan.h"

#include "fleetbed/record/csv.h"
#include "fleetbed/record/files.h"
#include "fleetbed/record/output.h"
#include "fleetbed/scenario/import_clcbs.h"
#include "fleetbed/scenario/scenario_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <utility>

namespace fleetbed {

namespace {

/// Below this a segment does not move (m): a CL-CBS wait, or a vehicle holding its goal.
constexpr double kStandstill = 1e-9;

/// Thrown inside the readers only; turned into ExternalPlanRead::error at the API boundary.
struct ReadFailure {
  std::string error;
};

[[noreturn]] void fail(const std::string& file, int line, int column, const std::string& key,
                       const std::string& message) {
  throw ReadFailure{ScenarioError{file, line, column, key, message}.to_string()};
}

[[noreturn]] void fail_at(const std::string& file, const YAML::Node& node, const std::string& key,
                          const std::string& message) {
  const YAML::Mark mark = node.Mark();
  fail(file, mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0, key,
       message);
}

/// The index of the scenario's vehicle called `name`, or -1.
int vehicle_index(const Scenario& scenario, const std::string& name) {
  for (std::size_t i = 0; i < scenario.vehicles.size(); ++i)
    if (scenario.vehicles[i].name == name) return static_cast<int>(i);
  return -1;
}

/// The trajectories by scenario index, in the scenario's order; a vehicle without one gets
/// an empty trajectory, or an error naming it (ExternalPlanOptions::require_every_vehicle).
std::vector<Trajectory> in_scenario_order(const Scenario& scenario,
                                          std::map<int, Trajectory> by_index,
                                          const ExternalPlanOptions& options,
                                          const std::string& file, int line, int column,
                                          const std::string& key) {
  std::vector<Trajectory> ordered;
  for (std::size_t i = 0; i < scenario.vehicles.size(); ++i) {
    auto it = by_index.find(static_cast<int>(i));
    if (it == by_index.end()) {
      if (options.require_every_vehicle)
        fail(file, line, column, key,
             "no plan for vehicle '" + scenario.vehicles[i].name + "' of the scenario");
      Trajectory empty;
      empty.vehicle = scenario.vehicles[i].name;
      ordered.push_back(empty);
    } else {
      ordered.push_back(std::move(it->second));
    }
  }
  return ordered;
}

double read_number(const std::string& file, const YAML::Node& map, const char* name,
                   const std::string& key) {
  const YAML::Node node = map[name];
  const std::string where = key + "." + name;
  if (!node) fail_at(file, map, where, "missing");
  double value = 0.0;
  bool parsed = node.IsScalar();
  if (parsed) {
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      parsed = false;
    }
  }
  if (!parsed) fail_at(file, node, where, "expected a number");
  if (!std::isfinite(value)) fail_at(file, node, where, "must be finite");
  return value;
}

// ---- CL-CBS solution: schedule: {agentN: [{x, y, yaw, t}, ...]}

/// Significant digits of a number as written ("62.9464": 6, "0.5": 1, "21": 2).
int significant_digits(const std::string& text) {
  int digits = 0, zeros = 0;
  bool leading = true, point = false;
  for (const char c : text) {
    if (c == 'e' || c == 'E') break;
    if (c == '.') point = true;
    if (c < '0' || c > '9') continue;
    if (leading && c == '0') continue;
    leading = false;
    if (c == '0' && !point) {
      ++zeros;  // trailing zeros of a whole number say nothing of its precision
    } else {
      digits += zeros + 1;
      zeros = 0;
    }
  }
  return digits;
}

/// The rounding of a file that writes `digits` significant digits: half a unit in the last
/// digit of the largest magnitude among `values`.
double rounding_of(const std::vector<double>& values, int digits) {
  double largest = 0.0;
  for (const double v : values) largest = std::max(largest, std::abs(v));
  if (largest == 0.0 || digits <= 0) return 0.0;
  return 0.5 * std::pow(10.0, std::floor(std::log10(largest)) + 1.0 - digits);
}

/// Significant digits the file writes: the most any of its numbers has. Numbers printed by
/// a C++ stream (CL-CBS) have at most its precision, 6 by default, and fewer only where
/// trailing zeros were dropped.
struct Precision {
  int digits = 0;
  std::vector<double> positions, yaws;
  void note(const YAML::Node& node, double value, bool yaw) {
    digits = std::max(digits, significant_digits(node.Scalar()));
    (yaw ? yaws : positions).push_back(value);
  }
  /// m: both coordinates' rounding, and the centre's share of the yaw's (0.5 m from the
  /// rear axle, clcbs_pose_to_fleetbed()).
  double resolution() const {
    return std::sqrt(2.0) * rounding_of(positions, digits) +
           0.5 * clcbs_vehicle_model().wheelbase * rounding_of(yaws, digits);
  }
};

PlanResult read_clcbs_solution(const Scenario& scenario, const std::string& text,
                               const std::string& file, const ExternalPlanOptions& options,
                               double& resolution) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    fail(file, e.mark.line + 1, e.mark.column + 1, "", e.msg);
  }
  if (!root || root.IsNull())
    fail(file, 0, 0, "",
         "empty file: no schedule (CL-CBS writes an empty output file when it finds no solution)");
  if (!root.IsMap()) fail_at(file, root, "", "a CL-CBS solution is a map with 'schedule'");
  const YAML::Node schedule = root["schedule"];
  if (!schedule) fail_at(file, root, "schedule", "missing");
  if (!schedule.IsMap() || schedule.size() == 0)
    fail_at(file, schedule, "schedule", "expected a map from agent names to lists of states");

  std::map<int, Trajectory> by_index;
  std::map<int, std::vector<Pose>> poses_of;
  Precision precision;
  for (const auto& entry : schedule) {
    const std::string name = entry.first.as<std::string>();
    const std::string key = "schedule." + name;
    const int index = vehicle_index(scenario, name);
    if (index < 0)
      fail_at(file, entry.first, key,
              "vehicle '" + name + "' is not in the scenario " + scenario.name);
    if (by_index.count(index)) fail_at(file, entry.first, key, "a second schedule for " + name);
    const YAML::Node states = entry.second;
    if (!states.IsSequence() || states.size() == 0)
      fail_at(file, states, key, "expected a non-empty list of {x, y, yaw, t}");
    std::vector<Pose> poses;
    for (std::size_t k = 0; k < states.size(); ++k) {
      const std::string at = key + "[" + std::to_string(k) + "]";
      const YAML::Node state = states[k];
      if (!state.IsMap()) fail_at(file, state, at, "expected a map {x, y, yaw, t}");
      const double x = read_number(file, state, "x", at);
      const double y = read_number(file, state, "y", at);
      const double yaw = read_number(file, state, "yaw", at);
      const double t = read_number(file, state, "t", at);
      precision.note(state["x"], x, false);
      precision.note(state["y"], y, false);
      precision.note(state["yaw"], yaw, true);
      if (t != static_cast<double>(k))
        fail_at(file, state["t"], at + ".t",
                "expected step index " + std::to_string(k) + " (the states' t count 0, 1, 2, ...)");
      poses.push_back(clcbs_pose_to_fleetbed(x, y, yaw));
    }
    if (poses.size() == 1) poses.push_back(poses.front());  // at its goal already: it waits
    Trajectory tr;
    tr.vehicle = name;
    for (const Pose& p : poses) tr.points.emplace_back(p.x, p.y);
    tr.end_headings = EndHeadings{poses.front().heading, poses.back().heading};
    tr.gears = gears_from_motion(poses);
    if (!tr.has_reverse()) tr.gears.clear();
    by_index.emplace(index, std::move(tr));
    poses_of.emplace(index, std::move(poses));
  }
  resolution = precision.resolution();
  const YAML::Mark mark = schedule.Mark();
  PlanResult plan;
  plan.trajectories = in_scenario_order(scenario, std::move(by_index), options, file, mark.line + 1,
                                        mark.column + 1, "schedule");
  if (!(options.step_time >= 0.0) || !std::isfinite(options.step_time))
    fail(file, 0, 0, "", "the step time must be positive and finite");
  const bool chosen = options.step_time == 0.0;
  const double dt = chosen ? clcbs_step_time(scenario, plan.trajectories) : options.step_time;
  std::size_t steps = 0;
  for (std::size_t i = 0; i < plan.trajectories.size(); ++i) {
    Trajectory& tr = plan.trajectories[i];
    tr.dt = dt;
    steps = std::max(steps, tr.points.size() > 0 ? tr.points.size() - 1 : 0);
    const auto poses = poses_of.find(static_cast<int>(i));
    if (options.retime && poses != poses_of.end()) {
      const std::vector<Gear> gears = gears_from_motion(poses->second);
      Trajectory retimed =
          retime_poses(poses->second, gears, scenario.vehicles[i].model, dt, *options.retime);
      retimed.vehicle = tr.vehicle;
      tr = std::move(retimed);
    }
  }
  char message[200];
  if (options.retime) {
    std::snprintf(message, sizeof message,
                  "CL-CBS solution: %zu steps, retimed at %.6g s (%.3g of max_accel; a wait "
                  "%.6g s)",
                  steps, options.retime->dt, options.retime->accel_fraction, dt);
    plan.message = message;
    return plan;
  }
  std::snprintf(message, sizeof message, "CL-CBS solution: %zu steps of %.6g s (%s)", steps, dt,
                chosen ? "the smallest step time within every vehicle's max_speed" : "--step-time");
  plan.message = message;
  return plan;
}

// ---- plan.csv

/// What the checks of plan.csv need beyond parse_plan_csv(): each vehicle's first line.
struct CsvRows {
  std::map<std::string, int> first_line;
};

/// Checks that every waypoint's t, x and y are finite (strtod reads "nan" and "inf") and
/// that waypoint k of every vehicle is at k * dt (within 1e-6 dt), dt from the vehicle's
/// trajectory; the file has passed parse_plan_csv(), so every row is well formed.
CsvRows check_plan_csv_rows(const std::string& text, const std::string& file,
                            const std::vector<Trajectory>& trajectories) {
  std::map<std::string, double> dt;
  for (const Trajectory& tr : trajectories) dt[tr.vehicle] = tr.dt;
  CsvRows rows;
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> cells;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  split_csv_line(line, cells);
  std::size_t vehicle = 0, k_column = 0, t_column = 0, x_column = 0, y_column = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i] == "vehicle") vehicle = i;
    if (cells[i] == "k") k_column = i;
    if (cells[i] == "t") t_column = i;
    if (cells[i] == "x") x_column = i;
    if (cells[i] == "y") y_column = i;
  }
  for (int number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || !split_csv_line(line, cells)) continue;
    const std::string& name = cells[vehicle];
    rows.first_line.emplace(name, number);
    for (const auto& [column, key] :
         {std::pair<std::size_t, const char*>{t_column, "t"}, {x_column, "x"}, {y_column, "y"}})
      if (!std::isfinite(std::strtod(cells[column].c_str(), nullptr)))
        fail(file, number, static_cast<int>(column) + 1, key,
             "waypoint " + cells[k_column] + " of " + name + " has " + key + " = " + cells[column] +
                 "; it must be a finite number");
    const double k = std::strtod(cells[k_column].c_str(), nullptr);
    const double t = std::strtod(cells[t_column].c_str(), nullptr);
    const double expected = k * dt[name];
    if (std::abs(t - expected) > 1e-6 * dt[name]) {
      std::ostringstream s;
      s.precision(17);
      s << "waypoint " << cells[k_column] << " of " << name << " is at t = " << cells[t_column]
        << ", expected k * dt = " << expected
        << " (a plan's waypoints are at a uniform time step from t = 0)";
      fail(file, number, static_cast<int>(t_column) + 1, "t", s.str());
    }
  }
  return rows;
}

PlanResult read_plan_csv(const Scenario& scenario, const std::string& text, const std::string& file,
                         const ExternalPlanOptions& options) {
  if (options.step_time != 0.0)
    fail(file, 0, 0, "", "a step time applies to CL-CBS solutions; plan.csv has its own times");
  if (options.retime)
    fail(file, 0, 0, "", "retiming applies to CL-CBS solutions; plan.csv has its own times");
  RunFileRead<std::vector<Trajectory>> read = parse_plan_csv(text, file);
  if (!read.ok()) throw ReadFailure{read.error};
  const CsvRows rows = check_plan_csv_rows(text, file, read.value);
  std::map<int, Trajectory> by_index;
  std::size_t waypoints = 0;
  for (Trajectory& tr : read.value) {
    const int index = vehicle_index(scenario, tr.vehicle);
    if (index < 0)
      fail(file, rows.first_line.at(tr.vehicle), 1, "vehicle",
           "vehicle '" + tr.vehicle + "' is not in the scenario " + scenario.name);
    waypoints += tr.points.size();
    by_index.emplace(index, std::move(tr));
  }
  PlanResult plan;
  plan.trajectories =
      in_scenario_order(scenario, std::move(by_index), options, file, 1, 1, "vehicle");
  plan.message = "plan.csv: " + std::to_string(waypoints) + " waypoints";
  return plan;
}

}  // namespace

ExternalPlanFormat external_plan_format(const std::string& path) {
  const std::string suffix = ".csv";
  const bool csv = path.size() >= suffix.size() &&
                   path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  return csv ? ExternalPlanFormat::plan_csv : ExternalPlanFormat::clcbs_solution;
}

ExternalPlanRead read_external_plan_text(const Scenario& scenario, const std::string& text,
                                         const std::string& source,
                                         const ExternalPlanOptions& options) {
  ExternalPlanRead result;
  result.format = external_plan_format(source);
  try {
    PlanResult plan =
        result.format == ExternalPlanFormat::plan_csv
            ? read_plan_csv(scenario, text, source, options)
            : read_clcbs_solution(scenario, text, source, options, result.coordinate_resolution);
    plan.status = PlannerStatus::external;
    plan.source = source;
    result.plan = std::move(plan);
  } catch (const ReadFailure& f) {
    result.error = f.error;
  } catch (const YAML::Exception& e) {
    result.error = ScenarioError{source, e.mark.line + 1, e.mark.column + 1, "", e.msg}.to_string();
  }
  return result;
}

ExternalPlanRead read_external_plan_file(const Scenario& scenario, const std::string& path,
                                         const ExternalPlanOptions& options) {
  const std::optional<std::string> text = read_file_if_exists(path);
  if (!text) {
    ExternalPlanRead result;
    result.format = external_plan_format(path);
    result.error = path + ": no such plan file";
    return result;
  }
  return read_external_plan_text(scenario, *text, path, options);
}

Scenario with_plan_resolution(Scenario scenario, const ExternalPlanRead& read) {
  scenario.check.coordinate_resolution =
      std::max(scenario.check.coordinate_resolution, read.coordinate_resolution);
  return scenario;
}

Scenario with_plan_file_resolution(const Scenario& scenario, const std::string& path,
                                   const ExternalPlanOptions& options) {
  return with_plan_resolution(scenario, read_external_plan_file(scenario, path, options));
}

std::vector<Gear> gears_from_motion(const std::vector<Pose>& poses) {
  std::vector<std::optional<Gear>> moving;
  for (std::size_t k = 0; k + 1 < poses.size(); ++k) {
    const Vec2 d(poses[k + 1].x - poses[k].x, poses[k + 1].y - poses[k].y);
    const Vec2 facing(std::cos(poses[k].heading) + std::cos(poses[k + 1].heading),
                      std::sin(poses[k].heading) + std::sin(poses[k + 1].heading));
    if (d.norm() < kStandstill)
      moving.emplace_back();
    else
      moving.emplace_back(d.dot(facing) < 0.0 ? Gear::reverse : Gear::forward);
  }
  std::optional<Gear> first;
  for (const auto& g : moving)
    if (g && !first) first = g;
  std::vector<Gear> gears;
  Gear current = first.value_or(Gear::forward);
  for (const auto& g : moving) {
    if (g) current = *g;
    gears.push_back(current);
  }
  return gears;
}

double clcbs_step_time(const Scenario& scenario, const std::vector<Trajectory>& trajectories) {
  double dt = 0.0;
  for (std::size_t r = 0; r < trajectories.size() && r < scenario.vehicles.size(); ++r) {
    const Trajectory& tr = trajectories[r];
    const VehicleModel& model = scenario.vehicles[r].model;
    for (std::size_t k = 0; k + 1 < tr.points.size(); ++k) {
      // A reverse step within the reverse speed; a model that cannot reverse is held to its
      // forward speed here and its reverse steps are the checker's violations.
      const bool reverse = tr.gear(k) == Gear::reverse && model.max_reverse_speed > 0.0;
      const double limit = reverse ? model.max_reverse_speed : model.max_speed;
      dt = std::max(dt, (tr.points[k + 1] - tr.points[k]).norm() / limit);
    }
  }
  return dt > 0.0 ? dt : 1.0;
}

}  // namespace fleetbed
