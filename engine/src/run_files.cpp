#include "fleetbed/run_files.h"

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

// Splits one CSV line on commas (the run files never quote).
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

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

// Walks the rows of a CSV text after checking its header; calls `row(cells, line_number)`,
// which returns an error message or "".
template <class RowFn>
std::string for_each_row(const std::string& text, const std::string& header, const std::string& source, RowFn&& row) {
  std::istringstream in(text);
  std::string line;
  int number = 0;
  if (!std::getline(in, line)) return source + ":1: empty file, expected header " + header;
  ++number;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != header) return source + ":1: expected header '" + header + "', got '" + line + "'";
  const size_t columns = split_csv(header).size();
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto cells = split_csv(line);
    if (cells.size() != columns)
      return source + ":" + std::to_string(number) + ": expected " + std::to_string(columns) + " columns, got " +
             std::to_string(cells.size());
    const std::string error = row(cells, number);
    if (!error.empty()) return source + ":" + std::to_string(number) + ": " + error;
  }
  return "";
}

// Parses cells[first .. first + count) as numbers into `out`.
std::string parse_numbers(const std::vector<std::string>& cells, size_t first, size_t count, double* out,
                          const std::vector<std::string>& names) {
  for (size_t i = 0; i < count; ++i)
    if (!parse_number(cells[first + i], out[i])) return "bad number '" + cells[first + i] + "' in column " + names[first + i];
  return "";
}

}  // namespace

RunFileRead<std::vector<Trajectory>> parse_plan_csv(const std::string& text, const std::string& source) {
  const std::string header = "vehicle,k,t,x,y,heading,curvature";
  const auto names = split_csv(header);
  RunFileRead<std::vector<Trajectory>> result;
  std::map<std::string, size_t> index;
  std::vector<std::vector<double>> times;
  result.error = for_each_row(text, header, source, [&](const std::vector<std::string>& c, int) -> std::string {
    int k = 0;
    if (!parse_int(c[1], k) || k < 0) return "bad waypoint index '" + c[1] + "'";
    double v[5] = {};
    const std::string e = parse_numbers(c, 2, 5, v, names);
    if (!e.empty()) return e;
    auto [it, fresh] = index.try_emplace(c[0], result.value.size());
    if (fresh) {
      result.value.emplace_back();
      result.value.back().vehicle = c[0];
      times.emplace_back();
    }
    Trajectory& tr = result.value[it->second];
    if (static_cast<size_t>(k) != tr.points.size())
      return "waypoint " + std::to_string(k) + " of " + c[0] + " out of order (expected " +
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
  const std::string header = "t,vehicle,x,y,heading,speed,steer,steer_cmd,speed_cmd";
  const auto names = split_csv(header);
  RunFileRead<Trace> result;
  result.error = for_each_row(text, header, source, [&](const std::vector<std::string>& c, int) -> std::string {
    TraceSample s;
    if (!parse_number(c[0], s.t)) return "bad number '" + c[0] + "' in column t";
    s.vehicle = -1;
    for (size_t i = 0; i < vehicle_names.size(); ++i)
      if (vehicle_names[i] == c[1]) s.vehicle = static_cast<int>(i);
    if (s.vehicle < 0) return "unknown vehicle '" + c[1] + "'";
    double v[7] = {};
    const std::string e = parse_numbers(c, 2, 7, v, names);
    if (!e.empty()) return e;
    s.x = v[0];
    s.y = v[1];
    s.heading = v[2];
    s.speed = v[3];
    s.steer = v[4];
    s.steer_cmd = v[5];
    s.speed_cmd = v[6];
    result.value.push_back(s);
    return "";
  });
  if (!result.ok()) result.value.clear();
  return result;
}

RunFileRead<std::vector<IterationRecord>> parse_convergence_csv(const std::string& text, const std::string& source) {
  const std::string header =
      "iteration,grad_norm,cost_total,cost_smooth,cost_obstacle,cost_interference,cost_curvature";
  const auto names = split_csv(header);
  RunFileRead<std::vector<IterationRecord>> result;
  result.error = for_each_row(text, header, source, [&](const std::vector<std::string>& c, int) -> std::string {
    IterationRecord r;
    if (!parse_int(c[0], r.iteration)) return "bad iteration '" + c[0] + "'";
    double v[6] = {};
    const std::string e = parse_numbers(c, 1, 6, v, names);
    if (!e.empty()) return e;
    r.grad_norm = v[0];
    r.cost_total = v[1];
    r.cost_smooth = v[2];
    r.cost_obstacle = v[3];
    r.cost_interference = v[4];
    r.cost_curvature = v[5];
    result.value.push_back(r);
    return "";
  });
  if (!result.ok()) result.value.clear();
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
