#pragma once
// The fleet both simulation benchmarks drive (bench/README.md, "Simulation"): N agv cars
// on a square grid of parallel lanes, all driving along +x at the same speed on straight
// plans, so that nobody touches anybody and a bare Box2D world with the same bodies does
// the same broad-phase work.
#include "fleetbed/sim/simulation.h"
#include "world.h"

#include <cmath>
#include <memory>
#include <string>

namespace fleetbed::bench {

constexpr double kLaneSpacing = 3.0;   // m between lanes
constexpr double kCarSpacing = 5.0;    // m between cars of a lane
constexpr double kSpeed = 1.0;         // m/s, every car
constexpr double kTripLength = 400.0;  // m, so that nobody arrives during a measurement
constexpr int kWarmUpSteps = 300;      // cars up to speed before timing

struct Fleet {
  Scenario scenario;
  PlanResult plan;
};

inline Fleet make_fleet(int n) {
  Fleet f;
  f.scenario.name = "bench";
  const int per_lane = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  for (int i = 0; i < n; ++i) {
    VehicleSpec v;
    v.name = "car" + std::to_string(i);
    v.start = {kCarSpacing * (i % per_lane), kLaneSpacing * (i / per_lane), 0.0};
    v.goal = {v.start.x + kTripLength, v.start.y, 0.0};
    f.scenario.vehicles.push_back(v);
    Trajectory tr;
    tr.vehicle = v.name;
    tr.dt = 1.0;
    for (int k = 0; k <= static_cast<int>(kTripLength / kSpeed); ++k)
      tr.points.push_back(v.start.position() + Vec2(kSpeed * k, 0.0));
    f.plan.trajectories.push_back(tr);
  }
  f.plan.status = PlannerStatus::converged;
  f.scenario.sim.duration = kTripLength / kSpeed;
  return f;
}

/// The same bodies in a world of their own, moving at the cruise speed, nothing else.
inline std::unique_ptr<b2World> make_bare_world(const Scenario& scenario) {
  auto world = sim::make_world(scenario);
  for (size_t i = 0; i < scenario.vehicles.size(); ++i) {
    b2Body* body = sim::add_car_body(*world, scenario.vehicles[i], static_cast<int>(i));
    body->SetLinearVelocity(b2Vec2(static_cast<float>(kSpeed), 0.0f));
  }
  return world;
}

inline void step_bare(b2World& world, const SimParams& p) {
  world.Step(static_cast<float>(p.dt), p.velocity_iterations, p.position_iterations);
}

}  // namespace fleetbed::bench
