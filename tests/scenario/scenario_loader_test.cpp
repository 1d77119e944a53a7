// Scenario loader: valid files load with the right values; every malformed file is
// rejected with a message that names the file, the line and the key.
#include "fleetbed/scenario/scenario_loader.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <ostream>
#include <string>

namespace fleetbed {
namespace {

// The example of DESIGN.md, except agv1's goal: at [0, 5] its body would overlap the box.
constexpr const char* kValid = R"(name: two-agvs
world:
  bounds: [-12, -12, 12, 12]
  obstacles:
    - {circle: {center: [1, 1], radius: 1.5}}
    - {box: {center: [0, 6], size: [2, 1], angle_deg: 30}}
    - {polygon: {points: [[3, 3], [5, 3], [4, 5]]}}
vehicles:
  - name: agv1
    start: [0, -5, 90]
    goal:  [0, 3.5, 90]
    model: agv
  - name: agv2
    start: [-5, 0, 0]
    goal:  [5, 0, 0]
    model: {length: 1.2, width: 0.7, wheelbase: 0.8, max_steer_deg: 35, max_speed: 1.5}
planner: {preset: default}
tracker: {lookahead: 1.0}
sim: {dt: 0.01, duration: 60}
)";

TEST(ScenarioLoader, LoadsTheDesignExample) {
  const ScenarioLoad load = load_scenario_text(kValid, "example.yaml");
  ASSERT_TRUE(load.ok()) << load.error->to_string();
  const Scenario& s = *load.scenario;
  EXPECT_EQ(s.name, "two-agvs");
  ASSERT_TRUE(s.world.bounds.has_value());
  EXPECT_DOUBLE_EQ(s.world.bounds->max.x(), 12.0);
  ASSERT_EQ(s.world.obstacles.size(), 3u);
  EXPECT_EQ(s.world.obstacles[0].kind, ShapeKind::circle);
  EXPECT_DOUBLE_EQ(s.world.obstacles[0].radius, 1.5);
  EXPECT_EQ(s.world.obstacles[1].kind, ShapeKind::box);
  EXPECT_NEAR(s.world.obstacles[1].angle, kPi / 6.0, 1e-15);
  EXPECT_EQ(s.world.obstacles[2].vertices.size(), 3u);
  ASSERT_EQ(s.vehicles.size(), 2u);
  EXPECT_EQ(s.vehicles[0].name, "agv1");
  EXPECT_NEAR(s.vehicles[0].start.heading, kPi / 2.0, 1e-15);
  EXPECT_EQ(s.vehicles[1].model.name, "custom");
  EXPECT_NEAR(s.vehicles[1].model.max_steer, deg_to_rad(35.0), 1e-15);
  EXPECT_DOUBLE_EQ(s.tracker.lookahead, 1.0);
  EXPECT_DOUBLE_EQ(s.sim.duration, 60.0);
  EXPECT_EQ(s.planner.preset, "default");
  EXPECT_EQ(s.planner.algorithm, PlannerChoice::search);  // the default preset's planner
}

TEST(ScenarioLoader, PresetThenKeysOverride) {
  const ScenarioLoad load = load_scenario_text(R"(vehicles:
  - {name: a, start: [0, 0, 0], goal: [5, 0, 0], model: point}
planner: {preset: thesis2015, eta: 50, interference: unit}
)");
  ASSERT_TRUE(load.ok()) << load.error->to_string();
  EXPECT_EQ(load.scenario->planner.preset, "thesis2015");
  EXPECT_EQ(load.scenario->planner.waypoints, 20);                    // from the preset
  EXPECT_EQ(load.scenario->planner.algorithm, PlannerChoice::chomp);  // the thesis' planner
  EXPECT_DOUBLE_EQ(load.scenario->planner.eta, 50.0);                 // overridden
  EXPECT_EQ(load.scenario->planner.interference, InterferenceMethod::unit);
}

TEST(ScenarioLoader, PolygonGivenClockwiseIsStoredCounterClockwise) {
  const ScenarioLoad load = load_scenario_text(R"(world:
  obstacles:
    - {polygon: {points: [[0, 0], [0, 2], [2, 2], [2, 0]]}}
vehicles:
  - {name: a, start: [5, 5, 0], goal: [8, 5, 0]}
)");
  ASSERT_TRUE(load.ok()) << load.error->to_string();
  EXPECT_GT(polygon_signed_area2(load.scenario->world.obstacles[0].vertices), 0.0);
}

TEST(ScenarioLoader, ShippedScenariosLoad) {
  for (const char* name : {"thesis-case-1", "thesis-case-2", "thesis-case-3", "thesis-case-4",
                           "thesis-case-5", "thesis-case-6", "port-terminal"}) {
    const std::string path = std::string(FLEETBED_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
    const ScenarioLoad load = load_scenario_file(path);
    EXPECT_TRUE(load.ok()) << (load.error ? load.error->to_string() : "");
  }
}

// Box2D counts contact within the sum of the two skins: 1 cm between a car and a circle, 2 cm
// between a car and a box or the walls. A car 1.5 cm from a circle and 2.5 cm from a box and
// the bounds stands clear of them all (the cases that touch are in kMalformed).
TEST(ScenarioLoader, ACarMayStandJustOutsideBox2DsContactDistance) {
  const ScenarioLoad load = load_scenario_text(
      "world:\n  bounds: [-5, -5, 5, 5]\n  obstacles:\n"
      "    - {circle: {center: [1.115, 0], radius: 0.5}}\n"
      "    - {box: {center: [0, 0.875], size: [1, 1]}}\n"
      "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [4.375, -3, 0]}\n",
      "clear.yaml");
  EXPECT_TRUE(load.ok()) << load.error->to_string();
}

TEST(ScenarioLoader, MissingFileIsAnError) {
  const ScenarioLoad load = load_scenario_file("/nonexistent/none.yaml");
  ASSERT_FALSE(load.ok());
  EXPECT_EQ(load.error->file, "/nonexistent/none.yaml");
  EXPECT_NE(load.error->message.find("cannot open"), std::string::npos);
}

/// A malformed scenario and where its error must point.
struct Malformed {
  const char* label;
  const char* yaml;
  int line;
  const char* key;           ///< the error's key must equal this
  const char* message_part;  ///< and its message must contain this
};

// Line numbers below are 1-based, counted in each string.
const Malformed kMalformed[] = {
    {"unknown top-level key",
     "name: x\ncolour: red\nvehicles:\n  - {start: [0,0,0], goal: [1,0,0]}\n", 2, "colour",
     "unknown key"},
    {"unknown vehicle key",
     "vehicles:\n  - name: a\n    start: [0, 0, 0]\n    goal: [3, 0, 0]\n    speed: 3\n", 5,
     "vehicles[0].speed", "unknown key"},
    {"missing vehicles", "name: x\nworld: {obstacles: []}\n", 1, "vehicles", "missing"},
    {"empty vehicle list", "vehicles: []\n", 1, "vehicles", "non-empty"},
    {"missing goal", "vehicles:\n  - name: a\n    start: [0, 0, 0]\n", 2, "vehicles[0].goal",
     "missing"},
    {"pose with two numbers", "vehicles:\n  - name: a\n    start: [0, 0]\n    goal: [3, 0, 0]\n", 3,
     "vehicles[0].start", "pose"},
    {"pose with a word", "vehicles:\n  - name: a\n    start: [0, zero, 0]\n    goal: [3, 0, 0]\n",
     3, "vehicles[0].start[1]", "number"},
    {"non-finite number", "vehicles:\n  - name: a\n    start: [0, 0, 0]\n    goal: [.inf, 0, 0]\n",
     4, "vehicles[0].goal[0]", "finite"},
    {"unknown model",
     "vehicles:\n  - name: a\n    start: [0, 0, 0]\n    goal: [3, 0, 0]\n    model: truck\n", 5,
     "vehicles[0].model", "unknown vehicle model"},
    {"negative model size",
     "vehicles:\n  - name: a\n    start: [0, 0, 0]\n    goal: [3, 0, 0]\n    model:\n      length: "
     "-1.2\n",
     6, "vehicles[0].model.length", "greater than 0"},
    {"unknown inline model key",
     "vehicles:\n  - name: a\n    start: [0, 0, 0]\n    goal: [3, 0, 0]\n    model: {length: 1, "
     "colour: red}\n",
     5, "vehicles[0].model.colour", "unknown key"},
    {"negative circle radius",
     "world:\n  obstacles:\n    - {circle: {center: [1, 1], radius: -1.5}}\nvehicles:\n  - {name: "
     "a, start: [5,5,0], goal: [8,5,0]}\n",
     3, "world.obstacles[0].circle.radius", "greater than 0"},
    {"unknown obstacle shape",
     "world:\n  obstacles:\n    - {triangle: {center: [1, 1]}}\nvehicles:\n  - {name: a, start: "
     "[5,5,0], goal: [8,5,0]}\n",
     3, "world.obstacles[0].triangle", "unknown key"},
    {"box with zero width",
     "world:\n  obstacles:\n    - {box: {center: [1, 1], size: [2, 0]}}\nvehicles:\n  - {name: a, "
     "start: [5,5,0], goal: [8,5,0]}\n",
     3, "world.obstacles[0].box.size", "greater than 0"},
    {"concave polygon",
     "world:\n  obstacles:\n    - polygon:\n        points: [[0,0], [4,0], [1,1], "
     "[0,4]]\nvehicles:\n  - {name: a, start: [5,5,0], goal: [8,5,0]}\n",
     4, "world.obstacles[0].polygon.points", "convex"},
    {"bounds reversed",
     "world:\n  bounds: [10, -10, -10, 10]\nvehicles:\n  - {name: a, start: [0,0,0], goal: "
     "[1,0,0]}\n",
     2, "world.bounds", "xmin < xmax"},
    {"start inside an obstacle",
     "world:\n  obstacles:\n    - {circle: {center: [0, 0], radius: 2}}\nvehicles:\n  - name: a\n  "
     "  start: [0.5, 0, 0]\n    goal: [8, 0, 0]\n",
     6, "vehicles[0].start", "overlaps obstacle 0"},
    {"start touching a box: 1.5 cm apart, within Box2D's 2 cm between two polygons' skins",
     "world:\n  obstacles:\n    - {box: {center: [1.115, 0], size: [1, 1]}}\nvehicles:\n  - "
     "name: a\n    start: [0, 0, 0]\n    goal: [-8, 0, 0]\n",
     6, "vehicles[0].start", "touches obstacle 0"},
    {"goal touching the bounds: 1.5 cm inside",
     "world:\n  bounds: [-5, -5, 5, 5]\nvehicles:\n  - name: a\n    start: [0, 0, 0]\n    goal: "
     "[4.385, 0, 0]\n",
     6, "vehicles[0].goal", "touches the world bounds"},
    {"goal outside the bounds",
     "world:\n  bounds: [-5, -5, 5, 5]\nvehicles:\n  - name: a\n    start: [0, 0, 0]\n    goal: "
     "[9, 0, 0]\n",
     6, "vehicles[0].goal", "outside the world bounds"},
    {"vehicles overlapping at the start",
     "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [9, 0, 0]}\n  - {name: b, start: [0.5, 0.2, "
     "0], goal: [9, 5, 0]}\n",
     3, "vehicles[1].start", "overlaps vehicle 'a'"},
    {"duplicate vehicle name",
     "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [9, 0, 0]}\n  - {name: a, start: [0, 5, 0], "
     "goal: [9, 5, 0]}\n",
     3, "vehicles[1].name", "already named"},
    {"unknown planner key",
     "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [9, 0, 0]}\nplanner:\n  preset: default\n  "
     "etta: 10\n",
     5, "planner.etta", "unknown key"},
    {"unknown preset",
     "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [9, 0, 0]}\nplanner: {preset: fast}\n", 3,
     "planner.preset", "unknown preset"},
    {"external is no algorithm",
     "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [9, 0, 0]}\nplanner:\n  algorithm: "
     "external\n",
     4, "planner.algorithm", "not a planner"},
    {"bad enum value",
     "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [9, 0, 0]}\nplanner:\n  interference: "
     "magnetic\n",
     4, "planner.interference", "unit|obstacle"},
    {"integer expected",
     "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [9, 0, 0]}\nplanner:\n  waypoints: 20.5\n",
     4, "planner.waypoints", "integer"},
    {"zero waypoints",
     "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [9, 0, 0]}\nplanner:\n  waypoints: 0\n", 4,
     "planner.waypoints", "at least 1"},
    {"negative eta",
     "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [9, 0, 0]}\nplanner:\n  eta: -100\n", 4,
     "planner.eta", "greater than 0"},
    {"negative sim step",
     "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [9, 0, 0]}\nsim:\n  dt: -0.01\n", 4,
     "sim.dt", "greater than 0"},
    {"tracker lookahead_max below lookahead",
     "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [9, 0, 0]}\ntracker:\n  lookahead: 3\n  "
     "lookahead_max: 1\n",
     5, "tracker.lookahead_max", "smaller"},
    {"duplicate key",
     "name: a\nname: b\nvehicles:\n  - {name: a, start: [0, 0, 0], goal: [9, 0, 0]}\n", 2, "name",
     "duplicate"},
    {"YAML syntax error",
     "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [9, 0, 0]\nplanner: x\n", 3, "(syntax)", ""},
    {"section not a map",
     "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [9, 0, 0]}\nsim: fast\n", 3, "sim",
     "expected a map"},
    {"render size too small",
     "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [9, 0, 0]}\nrender: {width: 4}\n", 3,
     "render.width", "between"},
    {"check tolerance negative",
     "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [9, 0, 0]}\ncheck: {accel_tolerance: -1}\n",
     3, "check.accel_tolerance", "must not be negative"},
    {"check unknown key",
     "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [9, 0, 0]}\ncheck:\n  headings: 1\n", 4,
     "check.headings", ""},
    {"check heading tolerance above half a turn",
     "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [9, 0, 0]}\ncheck: {heading_tolerance: 4}\n",
     3, "check.heading_tolerance", "at most"},
};

void PrintTo(const Malformed& m, std::ostream* os) { *os << m.label; }

class MalformedScenario : public ::testing::TestWithParam<Malformed> {};

TEST_P(MalformedScenario, NamesFileLineAndKey) {
  const Malformed& m = GetParam();
  const ScenarioLoad load = load_scenario_text(m.yaml, "bad.yaml");
  ASSERT_FALSE(load.ok()) << m.label << ": loaded although malformed";
  const ScenarioError& e = *load.error;
  EXPECT_EQ(e.file, "bad.yaml") << m.label;
  EXPECT_EQ(e.line, m.line) << m.label << ": " << e.to_string();
  EXPECT_GT(e.column, 0) << m.label << ": " << e.to_string();
  EXPECT_EQ(e.key, m.key) << m.label << ": " << e.to_string();
  EXPECT_NE(e.message.find(m.message_part), std::string::npos) << m.label << ": " << e.to_string();
  const std::string text = e.to_string();
  EXPECT_EQ(text.rfind("bad.yaml:" + std::to_string(m.line) + ":", 0), 0u) << text;
}

INSTANTIATE_TEST_SUITE_P(AllCases, MalformedScenario, ::testing::ValuesIn(kMalformed),
                         [](const ::testing::TestParamInfo<Malformed>& info) {
                           std::string name = info.param.label;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(ScenarioOverride, SetsAPlannerKey) {
  ScenarioLoad load = load_scenario_text(kValid);
  ASSERT_TRUE(load.ok());
  Scenario s = *load.scenario;
  EXPECT_FALSE(apply_override(s, "planner.eta=42").has_value());
  EXPECT_DOUBLE_EQ(s.planner.eta, 42.0);
  EXPECT_FALSE(apply_override(s, "planner.interference=unit").has_value());
  EXPECT_EQ(s.planner.interference, InterferenceMethod::unit);
  EXPECT_FALSE(apply_override(s, "sim.duration=12.5").has_value());
  EXPECT_DOUBLE_EQ(s.sim.duration, 12.5);
}

// The checker's tolerances are scenario keys like any other: loaded, overridden, defaulted.
TEST(ScenarioLoader, CheckSectionSetsThePlanCheckersTolerances) {
  const ScenarioLoad load = load_scenario_text(
      "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [9, 0, 0]}\n"
      "check: {position_tolerance: 0.05, heading_tolerance: 0.1, accel_tolerance: 0.5,\n"
      "        sample_spacing: 0.02, coordinate_resolution: 1e-4}\n",
      "check.yaml");
  ASSERT_TRUE(load.ok()) << load.error->to_string();
  const PlanCheckParams& c = load.scenario->check;
  EXPECT_EQ(c.position_tolerance, 0.05);
  EXPECT_EQ(c.heading_tolerance, 0.1);
  EXPECT_EQ(c.accel_tolerance, 0.5);
  EXPECT_EQ(c.sample_spacing, 0.02);
  EXPECT_EQ(c.coordinate_resolution, 1e-4);
  EXPECT_EQ(c.curvature_tolerance, PlanCheckParams{}.curvature_tolerance);  // not given
  Scenario s = *load.scenario;
  EXPECT_FALSE(apply_override(s, "check.speed_tolerance=0.1").has_value());
  EXPECT_EQ(s.check.speed_tolerance, 0.1);
  const auto bad = apply_override(s, "check.sample_spacing=0");
  ASSERT_TRUE(bad.has_value());
  EXPECT_EQ(bad->key, "check.sample_spacing");
  EXPECT_EQ(s.check.sample_spacing, 0.02);
}

TEST(ScenarioOverride, RejectsBadOverridesAndLeavesTheScenarioAlone) {
  ScenarioLoad load = load_scenario_text(kValid);
  ASSERT_TRUE(load.ok());
  Scenario s = *load.scenario;
  auto e1 = apply_override(s, "planner.etta=42");
  ASSERT_TRUE(e1.has_value());
  EXPECT_EQ(e1->key, "planner.etta");
  auto e2 = apply_override(s, "planner.eta=-1");
  ASSERT_TRUE(e2.has_value());
  EXPECT_EQ(e2->key, "planner.eta");
  EXPECT_DOUBLE_EQ(s.planner.eta, 100.0);
  auto e3 = apply_override(s, "eta");
  ASSERT_TRUE(e3.has_value());
  auto e4 = apply_override(s, "world.bounds=[0,0,1,1]");
  ASSERT_TRUE(e4.has_value());
  EXPECT_NE(e4->message.find("unknown key"), std::string::npos);
}

TEST(ScenarioValidate, CatchesCodeBuiltMistakes) {
  ScenarioLoad load = load_scenario_text(kValid);
  ASSERT_TRUE(load.ok());
  Scenario s = *load.scenario;
  EXPECT_FALSE(validate_scenario(s).has_value());
  s.vehicles[0].start = {1.0, 1.0, 0.0};  // inside the circle at (1, 1)
  auto e = validate_scenario(s);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->key, "vehicles[0].start");
  s = *load.scenario;
  s.vehicles[1].model.wheelbase = std::nan("");
  e = validate_scenario(s);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->key, "vehicles[1].model.wheelbase");
}

}  // namespace
}  // namespace fleetbed
