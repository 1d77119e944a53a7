// The placement rule (scenario_checks.h, standing_contact()): hand-computed gaps against
// Box2D's contact distances, and the loader and the CL-CBS importer judging the same
// placements the same way.
#include "scenario/scenario_checks.h"

#include "fleetbed/core/physics_limits.h"
#include "fleetbed/scenario/import_clcbs.h"
#include "fleetbed/scenario/scenario_loader.h"

#include <gtest/gtest.h>

namespace fleetbed {
namespace {

using detail::standing_contact;
using detail::StandingVehicle;

/// A 2 m x 1 m car: at heading 0 its footprint spans x +-1 and y +-0.5 around its pose.
VehicleModel box_car() {
  VehicleModel m;
  m.name = "custom";
  m.length = 2.0;
  m.width = 1.0;
  m.wheelbase = 1.2;
  return m;
}

VehicleModel point_model() { return *named_vehicle_model("point"); }

TEST(Placement, ObstaclesWallsAndCarsByHand) {
  const StandingVehicle car(box_car(), {0.0, 0.0, 0.0});
  // A disc of radius 0.5 centred 1.5 + g ahead: its edge is g from the car's front (x = 1).
  // Box2D counts contact within one skin (0.01 m) of a circle.
  const auto disc = [](double g) { return Obstacle::circle({1.5 + g, 0.0}, 0.5); };
  const auto near_disc = standing_contact(car, disc(0.005));
  ASSERT_TRUE(near_disc.has_value());
  EXPECT_NEAR(near_disc->gap, 0.005, 1e-12);
  EXPECT_DOUBLE_EQ(near_disc->contact, 0.01);
  EXPECT_FALSE(standing_contact(car, disc(0.015)).has_value());
  ASSERT_TRUE(standing_contact(car, disc(-0.1)).has_value());
  EXPECT_NEAR(standing_contact(car, disc(-0.1))->gap, -0.1, 1e-12);
  // A 2 m square box whose left face lies g ahead: two skins, 0.02 m.
  const auto box = [](double g) { return Obstacle::box({2.0 + g, 0.0}, {2.0, 2.0}, 0.0); };
  const auto near_box = standing_contact(car, box(0.015));
  ASSERT_TRUE(near_box.has_value());
  EXPECT_NEAR(near_box->gap, 0.015, 1e-12);
  EXPECT_DOUBLE_EQ(near_box->contact, 0.02);
  EXPECT_FALSE(standing_contact(car, box(0.025)).has_value());
  // Walls 0.012 m behind the rear (x = -1) touch the car; 0.03 m do not.
  const auto walls = [](double g) { return Bounds{Vec2(-1.0 - g, -5.0), Vec2(5.0, 5.0)}; };
  const auto near_wall = standing_contact(car, walls(0.012));
  ASSERT_TRUE(near_wall.has_value());
  EXPECT_NEAR(near_wall->gap, 0.012, 1e-12);
  EXPECT_DOUBLE_EQ(near_wall->contact, 0.02);
  EXPECT_FALSE(standing_contact(car, walls(0.03)).has_value());
  // A second car 2 + g ahead leaves a gap g between the two bodies; two skins again.
  const auto other = [](double g) { return StandingVehicle(box_car(), {2.0 + g, 0.0, 0.0}); };
  const auto near_car = standing_contact(car, other(0.015));
  ASSERT_TRUE(near_car.has_value());
  EXPECT_NEAR(near_car->gap, 0.015, 1e-12);
  EXPECT_DOUBLE_EQ(near_car->contact, 0.02);
  EXPECT_FALSE(standing_contact(car, other(0.025)).has_value());
  // Turned 90 deg the second car is 1 m wide along x: its side lies 2 + g - 0.5 - 1 = 0.5 + g
  // from the first car's front.
  const StandingVehicle turned(box_car(), {2.0, 0.0, kPi / 2});
  ASSERT_FALSE(standing_contact(car, turned).has_value());
  EXPECT_NEAR(convex_polygon_distance(car.footprint, turned.footprint), 0.5, 1e-12);
}

TEST(Placement, APointVehicleOnlyMustNotOverlap) {
  // The point model stands for a 1 mm square: 0.005 m from a disc, a wall or a car it is
  // clear, where a car would touch.
  const double half = 0.5 * kPointFootprintSide;
  const StandingVehicle point(point_model(), {0.0, 0.0, 0.0});
  EXPECT_FALSE(standing_contact(point, Obstacle::circle({half + 0.505, 0.0}, 0.5)).has_value());
  EXPECT_TRUE(standing_contact(point, Obstacle::circle({half + 0.4, 0.0}, 0.5)).has_value());
  EXPECT_FALSE(standing_contact(point, Bounds{Vec2(-half, -1.0), Vec2(1.0, 1.0)}).has_value());
  const StandingVehicle car(box_car(), {1.0 + half + 0.005, 0.0, 0.0});
  EXPECT_FALSE(standing_contact(point, car).has_value());
  EXPECT_FALSE(standing_contact(car, point).has_value());
}

/// One car at the origin facing +x in [-10, 10]^2, its goal far from everything.
Scenario one_car() {
  Scenario s;
  s.world.bounds = Bounds{Vec2(-10.0, -10.0), Vec2(10.0, 10.0)};
  s.vehicles.push_back({"a", {0.0, 0.0, 0.0}, {0.0, -6.0, 0.0}, box_car()});
  return s;
}

TEST(Placement, LoaderAndImporterAgree) {
  // Each party moved from overlapping to clear in 2.5 mm steps: the loader refuses the
  // scenario exactly when the importer lists a conflict.
  for (int step = -8; step <= 16; ++step) {
    const double g = 0.0025 * step;
    std::vector<Scenario> cases(4, one_car());
    cases[0].world.obstacles.push_back(Obstacle::circle({1.5 + g, 0.0}, 0.5));
    cases[1].world.obstacles.push_back(Obstacle::box({2.0 + g, 0.0}, {2.0, 2.0}, 0.0));
    cases[2].world.bounds->max.x() = 1.0 + g;
    cases[3].vehicles.push_back({"b", {2.0 + g, 0.0, 0.0}, {0.0, 6.0, 0.0}, box_car()});
    for (std::size_t c = 0; c < cases.size(); ++c) {
      const bool refused = validate_scenario(cases[c]).has_value();
      const std::vector<std::string> conflicts = footprint_conflicts(cases[c]);
      EXPECT_EQ(refused, !conflicts.empty())
          << "case " << c << ", gap " << g << ": "
          << (refused ? validate_scenario(cases[c])->message : "accepted") << " / "
          << (conflicts.empty() ? "no conflict" : conflicts[0]);
      // Clear beyond the contact distance (0.01 m for the disc, 0.02 m for the rest), and
      // refused within it.
      const double contact = c == 0 ? 0.01 : 0.02;
      if (g > contact + 1e-9) {
        EXPECT_FALSE(refused) << "case " << c << ", gap " << g;
      } else if (g < contact - 1e-9) {
        EXPECT_TRUE(refused) << "case " << c << ", gap " << g;
      }
    }
  }
}

}  // namespace
}  // namespace fleetbed
