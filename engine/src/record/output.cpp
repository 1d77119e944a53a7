#include "fleetbed/record/output.h"

#include "fleetbed/record/csv.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>

namespace fleetbed {

std::string plan_csv(const Scenario& scenario, const PlanResult& plan) {
  std::ostringstream out;
  out << "vehicle,k,t,x,y,heading,curvature,direction\n";
  for (size_t r = 0; r < plan.trajectories.size(); ++r) {
    const Trajectory& tr = plan.trajectories[r];
    const VehicleSpec& v = scenario.vehicles[r];
    const auto headings =
        waypoint_headings(tr, v.start.heading, v.goal.heading, v.model.heading_wheelbase());
    const auto curvatures = waypoint_curvatures(tr);
    const std::string vehicle = csv_cell(tr.vehicle);
    for (size_t k = 0; k < tr.points.size(); ++k) {
      // The gear of the segment that leaves waypoint k; the last row repeats the last one's.
      const size_t segment = k + 1 < tr.points.size() ? k : (k > 0 ? k - 1 : 0);
      const int direction = tr.points.size() >= 2 ? static_cast<int>(tr.gear(segment)) : 1;
      out << vehicle << ',' << k << ',' << format_double(tr.dt * static_cast<double>(k)) << ','
          << format_double(tr.points[k].x()) << ',' << format_double(tr.points[k].y()) << ','
          << format_double(headings[k]) << ',' << format_double(curvatures[k]) << ',' << direction
          << '\n';
    }
  }
  return out.str();
}

std::string convergence_csv(const PlanResult& plan) {
  std::ostringstream out;
  out << "iteration,grad_norm,cost_total,cost_smooth,cost_obstacle,cost_interference,cost_"
         "curvature,cost_speed\n";
  for (const IterationRecord& r : plan.history) {
    out << r.iteration << ',' << format_double(r.grad_norm) << ',' << format_double(r.cost_total)
        << ',' << format_double(r.cost_smooth) << ',' << format_double(r.cost_obstacle) << ','
        << format_double(r.cost_interference) << ',' << format_double(r.cost_curvature) << ','
        << format_double(r.cost_speed) << '\n';
  }
  return out.str();
}

namespace {

bool parse_number(const std::string& cell, double& out) {
  if (cell.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() + cell.size() && errno != ERANGE;
}

bool parse_int(const std::string& cell, int& out) {
  double v = 0.0;
  if (!parse_number(cell, v) || v != std::floor(v) || std::abs(v) > 2e9) return false;
  out = static_cast<int>(v);
  return true;
}

// The columns of a CSV file by name: the header must hold every required column, in any
// order; other columns (added by later versions) are ignored.
struct Columns {
  std::map<std::string, size_t> index;
  size_t count = 0;
  bool has(const std::string& name) const { return index.count(name) > 0; }
  size_t at(const std::string& name) const { return index.at(name); }
};

// Walks the rows of a CSV text after checking its header; calls `row(cells, columns)`,
// which returns an error message or "".
template <class RowFn>
std::string for_each_row(const std::string& text, const std::vector<std::string>& required,
                         const std::string& source, RowFn&& row) {
  std::istringstream in(text);
  std::string line;
  int number = 0;
  std::string wanted;
  for (const std::string& name : required) wanted += (wanted.empty() ? "" : ",") + name;
  if (!std::getline(in, line)) return source + ":1: empty file, expected header " + wanted;
  ++number;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  Columns columns;
  std::vector<std::string> names;
  if (!split_csv_line(line, names)) return source + ":1: unterminated quote in the header";
  columns.count = names.size();
  for (size_t i = 0; i < names.size(); ++i) columns.index.emplace(names[i], i);
  for (const std::string& name : required)
    if (!columns.has(name))
      return source + ":1: expected header '" + wanted + "', got '" + line + "' (no " + name + ")";
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells;
    if (!split_csv_line(line, cells))
      return source + ":" + std::to_string(number) + ": unterminated quote";
    if (cells.size() != columns.count)
      return source + ":" + std::to_string(number) + ": expected " + std::to_string(columns.count) +
             " columns, got " + std::to_string(cells.size());
    const std::string error = row(cells, columns);
    if (!error.empty()) return source + ":" + std::to_string(number) + ": " + error;
  }
  return "";
}

// Parses the named columns of a row as numbers into `out`.
std::string parse_numbers(const std::vector<std::string>& cells, const Columns& columns,
                          const std::vector<const char*>& names, double* out) {
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string& cell = cells[columns.at(names[i])];
    if (!parse_number(cell, out[i])) return "bad number '" + cell + "' in column " + names[i];
  }
  return "";
}

}  // namespace

RunFileRead<std::vector<Trajectory>> parse_plan_csv(const std::string& text,
                                                    const std::string& source) {
  RunFileRead<std::vector<Trajectory>> result;
  std::map<std::string, size_t> index;
  std::vector<std::vector<double>> times;
  const std::vector<std::string> required = {"vehicle", "k", "t", "x", "y", "heading", "curvature"};
  result.error =
      for_each_row(text, required, source,
                   [&](const std::vector<std::string>& c, const Columns& col) -> std::string {
                     const std::string& name = c[col.at("vehicle")];
                     int k = 0;
                     if (!parse_int(c[col.at("k")], k) || k < 0)
                       return "bad waypoint index '" + c[col.at("k")] + "'";
                     double v[3] = {};
                     const std::string e = parse_numbers(c, col, {"t", "x", "y"}, v);
                     if (!e.empty()) return e;
                     auto [it, fresh] = index.try_emplace(name, result.value.size());
                     if (fresh) {
                       result.value.emplace_back();
                       result.value.back().vehicle = name;
                       times.emplace_back();
                     }
                     Trajectory& tr = result.value[it->second];
                     if (static_cast<size_t>(k) != tr.points.size())
                       return "waypoint " + std::to_string(k) + " of " + name +
                              " out of order (expected " + std::to_string(tr.points.size()) + ")";
                     Gear gear = Gear::forward;
                     if (col.has("direction")) {
                       const std::string& cell = c[col.at("direction")];
                       if (cell == "-1")
                         gear = Gear::reverse;
                       else if (cell != "1")
                         return "bad direction '" + cell + "' (expected 1 or -1)";
                     }
                     tr.points.emplace_back(v[1], v[2]);
                     // Row k's direction is segment k's; the last row's only repeats it.
                     tr.gears.push_back(gear);
                     times[it->second].push_back(v[0]);
                     return "";
                   });
  if (!result.ok()) {
    result.value.clear();
    return result;
  }
  for (Trajectory& tr : result.value) {
    tr.gears.pop_back();                      // one gear per segment, none for the last row
    if (!tr.has_reverse()) tr.gears.clear();  // all forward: the empty form
  }
  for (size_t r = 0; r < result.value.size(); ++r) {
    const auto& t = times[r];
    result.value[r].dt = t.size() >= 2 ? t[1] - t[0] : 1.0;
    if (!(result.value[r].dt > 0.0)) {
      result.error = source + ": waypoint times of " + result.value[r].vehicle + " do not increase";
      result.value.clear();
      return result;
    }
  }
  return result;
}

RunFileRead<Trace> parse_trace_csv(const std::string& text,
                                   const std::vector<std::string>& vehicle_names,
                                   const std::string& source) {
  RunFileRead<Trace> result;
  const std::vector<std::string> required = {"t",     "vehicle", "x",         "y",        "heading",
                                             "speed", "steer",   "steer_cmd", "speed_cmd"};
  result.error = for_each_row(
      text, required, source,
      [&](const std::vector<std::string>& c, const Columns& col) -> std::string {
        TraceSample s;
        const std::string& name = c[col.at("vehicle")];
        s.vehicle = -1;
        for (size_t i = 0; i < vehicle_names.size(); ++i)
          if (vehicle_names[i] == name) s.vehicle = static_cast<int>(i);
        if (s.vehicle < 0) return "unknown vehicle '" + name + "'";
        double v[8] = {};
        const std::string e = parse_numbers(
            c, col, {"t", "x", "y", "heading", "speed", "steer", "steer_cmd", "speed_cmd"}, v);
        if (!e.empty()) return e;
        s.t = v[0];
        s.x = v[1];
        s.y = v[2];
        s.heading = v[3];
        s.speed = v[4];
        s.steer = v[5];
        s.steer_cmd = v[6];
        s.speed_cmd = v[7];
        result.value.push_back(s);
        return "";
      });
  if (!result.ok()) result.value.clear();
  return result;
}

RunFileRead<std::vector<IterationRecord>> parse_convergence_csv(const std::string& text,
                                                                const std::string& source) {
  RunFileRead<std::vector<IterationRecord>> result;
  const std::vector<std::string> required = {"iteration",     "grad_norm",     "cost_total",
                                             "cost_smooth",   "cost_obstacle", "cost_interference",
                                             "cost_curvature"};
  result.error = for_each_row(
      text, required, source,
      [&](const std::vector<std::string>& c, const Columns& col) -> std::string {
        IterationRecord r;
        if (!parse_int(c[col.at("iteration")], r.iteration))
          return "bad iteration '" + c[col.at("iteration")] + "'";
        double v[6] = {};
        const std::string e =
            parse_numbers(c, col,
                          {"grad_norm", "cost_total", "cost_smooth", "cost_obstacle",
                           "cost_interference", "cost_curvature"},
                          v);
        if (!e.empty()) return e;
        r.grad_norm = v[0];
        r.cost_total = v[1];
        r.cost_smooth = v[2];
        r.cost_obstacle = v[3];
        r.cost_interference = v[4];
        r.cost_curvature = v[5];
        // Columns of later versions, read when present.
        if (col.has("cost_speed") && !parse_number(c[col.at("cost_speed")], r.cost_speed))
          return "bad number '" + c[col.at("cost_speed")] + "' in column cost_speed";
        result.value.push_back(r);
        return "";
      });
  if (!result.ok()) result.value.clear();
  return result;
}

}  // namespace fleetbed
