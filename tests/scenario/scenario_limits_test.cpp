// Scenario loader, limits: inputs that would trip Box2D's assertions, run for hours or eat
// memory without bound are rejected with file, line, column and key (scenarios/README.md,
// Limits). Part of scenario_loader_test.
#include "fleetbed/core/physics_limits.h"
#include "fleetbed/scenario/scenario_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace fleetbed {
namespace {

constexpr const char* kVehicle = "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [3, 0, 0]}\n";

/// Expects `yaml` to be rejected at a known line and column, naming `key`, with a message
/// containing `words`.
void expect_error(const std::string& yaml, const std::string& key, const std::string& words = "") {
  const ScenarioLoad load = load_scenario_text(yaml, "limits.yaml");
  ASSERT_FALSE(load.ok()) << yaml.substr(0, 300);
  const ScenarioError& e = *load.error;
  EXPECT_EQ(e.key, key) << e.to_string();
  EXPECT_GT(e.line, 0) << e.to_string();
  EXPECT_GT(e.column, 0) << e.to_string();
  EXPECT_NE(e.message.find(words), std::string::npos) << e.to_string();
  EXPECT_LT(e.message.size(), 200u) << e.to_string();
}

std::string with_obstacle(const std::string& obstacle) {
  return "world:\n  obstacles:\n    - " + obstacle +
         "\nvehicles:\n  - {name: a, start: [0, -5, 0], goal: [3, -5, 0]}\n";
}

TEST(ScenarioLimits, ShapesBox2DCannotHold) {
  expect_error(with_obstacle("{box: {center: [5, 5], size: [4, 0.002]}}"),
               "world.obstacles[0].box.size", "linear slop");
  expect_error(with_obstacle("{polygon: {points: [[5, 5], [9, 5], [5, 5.0001]]}}"),
               "world.obstacles[0].polygon.points", "Box2D");
  expect_error(with_obstacle("{polygon: {points: [[5, 5], [5.001, 5], [5, 5.001]]}}"),
               "world.obstacles[0].polygon.points", "area");
  expect_error(
      "vehicles:\n  - name: a\n    start: [0, 0, 0]\n    goal: [3, 0, 0]\n"
      "    model: {length: 0.001, width: 0.0001, wheelbase: 0.0005}\n",
      "vehicles[0].model.width", "Box2D");
}

TEST(ScenarioLimits, ShapesJustInsideBox2DsRulesLoad) {
  const std::string yaml = with_obstacle("{box: {center: [5, 5], size: [4, 0.01]}}");
  const ScenarioLoad load = load_scenario_text(yaml);
  EXPECT_TRUE(load.ok()) << load.error->to_string();
}

TEST(PhysicsLimits, PolygonRules) {
  const double slop = physics::kLinearSlop;
  EXPECT_FALSE(physics::polygon_problem({{0, 0}, {1, 0}, {0, 1}}));
  EXPECT_TRUE(physics::polygon_problem({{0, 0}, {1, 0}}));
  // An edge shorter than the slop (Box2D would weld its ends).
  EXPECT_TRUE(physics::polygon_problem({{0, 0}, {1, 0}, {1, 0.5 * slop}, {0, 1}}));
  // A corner nearly on the line through its neighbours (it flattens in float).
  EXPECT_TRUE(physics::polygon_problem({{0, 0}, {1, 0.5 * slop}, {2, 0}, {1, 1}}));
  EXPECT_FALSE(physics::polygon_problem({{0, 0}, {1, -2 * slop}, {2, 0}, {1, 1}}));
  EXPECT_TRUE(physics::rectangle_problem(1.0, 0.5 * slop));
  EXPECT_FALSE(physics::rectangle_problem(1.0, 2 * slop));
  EXPECT_TRUE(physics::rectangle_problem(std::nan(""), 1.0));
}

TEST(ScenarioLimits, SimSettingsThatWouldRunForHours) {
  const std::string v = kVehicle;
  expect_error(v + "sim: {dt: 1e-9}\n", "sim.dt", "between");
  expect_error(v + "sim: {velocity_iterations: 1000000000}\n", "sim.velocity_iterations",
               "at most");
  expect_error(v + "sim: {duration: 1e6, stop_when_arrived: false}\n", "sim.duration", "at most");
  expect_error(v + "sim: {duration: 1e17}\n", "sim.duration");
  expect_error(v + "sim: {duration: 90000, dt: 0.001}\n", "sim.dt", "physics steps");
  expect_error(v + "sim: {trace_dt: 0.0001, duration: 3000}\n", "sim.trace_dt", "samples");
  expect_error(v + "planner: {waypoints: 1000000}\n", "planner.waypoints", "at most");
  expect_error(v + "planner: {max_iterations: 100000000}\n", "planner.max_iterations", "at most");
  expect_error(v + "planner: {dt: 50, waypoints: 5000}\n", "planner.dt", "plan would last");
  expect_error(v + "planner: {dt: 1e-300}\n", "planner.dt", "at least");
}

TEST(ScenarioLimits, FarGoalsAndSlowVehicles) {
  expect_error("vehicles:\n  - {name: a, start: [0, 0, 0], goal: [1e7, 0, 0]}\n",
               "vehicles[0].goal", "coordinates");
  expect_error(
      "vehicles:\n  - {name: a, start: [0, 0, 0], goal: [3, 0, 0], model: {max_speed: 1e-9}}\n",
      "vehicles[0].goal", "plan would last");
  expect_error(std::string(kVehicle) + "world: {bounds: [-1e300, -10, 10, 10]}\n", "world.bounds",
               "coordinates");
  expect_error(with_obstacle("{circle: {center: [1e20, 5], radius: 1}}"),
               "world.obstacles[0].circle.center");
}

TEST(ScenarioLimits, RenderSettings) {
  const std::string v = kVehicle;
  expect_error(v + "render: {fps: 1e9}\n", "render.fps", "between");
  expect_error(v + "render: {fps: 1e-300}\n", "render.fps", "between");
  expect_error(v + "render: {width: 100000}\n", "render.width", "between");
}

TEST(ScenarioLimits, SizesOfTheFile) {
  std::string many = "vehicles:\n";
  for (int i = 0; i <= static_cast<int>(limits::kMaxVehicles); ++i)
    many += "  - {start: [" + std::to_string(3 * i) + ", 0, 0], goal: [" + std::to_string(3 * i) +
            ", 5, 0]}\n";
  expect_error(many, "vehicles", "at most 1000 vehicles");

  std::string obstacles = "world:\n  obstacles:\n";
  for (int i = 0; i <= static_cast<int>(limits::kMaxObstacles); ++i)
    obstacles += "    - {circle: {center: [" + std::to_string(i) + ", 50], radius: 0.1}}\n";
  expect_error(obstacles + kVehicle, "world.obstacles", "at most 10000 obstacles");

  // A convex polygon of 1001 points, each far enough from its neighbours for Box2D.
  std::string polygon = "{polygon: {points: [";
  for (int i = 0; i <= static_cast<int>(limits::kMaxPolygonPoints); ++i) {
    const double a = 2.0 * 3.14159265358979 * i / (limits::kMaxPolygonPoints + 1);
    char point[64];
    std::snprintf(point, sizeof point, "%s[%.6f, %.6f]", i ? ", " : "", 5000 * std::cos(a),
                  5000 * std::sin(a) + 6000);
    polygon += point;
  }
  expect_error(with_obstacle(polygon + "]}}"), "world.obstacles[0].polygon.points",
               "at most 1000 points");
}

TEST(ScenarioLimits, OneDocumentPerFile) {
  expect_error(std::string(kVehicle) + "---\nname: second\n", "(document 2)", "one YAML document");
  // A trailing document marker adds no document.
  EXPECT_TRUE(load_scenario_text(std::string(kVehicle) + "---\n").ok());
}

TEST(ScenarioLimits, FilesLargerThanTheLimit) {
  const ScenarioLoad zero = load_scenario_file("/dev/zero");
  ASSERT_FALSE(zero.ok());
  EXPECT_NE(zero.error->message.find("MiB"), std::string::npos) << zero.error->to_string();

  const std::filesystem::path big =
      std::filesystem::temp_directory_path() / "fleetbed_limits_big.yaml";
  {
    std::ofstream out(big);
    out << kVehicle;
    const std::string comment = "# " + std::string(1 << 16, 'x') + "\n";
    for (std::size_t written = 0; written <= limits::kMaxFileBytes; written += comment.size())
      out << comment;
  }
  const ScenarioLoad load = load_scenario_file(big.string());
  std::filesystem::remove(big);
  ASSERT_FALSE(load.ok());
  EXPECT_NE(load.error->message.find("16 MiB"), std::string::npos) << load.error->to_string();
}

TEST(ScenarioLimits, OverridesAreRangeChecked) {
  const ScenarioLoad load = load_scenario_text(kVehicle);
  ASSERT_TRUE(load.ok());
  Scenario s = *load.scenario;
  for (const char* assignment : {"sim.dt=1e-300", "sim.duration=1e17", "planner.waypoints=2000000",
                                 "render.fps=nan", "render.fps=1e9"}) {
    auto error = apply_override(s, assignment);
    ASSERT_TRUE(error) << assignment;
    EXPECT_EQ(error->line, 1) << error->to_string();
    EXPECT_GT(error->column, 1) << error->to_string();
  }
}

}  // namespace
}  // namespace fleetbed
