#include "plan/search_problem.h"

#include "plan/search_ramp.h"
#include "plan/search_space.h"

#include <algorithm>
#include <cmath>

namespace fleetbed::search {

namespace {
constexpr double kRampAccelShare = 0.02;
}  // namespace

Bounds search_area(const Scenario& scenario) {
  if (scenario.world.bounds) return *scenario.world.bounds;
  Bounds box{scenario.vehicles.front().start.position(),
             scenario.vehicles.front().start.position()};
  auto add = [&](const Vec2& p) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  };
  double pad = 0.0;
  for (const VehicleSpec& v : scenario.vehicles) {
    add(v.start.position());
    add(v.goal.position());
    pad = std::max(pad, 4.0 * centre_turning_radius(v.model) + v.model.length);
  }
  for (const Obstacle& o : scenario.world.obstacles) add(o.center);
  return {box.min - Vec2(pad, pad), box.max + Vec2(pad, pad)};
}

std::optional<std::string> settings_problem(const Scenario& scenario, const SearchParams& sp) {
  if (scenario.vehicles.empty()) return "the scenario has no vehicles";
  for (const VehicleSpec& v : scenario.vehicles)
    if (v.model.point || !valid_steering_lock(v.model.max_steer) || !(v.model.max_speed > 0.0) ||
        !(v.model.max_accel > 0.0))
      return "vehicle " + v.name +
             ": the search planner plans car-like vehicles with a "
             "steering lock, a positive max_speed and a positive max_accel (point models: "
             "--planner chomp)";
  if (!(sp.cruise_speed_fraction > 0.0 && sp.cruise_speed_fraction <= 1.0) ||
      !(sp.sample_motion > 0.0) || !(sp.vehicle_clearance >= 0.0) ||
      !(sp.obstacle_clearance >= 0.0) || !(sp.reverse_cost_factor >= 1.0) ||
      !(sp.cusp_cost >= 0.0) || !(sp.start_hold >= 0.0) || !(sp.cusp_dwell >= 0.0) ||
      !(sp.heuristic_weight >= 1.0 && sp.heuristic_weight <= 100.0) ||
      !(sp.retry_weight == 0.0 ||
        (sp.retry_weight >= sp.heuristic_weight && sp.retry_weight <= 100.0)) ||
      sp.first_expansions < 1 || !(sp.wait_duration > 0.0) ||
      !(sp.curvature_ramp >= 0.0 && sp.curvature_ramp <= 100.0) || sp.ramp_expansions < 0 ||
      !(sp.goal_straight_lookaheads >= 0.0) ||
      !(sp.accel_fraction > 0.0 && sp.accel_fraction <= 1.0) ||
      !(sp.turn_radius_factor >= 1.0 && sp.turn_radius_factor <= 10.0) || sp.heading_bins < 4 ||
      sp.heading_bins > 1000 || sp.max_expansions < 1 || sp.max_order_attempts < 1)
    return "search planner settings out of range";
  return std::nullopt;
}

double fleet_dt(const Scenario& scenario, const SearchParams& sp) {
  double fastest_point = 0.0;
  for (const VehicleSpec& v : scenario.vehicles) {
    const double speed =
        sp.cruise_speed_fraction * std::max(v.model.max_speed, v.model.max_reverse_speed);
    const double radius = centre_turning_radius(v.model, sp.turn_radius_factor);
    fastest_point = std::max(fastest_point, speed * (1.0 + v.model.bounding_radius() / radius));
  }
  return sp.sample_motion / fastest_point;
}

VehicleProblem vehicle_problem(const Scenario& scenario, const VehicleSpec& vehicle,
                               const SearchParams& sp, double dt, const Bounds& area) {
  const VehicleModel& m = vehicle.model;
  VehicleProblem p;
  p.spec = &vehicle;
  p.params = &sp;
  p.dt = dt;
  p.radius = centre_turning_radius(m, sp.turn_radius_factor);
  // The checker's speeds are chords over dt: a chord of an arc is shorter than the arc by
  // a share (v dt)^2 / (24 R^2), so where arc and straight meet the chord speed jumps by
  // up to v^3 dt / (24 R^2) in one dt. Twice that, at the faster gear, is kept back.
  const double fastest = sp.cruise_speed_fraction * std::max(m.max_speed, m.max_reverse_speed);
  // The curvature ramps (search_ramp.h) change the speeds by a share of a percent: a
  // fiftieth of the acceleration is kept back for them too.
  p.accel = std::max(0.5 * sp.accel_fraction * m.max_accel,
                     (1.0 - kRampAccelShare) * sp.accel_fraction * m.max_accel -
                         fastest * fastest * fastest * dt / (12.0 * p.radius * p.radius));
  // Cells of a quarter of the car's width (or radius); a primitive leaves its cell.
  p.cell = 0.25 * std::min(m.width, p.radius);
  p.origin = area.min;
  // A cruise primitive 1.5 sqrt(2) cells long forward; reverse at the same fraction of
  // max_reverse_speed, as long in more samples. A creep is about as long.
  const double length = 1.5 * std::sqrt(2.0) * p.cell;
  for (Gear g : {Gear::forward, Gear::reverse}) {
    GearMotion& gm = g == Gear::forward ? p.forward : p.reverse;
    gm.speed = sp.cruise_speed_fraction * (g == Gear::forward ? m.max_speed : m.max_reverse_speed);
    if (!(gm.speed > 0.0)) continue;
    gm.cruise_moves = std::max(1, static_cast<int>(std::ceil(length / (gm.speed * dt))));
    gm.ramp_moves = std::max(1, static_cast<int>(std::ceil(gm.speed / (p.accel * dt))));
    // Up at accel for m samples and down again: accel (m dt)^2 long.
    gm.creep_moves = std::min(
        gm.ramp_moves, std::max(1, static_cast<int>(std::ceil(std::sqrt(length / p.accel) / dt))));
    gm.creep_peak = p.accel * gm.creep_moves * dt;
  }
  p.goal_straight = sp.goal_straight_lookaheads * scenario.tracker.lookahead;
  p.ramp =
      sp.curvature_ramp *
      curvature_ramp_length(m, fastest, 1.0 / (sp.turn_radius_factor * m.min_turning_radius()));
  p.wait_samples = std::max(1, static_cast<int>(std::ceil(sp.wait_duration / dt)));
  p.dwell_samples = static_cast<int>(std::ceil(sp.cusp_dwell / dt));
  return p;
}

}  // namespace fleetbed::search
