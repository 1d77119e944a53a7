#include "measurement.h"

#include "fleetbed/core/vehicle_model.h"
#include "fleetbed/plan/plan_metrics.h"

#include <algorithm>
#include <cmath>

namespace fleetbed::sim {

namespace {
// m: the separation minimum is exact to this; it spares recomputing pairs that sit at the
// minimum and only move by rounding (a fleet driving in formation).
constexpr double kSeparationResolution = 1e-4;
}  // namespace

SeparationMeter::SeparationMeter(const Scenario& scenario) : scenario_(scenario) {
  const size_t n = scenario.vehicles.size();
  radius_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    radius_[i] = scenario.vehicles[i].model.bounding_radius();
    largest_radius_ = std::max(largest_radius_, radius_[i]);
  }
  anchor_.resize(n);
}

void SeparationMeter::consider(const std::vector<Pose>& poses, Candidate& c) {
  const Pose& a = poses[c.i];
  const Pose& b = poses[c.j];
  const double ri = radius_[c.i];
  const double rj = radius_[c.j];
  const Vec2 offset(a.x - b.x, a.y - b.y);
  // Bounding circles at least the minimum apart (|offset| >= minimum + r_i + r_j, compared
  // squared): the footprints cannot beat the minimum.
  const double reach = minimum_ + ri + rj;
  if (reach > 0.0 && offset.squaredNorm() >= reach * reach) return;
  if (c.known) {
    const double shrink = (offset - c.offset).norm() +
                          ri * std::abs(wrap_angle(a.heading - c.heading_i)) +
                          rj * std::abs(wrap_angle(b.heading - c.heading_j));
    // Cannot have come closer than the minimum (to within the resolution).
    if (c.distance - shrink >= minimum_ - kSeparationResolution) return;
  }
  const VehicleModel& mi = scenario_.vehicles[c.i].model;
  const VehicleModel& mj = scenario_.vehicles[c.j].model;
  footprint_a_ = vehicle_footprint(mi, a);
  footprint_b_ = vehicle_footprint(mj, b);
  c.known = true;
  c.distance = convex_polygon_distance(footprint_a_, footprint_b_);
  c.offset = offset;
  c.heading_i = a.heading;
  c.heading_j = b.heading;
  minimum_ = std::min(minimum_, c.distance);
}

bool SeparationMeter::list_expired(const std::vector<Pose>& poses) const {
  const double limit2 = 0.25 * kSkin * kSkin;
  for (size_t i = 0; i < poses.size(); ++i) {
    const double dx = poses[i].x - anchor_[i].x();
    const double dy = poses[i].y - anchor_[i].y();
    if (dx * dx + dy * dy > limit2) return true;
  }
  return false;
}

void SeparationMeter::rebuild(const std::vector<Pose>& poses) {
  ++rebuilds_;
  const size_t n = poses.size();
  // Pairs closer than r_i + r_j + minimum + skin are closer than 2 r_max + minimum + skin:
  // the grid's search for those, then each pair against its own limit.
  const double reach = std::max(minimum_, 0.0) + kSkin;
  for (size_t i = 0; i < n; ++i) anchor_[i] = poses[i].position();
  pairs_.clear();
  const double cutoff = 2.0 * largest_radius_ + reach;
  close_pairs_.find_pairs(anchor_, cutoff, cutoff, pairs_);
  previous_.swap(candidates_);
  candidates_.clear();
  size_t old = 0;  // walks previous_ (sorted by (i, j)) to carry the records over
  for (const IndexPair& pair : pairs_) {  // sorted by (i, j)
    const size_t i = static_cast<size_t>(pair.first);
    const size_t j = static_cast<size_t>(pair.second);
    const double limit = radius_[i] + radius_[j] + reach;
    if ((anchor_[i] - anchor_[j]).squaredNorm() >= limit * limit) continue;
    Candidate c;
    c.i = static_cast<unsigned>(i);
    c.j = static_cast<unsigned>(j);
    while (old < previous_.size() &&
           (previous_[old].i < c.i || (previous_[old].i == c.i && previous_[old].j < c.j)))
      ++old;
    if (old < previous_.size() && previous_[old].i == c.i && previous_[old].j == c.j)
      c = previous_[old];
    candidates_.push_back(c);
  }
}

void SeparationMeter::add(const std::vector<Pose>& poses) {
  const size_t n = poses.size();
  if (n < 2) return;
  if (!std::isfinite(minimum_)) {  // first step: every pair, then the first list
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j) {
        Candidate c;
        c.i = static_cast<unsigned>(i);
        c.j = static_cast<unsigned>(j);
        consider(poses, c);
      }
    rebuild(poses);
    return;
  }
  if (list_expired(poses)) rebuild(poses);
  for (Candidate& c : candidates_) consider(poses, c);
}

ClearanceMeter::ClearanceMeter(const Scenario& scenario) : scenario_(scenario) {
  const auto& obstacles = scenario.world.obstacles;
  if (obstacles.empty()) return;
  Bounds all{Vec2::Constant(std::numeric_limits<double>::infinity()),
             Vec2::Constant(-std::numeric_limits<double>::infinity())};
  double extent_sum = 0.0;
  for (const Obstacle& o : obstacles) {
    Bounds box{o.center - Vec2::Constant(o.radius), o.center + Vec2::Constant(o.radius)};
    for (const Vec2& p : o.vertices) {
      box.min = box.min.cwiseMin(p);
      box.max = box.max.cwiseMax(p);
    }
    obstacle_box_.push_back(box);
    all.min = all.min.cwiseMin(box.min);
    all.max = all.max.cwiseMax(box.max);
    extent_sum += (box.max - box.min).maxCoeff();
  }
  // Cells about the size of a typical obstacle (an obstacle then sits in a few), and no
  // more than about 64 per obstacle over the whole grid.
  const Vec2 size = (all.max - all.min).cwiseMax(Vec2::Constant(1e-6));
  double cell = std::max(extent_sum / static_cast<double>(obstacles.size()), 1e-3);
  const double most_cells = 64.0 * static_cast<double>(obstacles.size()) + 16.0;
  if (size.x() / cell * (size.y() / cell) > most_cells)
    cell = std::sqrt(size.x() * size.y() / most_cells);
  grid_ = UniformGrid::covering(all, cell);
  std::vector<GridCellRange> ranges(obstacle_box_.size());
  for (size_t k = 0; k < obstacle_box_.size(); ++k)
    grid_.cells_overlapping(obstacle_box_[k], ranges[k]);
  cell_obstacles_.build(grid_, ranges);
  seen_.assign(obstacles.size(), 0);
}

void ClearanceMeter::consider(const Pose& pose, const VehicleModel& m, size_t k,
                              bool& have_footprint) {
  // Distance from the vehicle's bounding circle to the obstacle's bounding box: a lower
  // bound on the footprint's distance while it is positive. (Not once the circle reaches
  // the box: the footprint may then lie deep inside the obstacle, whatever its radius.)
  const Vec2 centre = pose.position();
  const Bounds& box = obstacle_box_[k];
  const Vec2 outside = (box.min - centre).cwiseMax(centre - box.max).cwiseMax(Vec2::Zero());
  const double bound = outside.norm() - m.bounding_radius();
  if (bound > 0.0 && bound >= minimum_) return;
  if (!have_footprint) {
    footprint_ = vehicle_footprint(m, pose);
    have_footprint = true;
  }
  minimum_ =
      std::min(minimum_, polygon_obstacle_distance(footprint_, scenario_.world.obstacles[k]));
}

void ClearanceMeter::add(const std::vector<Pose>& poses) {
  if (obstacle_box_.empty()) return;
  for (size_t i = 0; i < poses.size(); ++i) {
    const VehicleModel& m = scenario_.vehicles[i].model;
    const Vec2 centre = poses[i].position();
    // Boxes farther than reach from the centre cannot beat the minimum, nor overlap (the
    // test in consider()); a square of that half-width holds every nearer one.
    const double reach = m.bounding_radius() + std::max(minimum_, 0.0);
    GridCellRange cells{0, grid_.columns - 1, 0, grid_.rows - 1};
    if (std::isfinite(reach) &&
        !grid_.cells_overlapping(
            Bounds{centre - Vec2::Constant(reach), centre + Vec2::Constant(reach)}, cells))
      continue;           // the square misses the grid, so every box
    if (++query_ == 0) {  // the stamp wrapped around: forget every visit
      std::fill(seen_.begin(), seen_.end(), 0u);
      query_ = 1;
    }
    bool have_footprint = false;
    for (int y = cells.y0; y <= cells.y1; ++y)
      for (int x = cells.x0; x <= cells.x1; ++x) {
        const size_t c = grid_.index(x, y);
        for (const int* k = cell_obstacles_.begin(c); k != cell_obstacles_.end(c); ++k) {
          if (seen_[static_cast<size_t>(*k)] == query_) continue;
          seen_[static_cast<size_t>(*k)] = query_;
          consider(poses[i], m, static_cast<size_t>(*k), have_footprint);
        }
      }
  }
}

int collisions_of(const std::vector<CollisionEvent>& collisions, const std::string& vehicle) {
  return static_cast<int>(
      std::count_if(collisions.begin(), collisions.end(),
                    [&](const CollisionEvent& c) { return c.a == vehicle || c.b == vehicle; }));
}

VehicleOutcome vehicle_outcome(const VehicleSpec& vehicle, const TrackerParams& tracker,
                               const Pose& final_pose, double final_speed, bool reached_goal,
                               int collisions, bool run_completed) {
  VehicleOutcome o;
  o.goal_distance = (final_pose.position() - vehicle.goal.position()).norm();
  o.heading_error = std::abs(wrap_angle(vehicle.goal.heading - final_pose.heading));
  o.final_speed = std::abs(final_speed);
  o.at_rest = o.final_speed < kRestingSpeed;
  o.collisions = collisions;
  if (!run_completed) o.failures.push_back(VehicleFailure::run_failed);
  if (collisions > 0) o.failures.push_back(VehicleFailure::collision);
  if (!reached_goal) {
    o.failures.push_back(VehicleFailure::timeout);
    return o;  // not at its goal: whether it rests or how it faces says nothing more
  }
  if (!(o.goal_distance <= tracker.goal_tolerance)) o.failures.push_back(VehicleFailure::off_goal);
  if (!o.at_rest) o.failures.push_back(VehicleFailure::moving);
  if (!(o.heading_error <= tracker.heading_tolerance))
    o.failures.push_back(VehicleFailure::heading);
  return o;
}

void plan_curvature_violations(const Trajectory& trajectory, const VehicleModel& model, int& count,
                               double& worst_ratio) {
  const PlanVehicleMetrics m = plan_curvature_metrics(trajectory, model);
  count = m.violations;
  worst_ratio = m.worst_violation;
}

}  // namespace fleetbed::sim
