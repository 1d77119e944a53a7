// Tests of engine/src/scenario/generators.cpp: portable random numbers, deterministic and valid
// scenarios for many seeds, key handling.
#include "fleetbed/scenario/generators.h"
#include "fleetbed/scenario/scenario_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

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
  for (const VehicleSpec& v : r.scenario->vehicles) headings.insert(std::lround(rad_to_deg(v.start.heading)));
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
  for (const VehicleSpec& v : g.scenario->vehicles) EXPECT_NEAR(v.start.position().norm(), 10.0, 1e-3);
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
  for (const std::string& kind : generator_names()) {
    const auto keys = generator_keys(kind);
    ASSERT_GE(keys.size(), 2u);
    EXPECT_EQ(keys[0].key, "model");
    for (const GeneratorKey& k : keys) EXPECT_FALSE(k.doc.empty()) << kind << "." << k.key;
  }
  EXPECT_TRUE(generator_keys("spiral").empty());
}

}  // namespace
}  // namespace fleetbed
