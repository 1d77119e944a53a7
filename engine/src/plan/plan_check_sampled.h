#pragma once
// The plan checker's two halves share this: a vehicle's plan as the checker samples it
// (plan_check.cpp judges poses, curvature, speed and acceleration; plan_check_footprints.cpp
// the footprints over time).

#include "fleetbed/plan/plan_check.h"

#include <cmath>
#include <vector>

namespace fleetbed::check {

/// A vehicle's plan with its body headings at the waypoints (waypoint_headings()).
struct SampledPlan {
  const VehicleSpec* vehicle = nullptr;
  const Trajectory* trajectory = nullptr;
  std::vector<double> headings;
};

/// The shortest signed turn from `a` to `b` (rad).
inline double turn(double a, double b) { return std::remainder(b - a, 2.0 * kPi); }

/// Appends to `out` every moment a footprint of `plans` (cars only; point vehicles have none)
/// touches another, an obstacle or the world's bounds (plan_check.h).
void check_footprints(const Scenario& scenario, const std::vector<SampledPlan>& plans,
                      const PlanCheckParams& params, std::vector<PlanViolation>& out);

}  // namespace fleetbed::check
