#include "fleetbed/record/run_files.h"

#include "fleetbed/record/csv.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

namespace fleetbed {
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
std::string for_each_row(const std::string& text, const std::vector<std::string>& required, const std::string& source,
                         RowFn&& row) {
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
    if (!columns.has(name)) return source + ":1: expected header '" + wanted + "', got '" + line + "' (no " + name + ")";
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells;
    if (!split_csv_line(line, cells))
      return source + ":" + std::to_string(number) + ": unterminated quote";
    if (cells.size() != columns.count)
      return source + ":" + std::to_string(number) + ": expected " + std::to_string(columns.count) + " columns, got " +
             std::to_string(cells.size());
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

RunFileRead<std::vector<Trajectory>> parse_plan_csv(const std::string& text, const std::string& source) {
  RunFileRead<std::vector<Trajectory>> result;
  std::map<std::string, size_t> index;
  std::vector<std::vector<double>> times;
  const std::vector<std::string> required = {"vehicle", "k", "t", "x", "y", "heading", "curvature"};
  result.error = for_each_row(text, required, source, [&](const std::vector<std::string>& c, const Columns& col) -> std::string {
    const std::string& name = c[col.at("vehicle")];
    int k = 0;
    if (!parse_int(c[col.at("k")], k) || k < 0) return "bad waypoint index '" + c[col.at("k")] + "'";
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
      return "waypoint " + std::to_string(k) + " of " + name + " out of order (expected " +
             std::to_string(tr.points.size()) + ")";
    tr.points.emplace_back(v[1], v[2]);
    times[it->second].push_back(v[0]);
    return "";
  });
  if (!result.ok()) {
    result.value.clear();
    return result;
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

RunFileRead<Trace> parse_trace_csv(const std::string& text, const std::vector<std::string>& vehicle_names,
                                   const std::string& source) {
  RunFileRead<Trace> result;
  const std::vector<std::string> required = {"t", "vehicle", "x", "y", "heading", "speed", "steer", "steer_cmd", "speed_cmd"};
  result.error = for_each_row(text, required, source, [&](const std::vector<std::string>& c, const Columns& col) -> std::string {
    TraceSample s;
    const std::string& name = c[col.at("vehicle")];
    s.vehicle = -1;
    for (size_t i = 0; i < vehicle_names.size(); ++i)
      if (vehicle_names[i] == name) s.vehicle = static_cast<int>(i);
    if (s.vehicle < 0) return "unknown vehicle '" + name + "'";
    double v[8] = {};
    const std::string e =
        parse_numbers(c, col, {"t", "x", "y", "heading", "speed", "steer", "steer_cmd", "speed_cmd"}, v);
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

RunFileRead<std::vector<IterationRecord>> parse_convergence_csv(const std::string& text, const std::string& source) {
  RunFileRead<std::vector<IterationRecord>> result;
  const std::vector<std::string> required = {"iteration",     "grad_norm",         "cost_total",    "cost_smooth",
                                             "cost_obstacle", "cost_interference", "cost_curvature"};
  result.error = for_each_row(text, required, source, [&](const std::vector<std::string>& c, const Columns& col) -> std::string {
    IterationRecord r;
    if (!parse_int(c[col.at("iteration")], r.iteration)) return "bad iteration '" + c[col.at("iteration")] + "'";
    double v[6] = {};
    const std::string e = parse_numbers(
        c, col, {"grad_norm", "cost_total", "cost_smooth", "cost_obstacle", "cost_interference", "cost_curvature"}, v);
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

RunFileRead<std::vector<std::string>> parse_report_end_headings(const std::string& text, const std::string& source) {
  RunFileRead<std::vector<std::string>> result;
  const nlohmann::json report = nlohmann::json::parse(text, nullptr, false);
  if (report.is_discarded() || !report.is_object()) {
    result.error = source + ": not a JSON object";
    return result;
  }
  if (!report.contains("vehicles")) return result;
  const nlohmann::json& list = report["vehicles"];
  if (!list.is_array()) {
    result.error = source + ": vehicles is not an array";
    return result;
  }
  for (size_t i = 0; i < list.size(); ++i) {
    const nlohmann::json& v = list[i];
    const std::string where = source + ": vehicles[" + std::to_string(i) + "]";
    if (!v.is_object() || !v.contains("name") || !v["name"].is_string()) {
      result.error = where + " has no name";
      return result;
    }
    if (!v.contains("plan_end_headings")) continue;
    if (!v["plan_end_headings"].is_boolean()) {
      result.error = where + ".plan_end_headings is not true or false";
      return result;
    }
    if (v["plan_end_headings"].get<bool>()) result.value.push_back(v["name"].get<std::string>());
  }
  return result;
}

RunFileRead<std::vector<CollisionEvent>> parse_report_collisions(const std::string& text, const std::string& source) {
  RunFileRead<std::vector<CollisionEvent>> result;
  const nlohmann::json report = nlohmann::json::parse(text, nullptr, false);
  if (report.is_discarded() || !report.is_object()) {
    result.error = source + ": not a JSON object";
    return result;
  }
  const nlohmann::json* list = nullptr;
  if (report.contains("collisions")) list = &report["collisions"];
  for (const auto& [key, section] : report.items())
    if (list == nullptr && section.is_object() && section.contains("collisions")) list = &section["collisions"];
  if (list == nullptr) return result;
  if (!list->is_array()) {
    result.error = source + ": collisions is not an array";
    return result;
  }
  for (size_t i = 0; i < list->size(); ++i) {
    const nlohmann::json& j = (*list)[i];
    const std::string where = source + ": collisions[" + std::to_string(i) + "]";
    if (!j.is_object()) {
      result.error = where + " is not an object";
      break;
    }
    CollisionEvent e;
    auto number = [&](const char* key, double& out) {
      if (!j.contains(key)) return true;  // optional: relative_speed may be missing in old reports
      if (!j[key].is_number()) return false;
      out = j[key].get<double>();
      return true;
    };
    if (!j.contains("t") || !number("t", e.t) || !number("x", e.x) || !number("y", e.y) ||
        !number("relative_speed", e.relative_speed)) {
      result.error = where + ": t, x, y and relative_speed must be numbers";
      break;
    }
    e.a = j.value("a", std::string());
    e.b = j.value("b", std::string());
    const std::string kind = j.value("kind", std::string());
    bool known = false;
    for (CollisionKind k : {CollisionKind::vehicle_vehicle, CollisionKind::vehicle_obstacle, CollisionKind::vehicle_wall})
      if (kind == collision_kind_name(k)) {
        e.kind = k;
        known = true;
      }
    if (!known) {
      result.error = where + ": unknown kind '" + kind + "'";
      break;
    }
    result.value.push_back(e);
  }
  if (!result.ok()) result.value.clear();
  return result;
}

bool read_text_file(const std::string& path, std::string& contents, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot read " + path + ": " + std::strerror(errno);
    return false;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  contents = buffer.str();
  return true;
}

}  // namespace fleetbed
