// Tests of engine/src/plan/chomp_footprint.cpp: the planner's row of discs covers the one
// footprint (vehicle_footprint(), core/vehicle_model.h) that the checks and the metrics
// judge a plan by, for every model shape; the point model and center mode are a point.
#include "plan/chomp_footprint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace fleetbed {
namespace {

// True if `p` lies in one of the discs of a vehicle at `pose`.
bool covered(const Footprint& f, const Pose& pose, const Vec2& p) {
  const double c = std::cos(pose.heading), s = std::sin(pose.heading);
  for (size_t i = 0; i < f.offsets.size(); ++i)
    if ((disc_center(f, i, pose.position(), c, s) - p).norm() <= f.radius + 1e-12) return true;
  return false;
}

VehicleModel sized(double length, double width) {
  VehicleModel m;
  m.length = length;
  m.width = width;
  m.wheelbase = 0.5 * length;
  return m;
}

TEST(ChompFootprint, DiscsCoverTheVehicleFootprint) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const VehicleModel& m :
       {*named_vehicle_model("agv"), *named_vehicle_model("straddle_carrier"), sized(1.0, 1.0),
        sized(5.0, 0.4), sized(0.3, 2.0)}) {
    const Footprint f = make_footprint(m, DistanceMode::surface);
    EXPECT_EQ(f.offsets.size(),
              static_cast<size_t>(std::max(1.0, std::ceil(m.length / m.width - 1e-9))));
    EXPECT_GE(f.reach(), m.bounding_radius() - 1e-12);
    for (int trial = 0; trial < 20; ++trial) {
      const Pose pose{10.0 * u(rng) - 5.0, 10.0 * u(rng) - 5.0, 2.0 * kPi * u(rng) - kPi};
      const auto rect = vehicle_footprint(m, pose);
      for (const Vec2& corner : rect)
        EXPECT_TRUE(covered(f, pose, corner)) << m.length << " x " << m.width;
      // A point anywhere in the rectangle: a blend of its corners.
      const double a = u(rng), b = u(rng);
      const Vec2 inside = rect[0] + a * (rect[1] - rect[0]) + b * (rect[3] - rect[0]);
      EXPECT_TRUE(covered(f, pose, inside)) << m.length << " x " << m.width;
    }
  }
}

TEST(ChompFootprint, PointModelAndCenterModeAreAPoint) {
  for (const Footprint& f : {make_footprint(*named_vehicle_model("point"), DistanceMode::surface),
                             make_footprint(*named_vehicle_model("agv"), DistanceMode::center)}) {
    ASSERT_EQ(f.offsets.size(), 1u);
    EXPECT_EQ(f.offsets[0], 0.0);
    EXPECT_EQ(f.radius, 0.0);
  }
}

}  // namespace
}  // namespace fleetbed
