// The separation meter (sim/src/measurement.h) against the definition: after every step,
// the smallest footprint distance over all pairs and all steps so far, by brute force.
#include "measurement.h"

#include "fleetbed/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace fleetbed::sim {
namespace {

double brute_force_minimum(const Scenario& scenario, const std::vector<Pose>& poses) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poses.size(); ++i)
    for (size_t j = i + 1; j < poses.size(); ++j) {
      const VehicleModel& a = scenario.vehicles[i].model;
      const VehicleModel& b = scenario.vehicles[j].model;
      best = std::min(best, convex_polygon_distance(rectangle_corners(poses[i].position(), poses[i].heading, a.length, a.width),
                                                    rectangle_corners(poses[j].position(), poses[j].heading, b.length, b.width)));
    }
  return best;
}

// Vehicles of two sizes wander on smooth random curves through a small yard, so that pairs
// approach, pass and leave, and each moves far more than the list's skin: the candidate
// list is rebuilt many times along the way.
TEST(SeparationMeter, MatchesTheBruteForceMinimumEveryStep) {
  for (unsigned seed : {1u, 2u, 3u}) {
    Scenario scenario;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const int n = 14;
    std::vector<Pose> poses(n);
    std::vector<double> speed(n), turn(n);
    for (int i = 0; i < n; ++i) {
      VehicleSpec v;
      v.name = "v" + std::to_string(i);
      if (i % 3 == 0) v.model = *named_vehicle_model("straddle_carrier");
      scenario.vehicles.push_back(v);
      poses[static_cast<size_t>(i)] = {12.0 * u(rng), 12.0 * u(rng), kPi * u(rng)};
      speed[static_cast<size_t>(i)] = 1.0 + 0.5 * u(rng);
    }
    SeparationMeter meter(scenario);
    double expected = std::numeric_limits<double>::infinity();
    const double dt = 0.05;
    for (int step = 0; step < 400; ++step) {
      meter.add(poses);
      expected = std::min(expected, brute_force_minimum(scenario, poses));
      ASSERT_NEAR(meter.minimum(), expected, 1e-4) << "seed " << seed << " step " << step;
      ASSERT_LE(expected, meter.minimum() + 1e-12) << "never above the true minimum";
      for (size_t i = 0; i < poses.size(); ++i) {
        turn[i] = std::clamp(turn[i] + 0.3 * u(rng), -0.8, 0.8);
        Pose& p = poses[i];
        p.heading = wrap_angle(p.heading + turn[i] * dt);
        p.x += speed[i] * std::cos(p.heading) * dt;
        p.y += speed[i] * std::sin(p.heading) * dt;
        // A soft yard: steer back towards the middle when far out.
        if (std::hypot(p.x, p.y) > 15.0) p.heading = wrap_angle(std::atan2(-p.y, -p.x) + 0.3 * u(rng));
      }
    }
    EXPECT_GT(meter.rebuilds(), 20) << "the vehicles travel about 20 m each, far beyond the skin";
  }
}

TEST(SeparationMeter, OneVehicleHasNoSeparation) {
  Scenario scenario;
  scenario.vehicles.push_back(VehicleSpec{});
  SeparationMeter meter(scenario);
  meter.add({Pose{0.0, 0.0, 0.0}});
  EXPECT_TRUE(std::isinf(meter.minimum()));
}

}  // namespace
}  // namespace fleetbed::sim
