// Resolved scenario writer: what it writes loads back to the same scenario, bit for bit.
#include "fleetbed/scenario/scenario_loader.h"

#include <gtest/gtest.h>

namespace fleetbed {
namespace {

void expect_same(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  ASSERT_EQ(a.world.bounds.has_value(), b.world.bounds.has_value());
  if (a.world.bounds) {
    EXPECT_EQ(a.world.bounds->min, b.world.bounds->min);
    EXPECT_EQ(a.world.bounds->max, b.world.bounds->max);
  }
  ASSERT_EQ(a.world.obstacles.size(), b.world.obstacles.size());
  for (size_t i = 0; i < a.world.obstacles.size(); ++i) {
    const Obstacle& p = a.world.obstacles[i];
    const Obstacle& q = b.world.obstacles[i];
    EXPECT_EQ(p.kind, q.kind);
    EXPECT_EQ(p.center, q.center);
    EXPECT_EQ(p.radius, q.radius);
    EXPECT_EQ(p.size, q.size);
    EXPECT_EQ(p.angle, q.angle);
    ASSERT_EQ(p.vertices.size(), q.vertices.size());
    for (size_t k = 0; k < p.vertices.size(); ++k) EXPECT_EQ(p.vertices[k], q.vertices[k]);
  }
  ASSERT_EQ(a.vehicles.size(), b.vehicles.size());
  for (size_t i = 0; i < a.vehicles.size(); ++i) {
    const VehicleSpec& p = a.vehicles[i];
    const VehicleSpec& q = b.vehicles[i];
    EXPECT_EQ(p.name, q.name);
    EXPECT_EQ(p.start.x, q.start.x);
    EXPECT_EQ(p.start.heading, q.start.heading);
    EXPECT_EQ(p.goal.heading, q.goal.heading);
    EXPECT_EQ(p.model.name, q.model.name);
    EXPECT_EQ(p.model.point, q.model.point);
    EXPECT_EQ(p.model.max_steer, q.model.max_steer);
    EXPECT_EQ(p.model.max_steer_rate, q.model.max_steer_rate);
    EXPECT_EQ(p.model.wheelbase, q.model.wheelbase);
  }
  // Every settings field, through the same visitor the loader uses.
  auto compare = [](auto pa, auto pb) {
    std::vector<std::string> va, vb;
    auto collect = [](std::vector<std::string>& out) {
      return [&out](const char* key, auto&& value, const char*) {
        using T = std::decay_t<decltype(value)>;
        if constexpr (std::is_same_v<T, Degrees>)
          out.push_back(std::string(key) + std::to_string(value.radians));
        else if constexpr (std::is_enum_v<T>)
          out.push_back(std::string(key) + enum_name(value));
        else if constexpr (std::is_same_v<T, std::string>)
          out.push_back(std::string(key) + value);
        else {
          char buf[40];
          std::snprintf(buf, sizeof buf, "%.17g", static_cast<double>(value));
          out.push_back(std::string(key) + buf);
        }
      };
    };
    visit_fields(pa, collect(va));
    visit_fields(pb, collect(vb));
    EXPECT_EQ(va, vb);
  };
  compare(a.planner, b.planner);
  compare(a.tracker, b.tracker);
  compare(a.sim, b.sim);
  compare(a.render, b.render);
  EXPECT_EQ(a.planner.preset, b.planner.preset);
}

TEST(ScenarioWriter, RoundTripsEveryShippedScenario) {
  for (const char* name : {"thesis-case-1", "thesis-case-4", "port-terminal"}) {
    const ScenarioLoad first =
        load_scenario_file(std::string(FLEETBED_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    ASSERT_TRUE(first.ok()) << first.error->to_string();
    const std::string yaml = scenario_to_yaml(*first.scenario);
    const ScenarioLoad second = load_scenario_text(yaml, "resolved.yaml");
    ASSERT_TRUE(second.ok()) << second.error->to_string() << "\n" << yaml;
    expect_same(*first.scenario, *second.scenario);
    EXPECT_EQ(scenario_to_yaml(*second.scenario), yaml);
  }
}

TEST(ScenarioWriter, RoundTripsAwkwardNumbers) {
  const ScenarioLoad first = load_scenario_text(R"(name: "odd \"name\""
world:
  obstacles:
    - {box: {center: [0.1, -0.30000000000000004], size: [1e-2, 2.5], angle_deg: 33.333333333333336}}
    - {polygon: {points: [[3, 3], [5, 3.1], [4, 5]]}}
vehicles:
  - {name: a, start: [-7.7, 1.1, 179.9], goal: [7.7, 1.1, -123.456], model: {max_steer_deg: 27.1}}
planner: {preset: thesis2015, eta: 0.7}
sim: {dt: 0.003}
)");
  ASSERT_TRUE(first.ok()) << first.error->to_string();
  const ScenarioLoad second = load_scenario_text(scenario_to_yaml(*first.scenario));
  ASSERT_TRUE(second.ok()) << second.error->to_string();
  expect_same(*first.scenario, *second.scenario);
}

}  // namespace
}  // namespace fleetbed
