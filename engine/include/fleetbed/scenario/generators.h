#pragma once
/// \file generators.h
/// Seeded scenario generators (`antipodal`, `intersection`, `random`, `terminal`) for
/// batches and collision-rate tests. Every start they place can be left, and every goal
/// reached, driving forward (departure.h). The same request gives the same scenario on every
/// platform: random numbers come from std::mt19937_64 (whose output the C++ standard
/// fixes) through the mappings of SeededRandom, never through std::*_distribution, and
/// every generated coordinate is rounded to a millimetre and every heading to 0.01 deg.

#include "fleetbed/scenario/scenario.h"

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace fleetbed {

/// Portable random numbers: std::mt19937_64 raw draws mapped to numbers by this class's
/// own code, so a seed gives the same numbers with every standard library.
class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : engine_(seed) {}

  /// A raw 64-bit draw.
  std::uint64_t next() { return engine_(); }
  /// Uniform in [0, 1): the top 53 bits of one draw, times 2^-53.
  double uniform01();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  /// Uniform integer in [0, n) without modulo bias (rejection sampling); n >= 1.
  std::uint64_t below(std::uint64_t n);
  /// True with probability p.
  bool chance(double p) { return uniform01() < p; }

 private:
  std::mt19937_64 engine_;
};

/// A request for one generated scenario.
struct GeneratorRequest {
  std::string kind;        ///< antipodal, intersection, random or terminal
  std::uint64_t seed = 0;  ///< the same seed gives the same scenario
  int vehicles = -1;       ///< number of vehicles; negative: the generator's default
  /// Generator parameters as `key`, `value` text, applied in order (see generator_keys()).
  std::vector<std::pair<std::string, std::string>> settings;
};

/// The outcome: a valid scenario or an error message (unknown kind or key, bad value,
/// or no valid placement found), never both.
struct GeneratorResult {
  std::optional<Scenario> scenario;
  std::string error;
  bool ok() const { return scenario.has_value(); }
};

/// One documented generator parameter.
struct GeneratorKey {
  std::string key;
  std::string default_value;  ///< as text
  std::string doc;            ///< unit and meaning
};

/// Generates the scenario of `request`. Deterministic and thread-safe (no shared state).
/// The result passed validate_scenario(); its planner, tracker, sim and render sections
/// hold their defaults.
GeneratorResult generate_scenario(const GeneratorRequest& request);

/// The comment lines (each "# ...\n") that `fleetbed generate` writes above the scenario
/// of `request`: the command that made it and what its starts and goals guarantee (every
/// start can be left and every goal reached forward on an arc of R_min or straight over
/// departure_distance(), departure.h). YAML comments are not read back: a run's resolved
/// scenario.yaml does not repeat them.
std::string generator_file_comment(const GeneratorRequest& request, const Scenario& scenario);

/// The generator kinds, in a stable order.
std::vector<std::string> generator_names();

/// The parameters of generator `kind` with their defaults and meaning (empty for an
/// unknown kind): `model` (a named vehicle model, default agv), which every generator
/// accepts, then the generator's own keys, as its parameter struct's visit_fields()
/// lists them (fields.h). A setting's text is read by set_field_from_text(): numbers,
/// whole numbers, and true/false (or 1/0) for a switch such as antipodal's `walls`.
std::vector<GeneratorKey> generator_keys(const std::string& kind);

/// A one-line description of generator `kind` (empty for an unknown kind).
std::string generator_description(const std::string& kind);

/// The default number of vehicles of generator `kind` (0 for an unknown kind).
int generator_default_vehicles(const std::string& kind);

/// Parses "KIND[:key=value,key=value...]" into `request` (kind and settings; seed and
/// vehicles untouched; a `vehicles=N` setting sets `vehicles`). Returns an error message,
/// or nullopt on success. Keys and values are checked by generate_scenario().
std::optional<std::string> parse_generator_spec(const std::string& spec, GeneratorRequest& request);

}  // namespace fleetbed
