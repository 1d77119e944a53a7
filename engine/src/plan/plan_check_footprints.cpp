// The plan checker's continuous footprint test (plan_check.h): samples the plans in time so
// that no footprint point moves more than sample_spacing between two samples, and decides
// each near miss between samples by bisection.
#include "plan/plan_check_sampled.h"

#include "plan/lowest_gap.h"

#include "fleetbed/core/physics_limits.h"
#include "fleetbed/core/uniform_grid.h"
#include "fleetbed/core/vehicle_model.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace fleetbed::check {
namespace {

using gap::lowest_gap;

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

/// Reports contiguous runs of one contact: the first moment, and the deepest amount. Each
/// sample is framed by begin_sample(); a contact not touched in the sample after its last
/// has ended.
class ContactRuns {
 public:
  explicit ContactRuns(std::vector<PlanViolation>& out) : out_(out) {}
  void begin_sample() { ++stamp_; }
  /// One contact key touching in this sample, `depth` (m) deep; `at()` makes the violation
  /// reported for a new contact (called only then).
  template <class MakeViolation>
  void touch(std::size_t key, double depth, MakeViolation&& at) {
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

}  // namespace

void check_footprints(const Scenario& scenario, const std::vector<SampledPlan>& plans,
                      const PlanCheckParams& params, std::vector<PlanViolation>& out) {
  std::vector<const SampledPlan*> cars;
  for (const SampledPlan& p : plans)
    if (!p.vehicle->model.point) cars.push_back(&p);
  if (cars.empty()) return;
  const std::size_t n = cars.size();
  double end = 0.0, fastest = 0.0, reach = 0.0;
  std::vector<double> rate(n);  // m/s, the fastest point of each car
  for (std::size_t a = 0; a < n; ++a) {
    end = std::max(end, cars[a]->trajectory->duration());
    rate[a] = fastest_point_speed(*cars[a]);
    fastest = std::max(fastest, rate[a]);
    reach = std::max(reach, cars[a]->vehicle->model.bounding_radius());
  }
  // No point of any footprint moves more than sample_spacing between samples.
  const double dt = fastest > 0.0 ? params.sample_spacing / fastest : end;
  const std::size_t samples = dt > 0.0 ? static_cast<std::size_t>(std::ceil(end / dt)) + 1 : 1;
  const double s = params.sample_spacing;
  const std::vector<Obstacle>& obstacles = scenario.world.obstacles;
  const std::optional<Bounds>& bounds = scenario.world.bounds;
  const auto footprint = [&](std::size_t a, double t) {
    return vehicle_footprint(cars[a]->vehicle->model, pose_at(*cars[a], t));
  };
  const auto time_of = [&](std::size_t i) { return std::min(static_cast<double>(i) * dt, end); };

  // A sample at t_i (gap g there, changing at most `r` m/s) touches when g is not positive or
  // either interval to a neighbouring sample may reach 0; it can only when g < r dt / 2.
  // Returns the depth of the contact (the contact distance's excess over the lowest gap),
  // or a negative number when there is none.
  const auto depth = [&](std::size_t i, double g, double r, const auto& gap) {
    if (g > 0.0 && g >= 0.5 * r * dt) return -1.0;
    const double t = time_of(i);
    double low = g;
    if (low > 0.0 && i > 0)
      low = std::min(low, lowest_gap(gap, time_of(i - 1), gap(time_of(i - 1)), t, g, r));
    if (low > 0.0 && i + 1 < samples)
      low = std::min(low, lowest_gap(gap, t, g, time_of(i + 1), gap(time_of(i + 1)), r));
    return low > 0.0 ? -1.0 : -low;
  };

  ContactRuns pairs(out), walls(out), hits(out);
  std::vector<Pose> pose(n);
  std::vector<Vec2> centres(n);
  std::vector<std::vector<Vec2>> corners(n);
  ClosePairFinder finder;
  std::vector<IndexPair> close;
  for (std::size_t i = 0; i < samples; ++i) {
    const double t = time_of(i);
    pairs.begin_sample();
    walls.begin_sample();
    hits.begin_sample();
    for (std::size_t a = 0; a < n; ++a) {
      pose[a] = pose_at(*cars[a], t);
      centres[a] = pose[a].position();
      corners[a] = vehicle_footprint(cars[a]->vehicle->model, pose[a]);
    }
    // Candidate pairs: bounding circles that may come within contact before the next sample.
    const double pair_reach = 2.0 * reach + s + physics::kCarCarContactDistance;
    close.clear();
    finder.find_pairs(centres, pair_reach, pair_reach, close);
    for (const IndexPair& ab : close) {
      const std::size_t a = static_cast<std::size_t>(ab.first);
      const std::size_t b = static_cast<std::size_t>(ab.second);
      const auto gap = [&](double at) {
        return convex_polygon_distance(footprint(a, at), footprint(b, at)) -
               physics::kCarCarContactDistance;
      };
      const double d = depth(
          i, convex_polygon_distance(corners[a], corners[b]) - physics::kCarCarContactDistance,
          rate[a] + rate[b], gap);
      if (d < 0.0) continue;
      pairs.touch(a * n + b, d, [&] {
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
        const double contact = physics::car_obstacle_contact_distance(obstacles[o]);
        if (!((obstacles[o].center - centres[a]).norm() <
              ra + obstacle_reach(obstacles[o]) + contact + 0.5 * s))
          continue;  // bounding circles apart: no contact, and none to end (ContactRuns)
        const auto gap = [&](double at_t) {
          return polygon_obstacle_distance(footprint(a, at_t), obstacles[o]) - contact;
        };
        const double d =
            depth(i, polygon_obstacle_distance(corners[a], obstacles[o]) - contact, rate[a], gap);
        if (d >= 0.0)
          hits.touch(a * obstacles.size() + o, d,
                     [&] { return at(PlanViolationKind::obstacle_overlap, static_cast<int>(o)); });
      }
      if (bounds) {
        const auto gap = [&](double at_t) {
          return margin_inside(*bounds, footprint(a, at_t)) - physics::kCarWallContactDistance;
        };
        const double d = depth(
            i, margin_inside(*bounds, corners[a]) - physics::kCarWallContactDistance, rate[a], gap);
        if (d >= 0.0) walls.touch(a, d, [&] { return at(PlanViolationKind::wall_overlap, -1); });
      }
    }
  }
}

}  // namespace fleetbed::check
