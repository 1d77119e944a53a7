#pragma once
// The search planner's problem (private): the settings checked, the fleet's one dt, the
// area the heuristic grid covers, and per vehicle the constants its search reads (speeds,
// planned acceleration, radius, primitive sample counts).

#include "fleetbed/plan/search_planner.h"

#include <optional>
#include <string>

namespace fleetbed::search {

/// How one gear drives: its cruise speed and the sample counts of its primitives.
struct GearMotion {
  double speed = 0.0;       // m/s at cruise; 0: the gear is not used
  int cruise_moves = 0;     // samples of a cruise primitive
  int ramp_moves = 0;       // samples from rest to cruise at no more than the planned accel
  int creep_moves = 0;      // samples of each half of a creep (from rest to rest)
  double creep_peak = 0.0;  // m/s, a creep's top speed
};

/// Everything one vehicle's search reads: constant during the search.
struct VehicleProblem {
  const VehicleSpec* spec = nullptr;
  const SearchParams* params = nullptr;
  double dt = 0.0;      // s per sample
  double accel = 0.0;   // m/s^2, the planned acceleration (accel_fraction of max_accel)
  double radius = 0.0;  // m, the centre's turning radius
  double cell = 0.0;    // m, closed-set cell
  Vec2 origin = Vec2::Zero();
  GearMotion forward, reverse;
  int wait_samples = 0;        // samples per wait
  int dwell_samples = 0;       // samples standing at a cusp
  double goal_straight = 0.0;  // m of straight the shot ends in
  double ramp = 0.0;           // m, curvature_ramp x curvature_ramp_length() of its arcs

  const GearMotion& in(Gear g) const { return g == Gear::forward ? forward : reverse; }
  bool can_reverse() const { return params->allow_reverse && reverse.speed > 0.0; }
};

/// Why the scenario or the settings cannot be searched, or nullopt.
std::optional<std::string> settings_problem(const Scenario& scenario, const SearchParams& sp);

/// The fleet's one dt (s): no footprint point of any vehicle moves more than sample_motion
/// per sample at cruise (a point at distance r from the centre turns at v (1 + r / radius)).
double fleet_dt(const Scenario& scenario, const SearchParams& sp);

/// The box the heuristic grid covers: the walls, or everything with room around it.
Bounds search_area(const Scenario& scenario);

/// The constants of `vehicle`'s search at the fleet's `dt`; `area` gives the closed set's
/// origin. `vehicle` and `sp` must outlive the result.
VehicleProblem vehicle_problem(const Scenario& scenario, const VehicleSpec& vehicle,
                               const SearchParams& sp, double dt, const Bounds& area);

}  // namespace fleetbed::search
