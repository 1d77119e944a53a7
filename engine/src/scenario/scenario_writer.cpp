// Writes a scenario back as YAML with every default filled in (the resolved scenario a
// run saves so that it can be repeated from that file alone).
#include "fleetbed/scenario/scenario_loader.h"

#include "fleetbed/core/number_text.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <type_traits>

namespace fleetbed {
namespace {

std::string shortest(double value) { return format_shortest(value); }

/// Degrees text that the loader turns back into exactly `radians`.
std::string degrees(double radians) {
  const double deg = rad_to_deg(radians);
  if (deg_to_rad(std::strtod(shortest(deg).c_str(), nullptr)) == radians) return shortest(deg);
  char buf[40];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, deg);
    if (deg_to_rad(std::strtod(buf, nullptr)) == radians) return buf;
  }
  // No decimal degree value maps exactly; try the neighbours of the nearest one.
  double candidate = deg;
  for (int i = 0; i < 8; ++i) {
    candidate = std::nextafter(candidate, radians > deg_to_rad(candidate) ? INFINITY : -INFINITY);
    std::snprintf(buf, sizeof buf, "%.17g", candidate);
    if (deg_to_rad(std::strtod(buf, nullptr)) == radians) return buf;
  }
  return shortest(deg);
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string point(const Vec2& p) { return "[" + shortest(p.x()) + ", " + shortest(p.y()) + "]"; }
std::string pose(const Pose& p) {
  return "[" + shortest(p.x) + ", " + shortest(p.y) + ", " + degrees(p.heading) + "]";
}

/// Writes the fields of a configuration struct as one `key: value` line each.
struct FieldWriter {
  std::ostringstream& out;
  std::string indent;

  void line(const char* key, const std::string& value) {
    out << indent << key << ": " << value << '\n';
  }
  void operator()(const char* key, double& v, const char*) { line(key, shortest(v)); }
  void operator()(const char* key, int& v, const char*) { line(key, std::to_string(v)); }
  void operator()(const char* key, bool& v, const char*) { line(key, v ? "true" : "false"); }
  void operator()(const char* key, std::string& v, const char*) { line(key, quoted(v)); }
  void operator()(const char* key, Degrees d, const char*) { line(key, degrees(d.radians)); }
  template <class E, class = std::enable_if_t<std::is_enum_v<E>>>
  void operator()(const char* key, E& v, const char*) {
    line(key, enum_name(v));
  }
};

}  // namespace

std::string scenario_to_yaml(const Scenario& scenario) {
  Scenario s = scenario;  // visit_fields takes non-const references
  std::ostringstream out;
  out << "# Resolved scenario: every setting written out, so that this file alone repeats the "
         "run.\n";
  out << "name: " << quoted(s.name) << '\n';
  out << "world:\n";
  if (s.world.bounds)
    out << "  bounds: [" << shortest(s.world.bounds->min.x()) << ", "
        << shortest(s.world.bounds->min.y()) << ", " << shortest(s.world.bounds->max.x()) << ", "
        << shortest(s.world.bounds->max.y()) << "]\n";
  out << "  obstacles:" << (s.world.obstacles.empty() ? " []" : "") << '\n';
  for (const Obstacle& o : s.world.obstacles) {
    switch (o.kind) {
      case ShapeKind::circle:
        out << "    - {circle: {center: " << point(o.center) << ", radius: " << shortest(o.radius)
            << "}}\n";
        break;
      case ShapeKind::box:
        out << "    - {box: {center: " << point(o.center) << ", size: " << point(o.size)
            << ", angle_deg: " << degrees(o.angle) << "}}\n";
        break;
      case ShapeKind::polygon: {
        out << "    - {polygon: {points: [";
        for (size_t i = 0; i < o.vertices.size(); ++i)
          out << (i ? ", " : "") << point(o.vertices[i]);
        out << "]}}\n";
        break;
      }
    }
  }
  out << "vehicles:\n";
  for (VehicleSpec& v : s.vehicles) {
    out << "  - name: " << quoted(v.name) << '\n';
    out << "    start: " << pose(v.start) << '\n';
    out << "    goal: " << pose(v.goal) << '\n';
    out << "    model:\n";
    out << "      name: " << quoted(v.model.name) << '\n';
    out << "      point: " << (v.model.point ? "true" : "false") << '\n';
    visit_fields(v.model, FieldWriter{out, "      "});
  }
  out << "planner:\n";
  out << "  preset: " << quoted(s.planner.preset) << '\n';
  visit_fields(s.planner, FieldWriter{out, "  "});
  out << "tracker:\n";
  visit_fields(s.tracker, FieldWriter{out, "  "});
  out << "sim:\n";
  visit_fields(s.sim, FieldWriter{out, "  "});
  out << "render:\n";
  visit_fields(s.render, FieldWriter{out, "  "});
  out << "check:\n";
  visit_fields(s.check, FieldWriter{out, "  "});
  return out.str();
}

}  // namespace fleetbed
