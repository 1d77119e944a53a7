#include "fleetbed/plan/plan_check.h"

#include "plan/plan_check_sampled.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace fleetbed {

const char* plan_violation_name(PlanViolationKind kind) {
  switch (kind) {
    case PlanViolationKind::start_pose:
      return "start_pose";
    case PlanViolationKind::goal_pose:
      return "goal_pose";
    case PlanViolationKind::curvature:
      return "curvature";
    case PlanViolationKind::speed:
      return "speed";
    case PlanViolationKind::acceleration:
      return "acceleration";
    case PlanViolationKind::vehicle_overlap:
      return "vehicle_overlap";
    case PlanViolationKind::obstacle_overlap:
      return "obstacle_overlap";
    case PlanViolationKind::wall_overlap:
      return "wall_overlap";
  }
  return "unknown";
}

namespace {

using check::SampledPlan;
using check::turn;

// A plan is the path of the body centre; the steering bounds the path of the rear axle
// (kappa_max = tan(max_steer) / L is its curvature, R_min its radius), which the centre leads
// by L / 2. On an arc of the axle of radius R the centre runs a circle of radius
// sqrt(R^2 + (L/2)^2), so a centre curvature kappa_c asks the axle for
// kappa_c / sqrt(1 - (kappa_c L / 2)^2): exact on arcs; infinite from 2 / L on.
double rear_axle_curvature(double kappa_centre, double wheelbase) {
  const double lead = 0.5 * wheelbase * kappa_centre;
  if (!(std::abs(lead) < 1.0)) return std::copysign(std::numeric_limits<double>::infinity(), lead);
  return kappa_centre / std::sqrt(1.0 - lead * lead);
}

Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

// The axle arc from `axle` (car heading `heading`, moving along `motion`) that brings the
// centre to `neighbour`, for neighbours too close for the fixed point of end_arc_curvature():
// the arc that turns the heading by theta has its chord along motion + theta / 2, and the
// axle at its end lies L / 2 behind the neighbour along heading + theta. The root theta of
// that condition nearest 0 (scanned in steps of 1 mrad up to half a turn, then bisected)
// gives kappa = 2 sin(theta / 2) / chord; nullopt when there is none.
std::optional<double> axle_arc_through(const Vec2& axle, double heading, double motion,
                                       const Vec2& neighbour, double wheelbase) {
  const auto miss = [&](double theta) {
    const Vec2 chord = neighbour - 0.5 * wheelbase * unit(heading + theta) - axle;
    return wrap_angle(std::atan2(chord.y(), chord.x()) - motion - 0.5 * theta);
  };
  constexpr double kStep = 1e-3;
  std::optional<double> best;
  for (const double side : {1.0, -1.0}) {
    double lo = 0.0, f_lo = miss(0.0);
    for (int i = 1; i * kStep <= kPi && !(best && i * kStep >= std::abs(*best)); ++i) {
      double hi = side * i * kStep;
      const double f_hi = miss(hi);
      if (f_lo == 0.0 || (f_lo < 0.0) != (f_hi < 0.0)) {
        for (int b = 0; b < 60 && f_lo != 0.0; ++b) {
          const double mid = 0.5 * (lo + hi), f_mid = miss(mid);
          if ((f_mid < 0.0) == (f_lo < 0.0)) {
            lo = mid;
            f_lo = f_mid;
          } else {
            hi = mid;
          }
        }
        if (std::abs(miss(lo)) < 1e-9 && (!best || std::abs(lo) < std::abs(*best))) best = lo;
        break;
      }
      lo = hi;
      f_lo = f_hi;
    }
  }
  if (!best) return std::nullopt;
  const double chord = (neighbour - 0.5 * wheelbase * unit(heading + *best) - axle).norm();
  return chord > 0.0 ? std::optional<double>(2.0 * std::sin(0.5 * *best) / chord) : std::nullopt;
}

// The curvature of the rear axle's arc at one end of a plan: the axle sits L / 2 behind the
// centre `end` along `car_heading` and moves along `motion_heading` (the car heading, + pi in
// reverse; at the goal the arc is driven backwards from it, so + pi once more). At the
// neighbouring waypoint the axle lies L / 2 behind it along the car's heading there, which
// on the axle's tangent arc has turned by twice the chord's angle: a fixed point, found by
// iteration. It contracts by about L / d (d the distance to the neighbour), so for a neighbour
// closer than 2 L the arc is solved for directly first (axle_arc_through()); where neither
// settles the centre's tangent arc is converted.
double end_arc_curvature(const Vec2& end, double car_heading, double motion_heading,
                         const Vec2& neighbour, double wheelbase) {
  const double half = 0.5 * wheelbase;
  const Vec2 axle = end - half * unit(car_heading);
  const double centre_arc =
      rear_axle_curvature(tangent_arc_curvature(end, motion_heading, neighbour), wheelbase);
  const auto solve_directly = [&] {
    return axle_arc_through(axle, car_heading, motion_heading, neighbour, wheelbase);
  };
  const bool close = (neighbour - end).norm() < 2.0 * wheelbase;
  if (close)
    if (const std::optional<double> solved = solve_directly()) return *solved;
  double heading_there = car_heading;
  for (int i = 0; i < 60; ++i) {
    const Vec2 chord = neighbour - half * unit(heading_there) - axle;
    const double alpha = wrap_angle(std::atan2(chord.y(), chord.x()) - motion_heading);
    const double next = car_heading + 2.0 * alpha;
    if (std::abs(wrap_angle(next - heading_there)) < 1e-13)
      return tangent_arc_curvature(axle, motion_heading, neighbour - half * unit(next));
    heading_there = next;
  }
  if (!close)
    if (const std::optional<double> solved = solve_directly()) return *solved;
  return centre_arc;
}

// end_curvatures() of the rear axle (end_arc_curvature()), same waypoints and signs.
EndCurvatures rear_axle_end_curvatures(const Trajectory& tr, double start_heading,
                                       double goal_heading, double wheelbase) {
  EndCurvatures c;
  const std::vector<Vec2>& q = tr.points;
  constexpr double kSamePoint = 1e-9;  // as end_curvatures(): the car still standing there
  for (std::size_t k = 1; k < q.size(); ++k) {
    if ((q[k] - q.front()).norm() <= kSamePoint) continue;
    const double reverse = tr.gear(k - 1) == Gear::reverse ? kPi : 0.0;
    c.start = end_arc_curvature(q.front(), start_heading, start_heading + reverse, q[k], wheelbase);
    break;
  }
  for (std::size_t k = q.size() - 1; q.size() > 1 && k-- > 0;) {
    if ((q[k] - q.back()).norm() <= kSamePoint) continue;
    const double reverse = tr.gear(k) == Gear::reverse ? kPi : 0.0;
    c.goal =
        -end_arc_curvature(q.back(), goal_heading, goal_heading + reverse + kPi, q[k], wheelbase);
    break;
  }
  return c;
}

// The gentlest curvature three waypoints allow when each may lie `resolution` (m) from where
// it was meant: their Menger curvature is 2 h / (a b), h the middle point's offset from the
// outer chord and a, b the sides, and rounding moves h and each side by at most twice the
// resolution. An end arc through a neighbour at distance d is a = b = d.
double gentlest(double kappa, double resolution, double a, double b) {
  if (!(resolution > 0.0) || !(a > 0.0) || !(b > 0.0)) return std::abs(kappa);
  const double e = 2.0 * resolution;
  return std::max(0.0, (std::abs(kappa) * a * b - 2.0 * e) / ((a + e) * (b + e)));
}

// The distance from an end to the waypoint its arc is measured through.
double end_chord(const Trajectory& tr, bool at_goal) {
  const std::vector<Vec2>& q = tr.points;
  const Vec2& end = at_goal ? q.back() : q.front();
  for (std::size_t i = 1; i < q.size(); ++i) {
    const double d = (q[at_goal ? q.size() - 1 - i : i] - end).norm();
    if (d > 1e-9) return d;
  }
  return 0.0;
}

// The sides of the triangle interior_curvature() measures at waypoint k.
std::pair<double, double> interior_sides(const Trajectory& tr, std::size_t k) {
  std::size_t before = k - 1;
  if (is_cusp(tr, k))
    while (before > 0 && (tr.points[before] - tr.points[k]).norm() <= 1e-9) --before;
  return {(tr.points[k] - tr.points[before]).norm(), (tr.points[k + 1] - tr.points[k]).norm()};
}

// The plan's own end headings (Trajectory::end_headings) against the scenario's.
void check_end_headings(const SampledPlan& p, const PlanCheckParams& params,
                        std::vector<PlanViolation>& out) {
  const VehicleSpec& v = *p.vehicle;
  const Trajectory& tr = *p.trajectory;
  if (!tr.end_headings) return;
  const double start_off = std::abs(turn(v.start.heading, tr.end_headings->start));
  if (start_off > params.heading_tolerance)
    out.push_back({PlanViolationKind::start_pose, {v.name}, -1, 0.0, tr.points.front(), start_off});
  const double goal_off = std::abs(turn(v.goal.heading, tr.end_headings->goal));
  if (goal_off > params.heading_tolerance)
    out.push_back(
        {PlanViolationKind::goal_pose, {v.name}, -1, tr.duration(), tr.points.back(), goal_off});
}

// Accelerations the plan asks for: segment speed v_k = gear sign * length / dt, the car at rest
// before its first and after its last segment (a segment of dt each), and at waypoint k
// a_k = (v_k - v_{k-1}) / dt, the difference of the speeds over the mean of the two segments'
// durations (both dt).
void check_acceleration(const SampledPlan& p, const PlanCheckParams& params,
                        std::vector<PlanViolation>& out) {
  const VehicleSpec& v = *p.vehicle;
  const Trajectory& tr = *p.trajectory;
  const double limit = v.model.max_accel * (1.0 + params.accel_tolerance);
  const std::size_t segments = tr.points.size() - 1;
  double before = 0.0;
  for (std::size_t k = 0; k <= segments; ++k) {
    const double speed =
        k < segments ? gear_sign(tr.gear(k)) * (tr.points[k + 1] - tr.points[k]).norm() / tr.dt
                     : 0.0;
    const double accel = (speed - before) / tr.dt;
    if (std::abs(accel) > limit)
      out.push_back({PlanViolationKind::acceleration,
                     {v.name},
                     -1,
                     static_cast<double>(k) * tr.dt,
                     tr.points[k],
                     std::abs(accel) / v.model.max_accel});
    before = speed;
  }
}

void check_poses_curvature_speed(const SampledPlan& p, const PlanCheckParams& params,
                                 std::vector<PlanViolation>& out) {
  const VehicleSpec& v = *p.vehicle;
  const Trajectory& tr = *p.trajectory;
  const auto add = [&](PlanViolationKind kind, std::size_t k, double amount) {
    out.push_back({kind, {v.name}, -1, static_cast<double>(k) * tr.dt, tr.points[k], amount});
  };
  const double start_off = (tr.points.front() - v.start.position()).norm();
  if (start_off > params.position_tolerance) add(PlanViolationKind::start_pose, 0, start_off);
  const double goal_off = (tr.points.back() - v.goal.position()).norm();
  if (goal_off > params.position_tolerance)
    add(PlanViolationKind::goal_pose, tr.points.size() - 1, goal_off);
  check_end_headings(p, params, out);
  if (v.model.point) return;

  const double kappa_max = v.model.max_curvature();
  const double r_min = v.model.min_turning_radius();
  const double eps = params.coordinate_resolution;
  const auto curvature = [&](std::size_t k, double kappa) {
    if (std::abs(kappa) > kappa_max * (1.0 + params.curvature_tolerance))
      add(PlanViolationKind::curvature, k, std::abs(kappa) * r_min);
  };
  const double wheelbase = v.model.wheelbase;
  const EndCurvatures ends =
      rear_axle_end_curvatures(tr, v.start.heading, v.goal.heading, wheelbase);
  const double start_chord = end_chord(tr, false), goal_chord = end_chord(tr, true);
  curvature(0, gentlest(ends.start, eps, start_chord, start_chord));
  // Per stretch between cusps; a cusp is measured on the path unfolded there.
  for (std::size_t k = 1; k + 1 < tr.points.size(); ++k) {
    const auto [a, b] = interior_sides(tr, k);
    const double centre = gentlest(interior_curvature(tr, k), eps, a, b);
    curvature(k, rear_axle_curvature(centre, wheelbase));
  }
  curvature(tr.points.size() - 1, gentlest(ends.goal, eps, goal_chord, goal_chord));

  for (std::size_t k = 0; k + 1 < tr.points.size(); ++k) {
    const double speed = (tr.points[k + 1] - tr.points[k]).norm() / tr.dt;
    const double limit =
        tr.gear(k) == Gear::reverse ? v.model.max_reverse_speed : v.model.max_speed;
    if (speed > limit * (1.0 + params.speed_tolerance))
      add(PlanViolationKind::speed, k, limit > 0.0 ? speed / limit : speed);
  }
  check_acceleration(p, params, out);
}

}  // namespace

PlanVerdict check_plan(const Scenario& scenario, const std::vector<Trajectory>& plan) {
  return check_plan(scenario, plan, scenario.check);
}

PlanVerdict check_plan(const Scenario& scenario, const std::vector<Trajectory>& plan,
                       const PlanCheckParams& params) {
  PlanVerdict verdict;
  std::vector<SampledPlan> plans;
  for (std::size_t i = 0; i < scenario.vehicles.size(); ++i) {
    const VehicleSpec& v = scenario.vehicles[i];
    ++verdict.vehicles_checked;
    if (i >= plan.size() || plan[i].points.size() < 2 || !(plan[i].dt > 0.0) ||
        (!plan[i].gears.empty() && plan[i].gears.size() + 1 != plan[i].points.size())) {
      verdict.violations.push_back(
          {PlanViolationKind::start_pose, {v.name}, -1, 0.0, v.start.position(), 0.0});
      continue;
    }
    const double wheelbase = v.model.heading_wheelbase();
    SampledPlan p{&v, &plan[i],
                  waypoint_headings(plan[i], v.start.heading, v.goal.heading, wheelbase)};
    check_poses_curvature_speed(p, params, verdict.violations);
    plans.push_back(p);
  }
  check::check_footprints(scenario, plans, params, verdict.violations);
  return verdict;
}

}  // namespace fleetbed
