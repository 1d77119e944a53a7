#pragma once
// Reads YAML nodes into the scenario model for the loader and the --set overrides,
// remembering where every key path was found so that later checks point at a line and
// column. Private to engine/src/scenario.

#include "fleetbed/core/fields.h"
#include "fleetbed/core/geometry.h"
#include "fleetbed/scenario/scenario_loader.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

namespace fleetbed::detail {

/// Thrown inside the loader only; turned into a ScenarioError at the API boundary.
struct LoadFailure {
  ScenarioError error;
};

/// Reads YAML nodes into the scenario model, remembering where every key path was found
/// so that later checks can point at a line and column.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& key,
                         const std::string& message) const {
    ScenarioError e;
    e.file = file_;
    e.line = mark.line >= 0 ? mark.line + 1 : 0;
    e.column = mark.column >= 0 ? mark.column + 1 : 0;
    e.key = key;
    e.message = message;
    throw LoadFailure{e};
  }
  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& message) const {
    fail(node.Mark(), key, message);
  }

  void remember(const std::string& key, const YAML::Mark& mark) { marks_[key] = mark; }

  /// The mark of a key path, or of its longest remembered prefix.
  YAML::Mark mark_of(std::string key) const {
    while (true) {
      auto it = marks_.find(key);
      if (it != marks_.end()) return it->second;
      const size_t cut = key.find_last_of(".[");
      if (cut == std::string::npos || cut == 0) break;
      key.resize(cut);
    }
    auto root = marks_.find("");
    return root != marks_.end() ? root->second : YAML::Mark();
  }

  /// Checks that `node` is a map whose keys are all in `allowed`, without duplicates;
  /// remembers each key's mark under `path.key`.
  void check_map(const YAML::Node& node, const std::string& path,
                 const std::set<std::string>& allowed) {
    if (!node.IsMap()) fail(node, path, "expected a map of keys");
    std::set<std::string> seen;
    for (const auto& kv : node) {
      const std::string k = kv.first.Scalar();
      const std::string full = path.empty() ? k : path + "." + k;
      if (!allowed.count(k)) {
        std::string choices;
        for (const auto& a : allowed) choices += (choices.empty() ? "" : ", ") + a;
        fail(kv.first, full, "unknown key (expected one of: " + choices + ")");
      }
      if (!seen.insert(k).second) fail(kv.first, full, "duplicate key");
      remember(full, kv.first.Mark());
    }
  }

  double number(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, key, "expected a number");
    double v = 0.0;
    if (!YAML::convert<double>::decode(node, v))
      fail(node, key, "expected a number, got '" + node.Scalar() + "'");
    if (!std::isfinite(v)) fail(node, key, "must be a finite number");
    return v;
  }

  int integer(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, key, "expected an integer");
    long long v = 0;
    if (!YAML::convert<long long>::decode(node, v))
      fail(node, key, "expected an integer, got '" + node.Scalar() + "'");
    if (v < -1000000000LL || v > 1000000000LL)
      fail(node, key, "must be a whole number between -1e9 and 1e9");
    return static_cast<int>(v);
  }

  bool boolean(const YAML::Node& node, const std::string& key) const {
    bool v = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, v))
      fail(node, key, "expected true or false");
    return v;
  }

  std::string string(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, key, "expected a string");
    return node.Scalar();
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& key, size_t count,
                              const char* what) const {
    if (!node.IsSequence() || node.size() != count)
      fail(node, key, std::string("expected ") + what);
    std::vector<double> out;
    for (size_t i = 0; i < count; ++i)
      out.push_back(number(node[i], key + "[" + std::to_string(i) + "]"));
    return out;
  }

  Vec2 point(const YAML::Node& node, const std::string& key) const {
    const auto v = numbers(node, key, 2, "a point [x, y]");
    return {v[0], v[1]};
  }

  Pose pose(const YAML::Node& node, const std::string& key) const {
    const auto v = numbers(node, key, 3, "a pose [x, y, heading_deg]");
    return {v[0], v[1], wrap_angle(deg_to_rad(v[2]))};
  }

  /// Reads the keys of a configuration struct through its visit_fields().
  template <class Params>
  void fields(const YAML::Node& node, const std::string& path, Params& params,
              std::set<std::string> extra = {}) {
    std::set<std::string> allowed = std::move(extra);
    visit_fields(params, [&](const char* key, auto&&, const char*) { allowed.insert(key); });
    check_map(node, path, allowed);
    visit_fields(params, [&](const char* key, auto&& value, const char*) {
      const YAML::Node child = node[key];
      if (!child) return;
      assign(child, path + "." + key, value);
    });
  }

 private:
  void assign(const YAML::Node& n, const std::string& key, double& v) { v = number(n, key); }
  void assign(const YAML::Node& n, const std::string& key, int& v) { v = integer(n, key); }
  void assign(const YAML::Node& n, const std::string& key, bool& v) { v = boolean(n, key); }
  void assign(const YAML::Node& n, const std::string& key, std::string& v) { v = string(n, key); }
  void assign(const YAML::Node& n, const std::string& key, Degrees d) {
    d.radians = deg_to_rad(number(n, key));
  }
  template <class E, class = std::enable_if_t<std::is_enum_v<E>>>
  void assign(const YAML::Node& n, const std::string& key, E& v) {
    const std::string name = string(n, key);
    if (!parse_enum(name, v))
      fail(n, key, "unknown value '" + name + "' (expected " + enum_choices<E>() + ")");
  }

  std::string file_;
  std::map<std::string, YAML::Mark> marks_;
};

}  // namespace fleetbed::detail
