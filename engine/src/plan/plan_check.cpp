#include "fleetbed/plan/plan_check.h"

#include "fleetbed/core/uniform_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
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

/// A vehicle's plan as the checker samples it: positions and body headings (waypoint_headings()).
struct SampledPlan {
  const VehicleSpec* vehicle = nullptr;
  const Trajectory* trajectory = nullptr;
  std::vector<double> headings;
};

/// The shortest signed turn from `a` to `b` (rad).
double turn(double a, double b) { return std::remainder(b - a, 2.0 * kPi); }

/// Pose at time t (s): linear between waypoints, the heading turned the short way; before
/// the start and after the end the vehicle stands at its first or last waypoint.
Pose pose_at(const SampledPlan& p, double t) {
  const Trajectory& tr = *p.trajectory;
  const std::size_t last = tr.points.size() - 1;
  const double u = std::clamp(t / tr.dt, 0.0, static_cast<double>(last));
  const std::size_t k = std::min(static_cast<std::size_t>(u), last == 0 ? 0 : last - 1);
  const double f = last == 0 ? 0.0 : u - static_cast<double>(k);
  const std::size_t k1 = std::min(k + 1, last);
  const Vec2 x = (1.0 - f) * tr.points[k] + f * tr.points[k1];
  const double h = p.headings[k] + f * turn(p.headings[k], p.headings[k1]);
  return {x.x(), x.y(), h};
}

/// The fastest any point of the footprint moves along the plan (m/s): the reference point's
/// speed plus the turn rate times the bounding radius, on the worst segment.
double fastest_point_speed(const SampledPlan& p) {
  const Trajectory& tr = *p.trajectory;
  const double r = p.vehicle->model.bounding_radius();
  double fastest = 0.0;
  for (std::size_t k = 0; k + 1 < tr.points.size(); ++k) {
    const double v = (tr.points[k + 1] - tr.points[k]).norm() / tr.dt;
    const double w = std::abs(turn(p.headings[k], p.headings[k + 1])) / tr.dt;
    fastest = std::max(fastest, v + w * r);
  }
  return fastest;
}

/// Radius of the circle around the obstacle's centre that contains it (m).
double obstacle_reach(const Obstacle& o) {
  double r = o.radius;
  for (const Vec2& v : o.vertices) r = std::max(r, (v - o.center).norm());
  return r;
}

/// How far the footprint stays inside the bounds (m; negative when a corner is outside).
double margin_inside(const Bounds& b, const std::vector<Vec2>& corners) {
  double m = std::numeric_limits<double>::infinity();
  for (const Vec2& c : corners)
    m = std::min({m, c.x() - b.min.x(), b.max.x() - c.x(), c.y() - b.min.y(), b.max.y() - c.y()});
  return m;
}

/// Reports contiguous runs of one contact: the first moment, and the deepest amount. Each
/// sample is framed by begin_sample() and end_sample(); a contact not touched in between
/// has ended.
class ContactRuns {
 public:
  explicit ContactRuns(std::vector<PlanViolation>& out) : out_(out) {}
  void begin_sample() { ++stamp_; }
  /// One contact key in this sample: `depth` > 0 means touching; `at()` makes the
  /// violation reported for a new contact (called only then).
  template <class MakeViolation>
  void sample(std::size_t key, double depth, MakeViolation&& at) {
    if (depth <= 0.0) return;
    auto [it, fresh] = open_.try_emplace(key, Run{out_.size(), stamp_});
    if (fresh || it->second.stamp + 1 < stamp_) {  // a new contact
      it->second.violation = out_.size();
      out_.push_back(at());
      out_.back().amount = depth;
    } else {
      out_[it->second.violation].amount = std::max(out_[it->second.violation].amount, depth);
    }
    it->second.stamp = stamp_;
  }

 private:
  struct Run {
    std::size_t violation;  // index into out_
    std::size_t stamp;      // the last sample that touched it
  };
  std::vector<PlanViolation>& out_;
  std::map<std::size_t, Run> open_;
  std::size_t stamp_ = 0;
};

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

void check_footprints(const Scenario& scenario, const std::vector<SampledPlan>& plans,
                      const PlanCheckParams& params, std::vector<PlanViolation>& out) {
  std::vector<const SampledPlan*> cars;
  for (const SampledPlan& p : plans)
    if (!p.vehicle->model.point) cars.push_back(&p);
  if (cars.empty()) return;
  double end = 0.0, fastest = 0.0;
  for (const SampledPlan* p : cars) {
    end = std::max(end, p->trajectory->duration());
    fastest = std::max(fastest, fastest_point_speed(*p));
  }
  // No point of any footprint moves more than sample_spacing between samples.
  const double dt = fastest > 0.0 ? params.sample_spacing / fastest : end;
  const std::size_t samples = dt > 0.0 ? static_cast<std::size_t>(std::ceil(end / dt)) + 1 : 1;
  const double s = params.sample_spacing;
  const std::size_t n = cars.size();
  const std::vector<Obstacle>& obstacles = scenario.world.obstacles;
  ContactRuns pairs(out), walls(out), hits(out);
  std::vector<Pose> pose(n);
  std::vector<Vec2> centres(n);
  std::vector<std::vector<Vec2>> corners(n);
  double reach = 0.0;  // the largest bounding radius
  for (const SampledPlan* p : cars) reach = std::max(reach, p->vehicle->model.bounding_radius());
  ClosePairFinder finder;
  std::vector<IndexPair> close;
  for (std::size_t i = 0; i < samples; ++i) {
    const double t = std::min(static_cast<double>(i) * dt, end);
    pairs.begin_sample();
    walls.begin_sample();
    hits.begin_sample();
    for (std::size_t a = 0; a < n; ++a) {
      pose[a] = pose_at(*cars[a], t);
      centres[a] = pose[a].position();
      corners[a] = vehicle_footprint(cars[a]->vehicle->model, pose[a]);
    }
    // Candidate pairs: bounding circles (grown by the spacing) that meet.
    close.clear();
    finder.find_pairs(centres, 2.0 * reach + s, 2.0 * reach + s, close);
    for (const IndexPair& ab : close) {
      const std::size_t a = static_cast<std::size_t>(ab.first);
      const std::size_t b = static_cast<std::size_t>(ab.second);
      const double depth = s - convex_polygon_distance(corners[a], corners[b]);
      pairs.sample(a * n + b, depth, [&] {
        return PlanViolation{PlanViolationKind::vehicle_overlap,
                             {cars[a]->vehicle->name, cars[b]->vehicle->name},
                             -1,
                             t,
                             centres[a],
                             0.0};
      });
    }
    for (std::size_t a = 0; a < n; ++a) {
      const VehicleSpec& va = *cars[a]->vehicle;
      const double ra = va.model.bounding_radius();
      const auto at = [&](PlanViolationKind kind, int obstacle) {
        return PlanViolation{kind, {va.name}, obstacle, t, centres[a], 0.0};
      };
      for (std::size_t o = 0; o < obstacles.size(); ++o) {
        if (!((obstacles[o].center - centres[a]).norm() <
              ra + obstacle_reach(obstacles[o]) + 0.5 * s))
          continue;  // bounding circles apart: no contact, and none to end (ContactRuns)
        const double depth = 0.5 * s - polygon_obstacle_distance(corners[a], obstacles[o]);
        hits.sample(a * obstacles.size() + o, depth,
                    [&] { return at(PlanViolationKind::obstacle_overlap, static_cast<int>(o)); });
      }
      if (scenario.world.bounds)
        walls.sample(a, 0.5 * s - margin_inside(*scenario.world.bounds, corners[a]),
                     [&] { return at(PlanViolationKind::wall_overlap, -1); });
    }
  }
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
  check_footprints(scenario, plans, params, verdict.violations);
  return verdict;
}

}  // namespace fleetbed
