// The CL-CBS importer: its conventions (rear-axle poses, clockwise yaw), its car, the world
// bounds it chooses, the instances it calls infeasible, and its errors.
#include "fleetbed/scenario/import_clcbs.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fleetbed {
namespace {

const std::string kData = std::string(FLEETBED_SOURCE_DIR) + "/tests/data/clcbs";

TEST(ClcbsImport, YawIsClockwiseAndThePoseIsTheRearAxle) {
  // Yaw pi/2 clockwise faces -y; the body centre is 0.5 m ahead of the rear axle.
  const Pose p = clcbs_pose_to_fleetbed(10.0, 5.0, kPi / 2);
  EXPECT_NEAR(p.heading, -kPi / 2, 1e-12);
  EXPECT_NEAR(p.x, 10.0, 1e-12);
  EXPECT_NEAR(p.y, 4.5, 1e-12);
  // CL-CBS's solutions reverse 2 m at yaw 0.644 by (-1.6, +1.2): the car faces (0.8, -0.6).
  const Pose q = clcbs_pose_to_fleetbed(0.0, 0.0, 0.644);
  EXPECT_NEAR(-2.0 * std::cos(q.heading), -1.6, 2e-3);
  EXPECT_NEAR(-2.0 * std::sin(q.heading), 1.2, 2e-3);
}

TEST(ClcbsImport, PoseConversionRoundTrips) {
  for (const double yaw : {0.0, 0.644, 1.57, 3.14, -1.57, -3.0}) {
    const Pose back = fleetbed_pose_to_clcbs(clcbs_pose_to_fleetbed(3.0, -2.0, yaw));
    EXPECT_NEAR(back.x, 3.0, 1e-12);
    EXPECT_NEAR(back.y, -2.0, 1e-12);
    EXPECT_NEAR(std::remainder(back.heading - yaw, 2 * kPi), 0.0, 1e-12);
  }
}

TEST(ClcbsImport, TheCarIsCLCBSsCar) {
  const VehicleModel m = clcbs_vehicle_model();
  EXPECT_EQ(m.name, "clcbs");
  EXPECT_NEAR(m.min_turning_radius(), 3.0, 1e-12);
  // At heading 0 with the rear axle at the origin the body spans x in [-1, 2], y in [-1, 1].
  const Pose c = clcbs_pose_to_fleetbed(0.0, 0.0, 0.0);
  double lo = 1e9, hi = -1e9, wide = 0.0;
  for (const Vec2& corner : rectangle_corners(c.position(), c.heading, m.length, m.width)) {
    lo = std::min(lo, corner.x());
    hi = std::max(hi, corner.x());
    wide = std::max(wide, std::abs(corner.y()));
  }
  EXPECT_NEAR(lo, -1.0, 1e-12);
  EXPECT_NEAR(hi, 2.0, 1e-12);
  EXPECT_NEAR(wide, 1.0, 1e-12);
}

TEST(ClcbsImport, BoundsHoldEveryFootprintCLCBSAccepts) {
  const Bounds b = clcbs_world_bounds(50.0, 40.0);
  const VehicleModel m = clcbs_vehicle_model();
  double reach = 0.0;  // how far outside the map a corner gets
  for (const Vec2& axle : {Vec2(0, 0), Vec2(50, 0), Vec2(0, 40), Vec2(50, 40), Vec2(25, 0)}) {
    for (int k = 0; k < 720; ++k) {
      const Pose p = clcbs_pose_to_fleetbed(axle.x(), axle.y(), k * kPi / 360);
      for (const Vec2& c : rectangle_corners(p.position(), p.heading, m.length, m.width)) {
        EXPECT_TRUE(b.contains(c)) << c.transpose();
        reach = std::max({reach, -c.x(), -c.y(), c.x() - 50.0, c.y() - 40.0});
      }
    }
  }
  // Tight: the front corners reach sqrt(2^2 + 1^2) from the rear axle.
  EXPECT_NEAR(b.max.x() - 50.0, std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(reach, std::sqrt(5.0), 1e-4);
}

TEST(ClcbsImport, AValidInstanceBecomesALoadableScenario) {
  const std::string text = R"(agents:
  - {name: a0, start: [10, 10, 0], goal: [30, 10, 0]}
  - {name: a1, start: [10, 20, 3.14], goal: [30, 20, -1.57]}
map:
  dimensions: [40, 30]
  obstacles:
    - [20, 15]
)";
  const ClcbsImportResult r = import_clcbs_text(text, "dir/map_40by30_ex7.yaml");
  ASSERT_TRUE(r.ok()) << r.error->to_string();
  const ClcbsImport& imp = *r.import;
  EXPECT_TRUE(imp.valid());
  const Scenario& s = imp.scenario;
  EXPECT_EQ(s.name, "map_40by30_ex7");
  ASSERT_EQ(s.vehicles.size(), 2u);
  EXPECT_EQ(s.vehicles[1].name, "a1");
  EXPECT_NEAR(s.vehicles[1].goal.heading, 1.57, 1e-12);
  ASSERT_EQ(s.world.obstacles.size(), 1u);
  EXPECT_EQ(s.world.obstacles[0].kind, ShapeKind::circle);
  EXPECT_DOUBLE_EQ(s.world.obstacles[0].radius, kClcbsObstacleRadius);
  EXPECT_FALSE(validate_scenario(s).has_value());
  const ScenarioLoad again = load_scenario_text(scenario_to_yaml(s));
  ASSERT_TRUE(again.ok()) << again.error->to_string();
  EXPECT_EQ(again.scenario->vehicles[0].model.name, "clcbs");
}

TEST(ClcbsImport, OverlapsAreReportedNotHidden) {
  // a0's start touches the obstacle (its front reaches x = 12 + 2 = 14, the disc starts at
  // 14.2 - 0.8 = 13.4); a1 and a2 share a goal.
  const std::string text = R"(agents:
  - {name: a0, start: [12, 10, 0], goal: [30, 10, 0]}
  - {name: a1, start: [10, 20, 0], goal: [30, 20, 0]}
  - {name: a2, start: [10, 26, 0], goal: [31, 20, 0]}
map:
  dimensions: [40, 30]
  obstacles:
    - [14.2, 10]
)";
  const ClcbsImportResult r = import_clcbs_text(text, "x.yaml");
  ASSERT_TRUE(r.ok());
  const std::vector<std::string>& why = r.import->infeasible;
  ASSERT_EQ(why.size(), 2u);
  EXPECT_NE(why[0].find("start of a0 overlaps obstacle 0"), std::string::npos) << why[0];
  EXPECT_NE(why[1].find("goal of a1 overlaps the goal of a2"), std::string::npos) << why[1];
  // 0.1 m further away the start is clear.
  std::string moved = text;
  moved.replace(moved.find("[14.2, 10]"), 10, "[15.0, 10]");
  EXPECT_EQ(import_clcbs_text(moved, "x.yaml").import->infeasible.size(), 1u);
  // 5 mm from the disc the start touches it as Box2D holds a car (a 1 cm skin round its
  // polygon; the run would collide standing still); 15 mm away it is clear.
  moved.replace(moved.find("[15.0, 10]"), 10, "[14.805, 10]");
  const std::vector<std::string> near = import_clcbs_text(moved, "x.yaml").import->infeasible;
  ASSERT_EQ(near.size(), 2u);
  EXPECT_NE(near[0].find("start of a0 touches obstacle 0"), std::string::npos) << near[0];
  EXPECT_NE(near[0].find("0.005 m apart"), std::string::npos) << near[0];
  moved.replace(moved.find("[14.805, 10]"), 12, "[14.815, 10]");
  EXPECT_EQ(import_clcbs_text(moved, "x.yaml").import->infeasible.size(), 1u);
}

TEST(ClcbsImport, ErrorsNameLineColumnAndKey) {
  const auto error = [](const std::string& text) {
    const ClcbsImportResult r = import_clcbs_text(text, "bad.yaml");
    EXPECT_FALSE(r.ok());
    return r.error.value_or(ScenarioError{});
  };
  ScenarioError e = error("agents:\n  - {name: a, start: [1, 1, 0], goal: [2, 2, 0]}\n");
  EXPECT_EQ(e.key, "map");
  e = error(
      "map: {dimensions: [10, 10]}\nagents:\n  - {name: a, start: [1, 1, x], goal: [2, 2, 0]}\n");
  EXPECT_EQ(e.key, "agents[0].start[2]");
  EXPECT_EQ(e.line, 3);
  EXPECT_EQ(e.file, "bad.yaml");
  e = error(
      "map: {dimensions: [10, 10]}\nagents:\n  - {name: a, start: [11, 1, 0], goal: [2, 2, 0]}\n");
  EXPECT_EQ(e.key, "agents[0].start");
  EXPECT_NE(e.message.find("outside the map"), std::string::npos);
  e = error("map: {dimensions: [10, 10]}\nagents: [\n");
  EXPECT_GT(e.line, 0);
}

TEST(ClcbsImport, ABenchmarkInstance) {
  // benchmark/map50by50/agents10/obstacle/map_50by50_obst25_agents10_ex0.yaml of CL-CBS.
  const ClcbsImportResult r = import_clcbs_file(kData + "/map_50by50_obst25_agents10_ex0.yaml");
  ASSERT_TRUE(r.ok()) << r.error->to_string();
  const Scenario& s = r.import->scenario;
  EXPECT_EQ(s.vehicles.size(), 10u);
  EXPECT_EQ(s.world.obstacles.size(), 25u);
  // agent0 starts at rear axle (28, 18), yaw 0: centre (28.5, 18), heading 0.
  EXPECT_NEAR(s.vehicles[0].start.x, 28.5, 1e-12);
  EXPECT_NEAR(s.vehicles[0].start.y, 18.0, 1e-12);
  EXPECT_TRUE(r.import->valid());
  EXPECT_FALSE(validate_scenario(s).has_value());
}

}  // namespace
}  // namespace fleetbed
