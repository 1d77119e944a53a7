#pragma once
// Private: the list of scenario generators behind generators.h, and what the generator
// files (generators_antipodal.cpp, ...) share: a request's settings applied through a
// parameter struct's visit_fields() (fields.h, the table behind every other key), range
// checks, and the placement helpers (rounding, validity).

#include "fleetbed/core/fields.h"
#include "fleetbed/scenario/departure.h"
#include "fleetbed/scenario/generators.h"

#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace fleetbed::detail {

/// One generator as the registry lists it.
struct GeneratorEntry {
  const char* name;
  int default_vehicles;     ///< vehicles when the request gives none
  const char* description;  ///< one line, for `fleetbed generate --help`
  /// The parameter table with its defaults, in visit_fields() order (without `model`).
  std::function<std::vector<GeneratorKey>()> keys;
  /// Builds the scenario of `request` with `count` vehicles (1..1000).
  std::function<GeneratorResult(const GeneratorRequest& request, int count)> make;
};

/// Every generator, in a stable order: antipodal, intersection, random, terminal.
const std::vector<GeneratorEntry>& generator_registry();

/// The entries, each defined in its own file (generators_KIND.cpp).
GeneratorEntry antipodal_generator();
GeneratorEntry intersection_generator();
GeneratorEntry random_generator();
GeneratorEntry terminal_generator();

/// A number as "%g" writes it (defaults in the key table, limits in messages).
std::string format_number(double v);

/// The first of a parameter struct's values outside its closed range, as
/// "key: must be between lo and hi"; `error` stays empty while every value is in range.
struct RangeCheck {
  std::optional<std::string> error;
  RangeCheck& between(const char* key, double value, double lo, double hi);
};

/// The keys of a parameter struct, with the defaults of a default-constructed one.
template <class Params>
std::vector<GeneratorKey> describe_keys() {
  Params defaults;
  std::vector<GeneratorKey> keys;
  visit_fields(defaults, [&](const char* key, auto& value, const char* doc) {
    using T = std::decay_t<decltype(value)>;
    std::string text;
    if constexpr (std::is_same_v<T, bool>)
      text = value ? "true" : "false";
    else
      text = format_number(static_cast<double>(value));
    keys.push_back({key, text, doc});
  });
  return keys;
}

/// Applies the request's settings in order: `model` (a named vehicle model) into `model`,
/// every other key through visit_fields(params) and set_field_from_text(), each value
/// checked against out_of_range(params). Returns "generator KIND: ..." on the first
/// unknown key or bad value, or nullopt.
template <class Params>
std::optional<std::string> apply_settings(const std::string& kind, const GeneratorRequest& request,
                                          std::string& model, Params& params) {
  const std::string prefix = "generator " + kind + ": ";
  for (const auto& [key, text] : request.settings) {
    if (key == "model") {
      if (!named_vehicle_model(text)) return prefix + "unknown vehicle model '" + text + "'";
      model = text;
      continue;
    }
    bool found = false;
    std::optional<std::string> problem;
    visit_fields(params, [&](const char* k, auto& value, const char*) {
      if (found || key != k) return;
      found = true;
      problem = set_field_from_text(value, text);
    });
    if (!found) {
      std::string known = "model";
      visit_fields(params,
                   [&](const char* k, auto&, const char*) { known += std::string(", ") + k; });
      return prefix + "unknown key '" + key + "' (known: " + known + ")";
    }
    if (problem) return prefix + key + ": " + *problem;
    if (auto range = out_of_range(params)) return prefix + *range;
  }
  return std::nullopt;
}

/// Tries a generator makes to place its vehicles (each a fresh draw) before giving up.
constexpr int kPlacementAttempts = 200;

/// Rounds a length to the millimetre, so the YAML text is short and exact.
double round_mm(double metres);

/// Rounds a heading to 0.01 degree, in [-180, 180) as wrap_angle() and the loader keep
/// it, and returns it in radians.
double round_heading(double radians);

/// A pose rounded by round_mm() and round_heading().
Pose rounded_pose(double x, double y, double heading);

/// A fresh scenario named KIND-nCOUNT-sSEED with `count` vehicles of the named model,
/// called agv1, agv2, ...
Scenario empty_scenario(const std::string& kind, const GeneratorRequest& request, int count,
                        const std::string& model_name);

/// The starts and goals a generator has placed so far, kept leaveable as it adds more: a
/// start can be left, and a goal reached, forward past the other vehicles' starts (goals)
/// placed before and after it, the rule of unleaveable_end() checked one vehicle at a
/// time. Every vehicle has the same model. Holds a reference to `world`, whose contents
/// may change between clear() calls.
class LeaveableEnds {
 public:
  LeaveableEnds(const World& world, const VehicleModel& model)
      : world_(world), model_(model), distance_(departure_distance(model)) {}

  /// True if `pose` can be `end` of a new vehicle by itself: it can be left (reached)
  /// clear of the world's obstacles and walls, whatever else is placed.
  bool clear_of_world(const Pose& pose, TripEnd end) const;
  /// Adds vehicle `vehicle`'s start and goal if each can be left (reached) past the
  /// other vehicles' ends of its kind, every placed end keeps a clear turn with them
  /// there, and the bodies at the goals grown by `goal_gap / 2` stay apart (as
  /// placement_valid() asks); otherwise adds nothing and returns false.
  bool add_vehicle(int vehicle, const Pose& start, const Pose& goal, double goal_gap);
  /// Forgets every placed end (a new layout).
  void clear() { ends_.clear(); }

 private:
  struct PlacedEnd {
    int vehicle;
    TripEnd end;
    Pose pose;
    std::vector<Vec2> footprint;
    unsigned turns;  ///< bit k: kArcTurns[k] is still clear
  };
  bool add(int vehicle, TripEnd end, const Pose& pose);

  const World& world_;
  VehicleModel model_;
  double distance_;
  std::vector<PlacedEnd> ends_;
};

/// Validity of a finished placement: validate_scenario(), the vehicles' bodies at their
/// goals grown by `goal_gap / 2` do not touch, and every start can be left and every goal
/// reached forward (unleaveable_end(), departure.h).
bool placement_valid(const Scenario& scenario, double goal_gap);

}  // namespace fleetbed::detail
