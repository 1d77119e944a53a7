// Tests of the scenario generators (engine/src/scenario/generators*.cpp): portable random
// numbers, deterministic and valid scenarios for many seeds, key handling through each
// generator's visit_fields() table.
#include "fleetbed/scenario/generators.h"
#include "fleetbed/scenario/departure.h"
#include "fleetbed/scenario/scenario_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

namespace fleetbed {
namespace {

GeneratorRequest request(const std::string& kind, std::uint64_t seed, int vehicles = -1) {
  GeneratorRequest r;
  r.kind = kind;
  r.seed = seed;
  r.vehicles = vehicles;
  return r;
}

TEST(SeededRandom, RawDrawsAreTheStandardMersenneTwister) {
  // [rand.predef]: the 10000th draw of a default-seeded mt19937_64 is 9981545732273789042.
  SeededRandom rng(5489u);
  std::uint64_t draw = 0;
  for (int i = 0; i < 10000; ++i) draw = rng.next();
  EXPECT_EQ(draw, 9981545732273789042ull);
}

TEST(SeededRandom, UniformIsTheTop53BitsOfADraw) {
  SeededRandom a(42), b(42);
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t raw = a.next();
    const double u = b.uniform01();
    EXPECT_EQ(u, static_cast<double>(raw >> 11) / 9007199254740992.0);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

TEST(SeededRandom, BelowStaysInRangeAndCoversIt) {
  SeededRandom rng(7);
  std::vector<int> counts(6, 0);
  for (int i = 0; i < 6000; ++i) {
    const auto k = rng.below(6);
    ASSERT_LT(k, 6u);
    ++counts[k];
  }
  for (int c : counts) EXPECT_NEAR(c, 1000, 150);
  EXPECT_EQ(rng.below(1), 0u);
}

TEST(Generators, EveryKindIsDeterministicAndValidForManySeeds) {
  for (const std::string& kind : generator_names()) {
    std::set<std::string> distinct;
    for (std::uint64_t seed = 0; seed < 60; ++seed) {
      const int vehicles = 2 + static_cast<int>(seed % 5);  // 2..6
      const GeneratorResult a = generate_scenario(request(kind, seed, vehicles));
      ASSERT_TRUE(a.ok()) << kind << " seed " << seed << ": " << a.error;
      const GeneratorResult b = generate_scenario(request(kind, seed, vehicles));
      ASSERT_TRUE(b.ok());
      const std::string yaml = scenario_to_yaml(*a.scenario);
      EXPECT_EQ(yaml, scenario_to_yaml(*b.scenario)) << kind << " seed " << seed;
      EXPECT_EQ(static_cast<int>(a.scenario->vehicles.size()), vehicles);
      EXPECT_FALSE(validate_scenario(*a.scenario)) << kind << " seed " << seed;
      for (const VehicleSpec& v : a.scenario->vehicles) EXPECT_EQ(v.model.name, "agv");
      // The written file loads back as the same scenario.
      const ScenarioLoad load = load_scenario_text(yaml, kind);
      ASSERT_TRUE(load.ok()) << kind << " seed " << seed << ": " << load.error->to_string();
      EXPECT_EQ(scenario_to_yaml(*load.scenario), yaml) << kind << " seed " << seed;
      distinct.insert(yaml);
    }
    EXPECT_EQ(distinct.size(), 60u) << kind << ": different seeds should give different scenarios";
  }
}

/// An independent recount of departure_clear() for one end: some turn along which the
/// exact footprint, sampled every 9 mm of rear-axle travel, stays inside the walls and off every
/// obstacle and every polygon of `others`.
bool some_arc_clear(const Scenario& s, const VehicleSpec& v, TripEnd end,
                    const std::vector<std::vector<Vec2>>& others) {
  const Pose& pose = end == TripEnd::start ? v.start : v.goal;
  for (ArcTurn turn : kArcTurns) {
    bool clear = true;
    for (const Pose& p : arc_poses(v.model, pose, end, turn, departure_distance(v.model), 200)) {
      const auto body = vehicle_footprint(v.model, p);
      for (const Vec2& corner : body)
        clear = clear && (!s.world.bounds || s.world.bounds->contains(corner));
      for (const Obstacle& o : s.world.obstacles)
        clear = clear && polygon_obstacle_distance(body, o) > 0.0;
      for (const auto& other : others) clear = clear && convex_polygon_distance(body, other) > 0.0;
      if (!clear) break;
    }
    if (clear) return true;
  }
  return false;
}

// The trap is gone: over many seeds of every generator, every start can be left
// and every goal reached forward over a quarter turn at full lock or straight, past the
// obstacles, the walls and the other vehicles' starts (goals).
TEST(Generators, EveryStartCanBeLeftAndEveryGoalReachedForward) {
  for (const std::string& kind : generator_names()) {
    for (std::uint64_t seed = 100; seed < 160; ++seed) {
      const int vehicles = 1 + static_cast<int>(seed % 8);  // 1..8
      const GeneratorResult g = generate_scenario(request(kind, seed, vehicles));
      ASSERT_TRUE(g.ok()) << kind << " seed " << seed << ": " << g.error;
      const Scenario& s = *g.scenario;
      EXPECT_FALSE(unleaveable_end(s)) << kind << " seed " << seed << ": " << *unleaveable_end(s);
      for (TripEnd end : {TripEnd::start, TripEnd::goal})
        for (std::size_t i = 0; i < s.vehicles.size(); ++i) {
          std::vector<std::vector<Vec2>> others;
          for (std::size_t j = 0; j < s.vehicles.size(); ++j)
            if (j != i) {
              const VehicleSpec& o = s.vehicles[j];
              others.push_back(
                  vehicle_footprint(o.model, end == TripEnd::start ? o.start : o.goal));
            }
          EXPECT_TRUE(some_arc_clear(s, s.vehicles[i], end, others))
              << kind << " seed " << seed << " " << s.vehicles[i].name
              << (end == TripEnd::start ? " start" : " goal");
        }
    }
  }
}

TEST(Generators, TheFileSaysHowItWasMadeAndWhatItsEndsAllow) {
  GeneratorRequest r = request("random", 7, 3);
  r.settings = {{"obstacles", "8"}};
  const GeneratorResult g = generate_scenario(r);
  ASSERT_TRUE(g.ok()) << g.error;
  const std::string comment = generator_file_comment(r, *g.scenario);
  EXPECT_EQ(comment.rfind("# generated by `fleetbed generate random --seed 7 --vehicles 3 --set "
                          "obstacles=8`\n",
                          0),
            0u)
      << comment;
  EXPECT_NE(comment.find("every start can be left and every goal reached driving forward, over "
                         "1.795 m"),
            std::string::npos)
      << comment;
  std::size_t line_start = 0;
  while (line_start < comment.size()) {
    EXPECT_EQ(comment[line_start], '#') << comment;
    const std::size_t end = comment.find('\n', line_start);
    ASSERT_NE(end, std::string::npos);
    EXPECT_LE(end - line_start, 100u) << comment;
    line_start = end + 1;
  }
  // The comment costs nothing on reading: the file loads as the scenario alone does.
  const std::string yaml = scenario_to_yaml(*g.scenario);
  const ScenarioLoad load = load_scenario_text(comment + yaml, "generated.yaml");
  ASSERT_TRUE(load.ok()) << load.error->to_string();
  EXPECT_EQ(scenario_to_yaml(*load.scenario), yaml);
}

TEST(Generators, DefaultVehicleCountsAndLargerFleets) {
  for (const std::string& kind : generator_names()) {
    const GeneratorResult r = generate_scenario(request(kind, 1));
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(static_cast<int>(r.scenario->vehicles.size()), generator_default_vehicles(kind));
    const GeneratorResult big = generate_scenario(request(kind, 3, 8));
    ASSERT_TRUE(big.ok()) << kind << ": " << big.error;
    EXPECT_EQ(big.scenario->vehicles.size(), 8u);
  }
}

TEST(Generators, AntipodalGoalsAreOppositeTheStarts) {
  const GeneratorResult r = generate_scenario(request("antipodal", 11, 6));
  ASSERT_TRUE(r.ok());
  for (const VehicleSpec& v : r.scenario->vehicles) {
    EXPECT_DOUBLE_EQ(v.goal.x, -v.start.x);
    EXPECT_DOUBLE_EQ(v.goal.y, -v.start.y);
    EXPECT_GT(v.start.position().norm(), 5.0);
  }
}

TEST(Generators, IntersectionUsesEveryApproach) {
  const GeneratorResult r = generate_scenario(request("intersection", 5, 8));
  ASSERT_TRUE(r.ok());
  std::set<long> headings;
  for (const VehicleSpec& v : r.scenario->vehicles)
    headings.insert(std::lround(rad_to_deg(v.start.heading)));
  EXPECT_EQ(headings.size(), 4u);
  EXPECT_EQ(r.scenario->world.obstacles.size(), 4u);
}

TEST(Generators, TerminalDrivesBetweenQuayAndStacks) {
  const GeneratorResult r = generate_scenario(request("terminal", 9, 6));
  ASSERT_TRUE(r.ok());
  const double apron = 6.0;
  for (const VehicleSpec& v : r.scenario->vehicles) {
    const bool start_at_quay = v.start.y < apron, goal_at_quay = v.goal.y < apron;
    EXPECT_NE(start_at_quay, goal_at_quay) << v.name;
  }
}

TEST(Generators, SettingsChangeTheScenario) {
  GeneratorRequest r = request("antipodal", 2, 4);
  r.settings = {{"radius", "10"}, {"radius_jitter", "0"}, {"angle_jitter_deg", "0"}};
  const GeneratorResult g = generate_scenario(r);
  ASSERT_TRUE(g.ok()) << g.error;
  for (const VehicleSpec& v : g.scenario->vehicles)
    EXPECT_NEAR(v.start.position().norm(), 10.0, 1e-3);
  r.settings = {{"model", "straddle_carrier"}, {"radius", "20"}};
  const GeneratorResult big = generate_scenario(r);
  ASSERT_TRUE(big.ok()) << big.error;
  EXPECT_EQ(big.scenario->vehicles[0].model.name, "straddle_carrier");
}

TEST(Generators, BadRequestsAreClearErrors) {
  GeneratorRequest r = request("antipodal", 1);
  r.settings = {{"radius_m", "3"}};
  GeneratorResult g = generate_scenario(r);
  ASSERT_FALSE(g.ok());
  EXPECT_NE(g.error.find("unknown key 'radius_m'"), std::string::npos) << g.error;
  EXPECT_NE(g.error.find("radius"), std::string::npos);
  r.settings = {{"radius", "abc"}};
  EXPECT_FALSE(generate_scenario(r).ok());
  r.settings = {{"model", "bicycle"}};
  EXPECT_FALSE(generate_scenario(r).ok());
  EXPECT_FALSE(generate_scenario(request("spiral", 1)).ok());
  r = request("terminal", 1, 500);
  g = generate_scenario(r);
  ASSERT_FALSE(g.ok());
  EXPECT_NE(g.error.find("positions"), std::string::npos) << g.error;
}

TEST(Generators, SpecParsing) {
  GeneratorRequest r;
  ASSERT_FALSE(parse_generator_spec("random:obstacles=3,width=40,vehicles=6", r));
  EXPECT_EQ(r.kind, "random");
  EXPECT_EQ(r.vehicles, 6);
  ASSERT_EQ(r.settings.size(), 2u);
  EXPECT_EQ(r.settings[1].first, "width");
  EXPECT_EQ(r.settings[1].second, "40");
  EXPECT_FALSE(parse_generator_spec("antipodal", r));
  EXPECT_TRUE(r.settings.empty());
  EXPECT_TRUE(parse_generator_spec("random:width", r));
  EXPECT_TRUE(parse_generator_spec(":width=3", r));
  EXPECT_TRUE(parse_generator_spec("random:vehicles=0", r));
}

TEST(Generators, EveryKeyIsDocumented) {
  EXPECT_EQ(generator_names(),
            (std::vector<std::string>{"antipodal", "intersection", "random", "terminal"}));
  for (const std::string& kind : generator_names()) {
    EXPECT_FALSE(generator_description(kind).empty()) << kind;
    const auto keys = generator_keys(kind);
    ASSERT_GE(keys.size(), 2u);
    EXPECT_EQ(keys[0].key, "model");
    std::set<std::string> names;
    for (const GeneratorKey& k : keys) {
      EXPECT_FALSE(k.doc.empty()) << kind << "." << k.key;
      EXPECT_FALSE(k.default_value.empty()) << kind << "." << k.key;
      EXPECT_TRUE(names.insert(k.key).second) << kind << "." << k.key << " twice";
    }
  }
  EXPECT_TRUE(generator_keys("spiral").empty());
  EXPECT_TRUE(generator_description("spiral").empty());
}

// Every key the table lists is accepted with its own default, and gives the default scenario.
TEST(Generators, EveryKeyTakesItsDefault) {
  for (const std::string& kind : generator_names()) {
    GeneratorRequest r = request(kind, 4);
    for (const GeneratorKey& k : generator_keys(kind))
      r.settings.emplace_back(k.key, k.default_value);
    const GeneratorResult with_defaults = generate_scenario(r);
    ASSERT_TRUE(with_defaults.ok()) << kind << ": " << with_defaults.error;
    const GeneratorResult plain = generate_scenario(request(kind, 4));
    ASSERT_TRUE(plain.ok());
    EXPECT_EQ(scenario_to_yaml(*with_defaults.scenario), scenario_to_yaml(*plain.scenario)) << kind;
  }
}

TEST(Generators, WallsIsASwitch) {
  const auto keys = generator_keys("antipodal");
  const auto walls = std::find_if(keys.begin(), keys.end(),
                                  [](const GeneratorKey& k) { return k.key == "walls"; });
  ASSERT_NE(walls, keys.end());
  EXPECT_EQ(walls->default_value, "true");
  GeneratorRequest r = request("antipodal", 3);
  EXPECT_TRUE(generate_scenario(r).scenario->world.bounds.has_value());
  for (const char* off : {"false", "0"}) {
    r.settings = {{"walls", off}};
    const GeneratorResult g = generate_scenario(r);
    ASSERT_TRUE(g.ok()) << off << ": " << g.error;
    EXPECT_FALSE(g.scenario->world.bounds.has_value()) << off;
  }
  for (const char* on : {"true", "1"}) {
    r.settings = {{"walls", on}};
    const GeneratorResult g = generate_scenario(r);
    ASSERT_TRUE(g.ok()) << on << ": " << g.error;
    EXPECT_TRUE(g.scenario->world.bounds.has_value()) << on;
  }
  r.settings = {{"walls", "2"}};
  const GeneratorResult bad = generate_scenario(r);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error.find("walls: '2' is not true or false"), std::string::npos) << bad.error;
}

TEST(Generators, WholeNumberKeysAndRanges) {
  GeneratorRequest r = request("terminal", 5, 3);
  r.settings = {{"rows", "2.0"}, {"columns", "4"}};
  const GeneratorResult g = generate_scenario(r);
  ASSERT_TRUE(g.ok()) << g.error;
  EXPECT_EQ(g.scenario->world.obstacles.size(), 8u) << "2 rows of 4 stacks";
  r = request("random", 5);
  r.settings = {{"obstacles", "2.5"}};
  EXPECT_EQ(generate_scenario(r).error, "generator random: obstacles: must be a whole number");
  r.settings = {{"obstacles", "1001"}};
  EXPECT_EQ(generate_scenario(r).error, "generator random: obstacles: must be between 0 and 1000");
  r = request("antipodal", 5);
  r.settings = {{"spacing", "0.4"}};
  EXPECT_EQ(generate_scenario(r).error,
            "generator antipodal: spacing: must be between 0.5 and 100");
  r.settings = {{"radius", "inf"}};
  EXPECT_EQ(generate_scenario(r).error,
            "generator antipodal: radius: 'inf' is not a finite number");
}

}  // namespace
}  // namespace fleetbed
