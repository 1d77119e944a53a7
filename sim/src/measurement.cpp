#include "measurement.h"

#include "fleetbed/plan_metrics.h"

#include <algorithm>
#include <cmath>

namespace fleetbed::sim {

namespace {
// m: the separation minimum is exact to this; it spares recomputing pairs that sit at the
// minimum and only move by rounding (a fleet driving in formation).
constexpr double kSeparationResolution = 1e-4;
}  // namespace

void TrackingAccumulator::add(const TrackerOutput& out, double t, double dt, double min_turning_radius) {
  if (out.arrived) {
    if (time_to_goal < 0.0) time_to_goal = t;
    return;
  }
  const double e = out.projection.distance;
  cross_track_sq_sum += e * e;
  ++cross_track_samples;
  cross_track_max = std::max(cross_track_max, e);
  schedule_error_max = std::max(schedule_error_max, std::abs(out.schedule_error));
  if (out.saturated) steer_saturation_s += dt;
  demanded_ratio_max = std::max(demanded_ratio_max, std::abs(out.curvature_demanded) * min_turning_radius);
}

SeparationMeter::SeparationMeter(const Scenario& scenario) : scenario_(scenario) {
  const size_t n = scenario.vehicles.size();
  radius_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    radius_[i] = scenario.vehicles[i].model.bounding_radius();
    largest_radius_ = std::max(largest_radius_, radius_[i]);
  }
  cell_x_.resize(n);
  cell_y_.resize(n);
  next_in_bucket_.resize(n);
  pairs_.resize(n);
  size_t buckets = 16;
  while (buckets < 2 * n) buckets *= 2;
  bucket_head_.resize(buckets);
}

void SeparationMeter::consider(const std::vector<Pose>& poses, size_t i, size_t j) {
  const Pose& a = poses[i];
  const Pose& b = poses[j];
  const Vec2 offset(a.x - b.x, a.y - b.y);
  // Bounding circles clearly farther apart, without a square root: |offset| exceeds
  // minimum + r_i + r_j by a relative 5e-10, far more than the rounding of the exact test
  // below, which therefore skips the pair too.
  const double reach = minimum_ + radius_[i] + radius_[j];
  if (reach > 0.0 && offset.squaredNorm() > reach * reach * (1.0 + 1e-9)) return;
  if (offset.norm() - radius_[i] - radius_[j] >= minimum_) return;  // bounding circles farther apart
  auto& records = pairs_[i];
  auto found = std::lower_bound(records.begin(), records.end(), j,
                                [](const std::pair<size_t, PairRecord>& e, size_t key) { return e.first < key; });
  const bool known = found != records.end() && found->first == j;
  if (known) {
    const PairRecord& r = found->second;
    const double shrink = (offset - r.offset).norm() + radius_[i] * std::abs(wrap_angle(a.heading - r.heading_i)) +
                          radius_[j] * std::abs(wrap_angle(b.heading - r.heading_j));
    // Cannot have come closer than the minimum (to within the resolution).
    if (r.distance - shrink >= minimum_ - kSeparationResolution) return;
  }
  const VehicleModel& mi = scenario_.vehicles[i].model;
  const VehicleModel& mj = scenario_.vehicles[j].model;
  footprint_a_ = rectangle_corners(a.position(), a.heading, mi.length, mi.width);
  footprint_b_ = rectangle_corners(b.position(), b.heading, mj.length, mj.width);
  PairRecord record;
  record.distance = convex_polygon_distance(footprint_a_, footprint_b_);
  record.offset = offset;
  record.heading_i = a.heading;
  record.heading_j = b.heading;
  if (known)
    found->second = record;
  else
    records.insert(found, {j, record});
  minimum_ = std::min(minimum_, record.distance);
}

void SeparationMeter::add(const std::vector<Pose>& poses) {
  const size_t n = poses.size();
  if (n < 2) return;
  if (!std::isfinite(minimum_)) {  // first step: every pair
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j) consider(poses, i, j);
    return;
  }
  // Pairs that can beat the minimum have centres closer than 2 r_max + minimum: they lie in
  // the same or neighbouring cells of a grid of that size. Cells are hashed into buckets.
  const double cell = 2.0 * largest_radius_ + std::max(minimum_, 0.0) + 1e-9;
  const size_t mask = bucket_head_.size() - 1;
  auto bucket_of = [mask](long long cx, long long cy) {
    const unsigned long long h = static_cast<unsigned long long>(cx) * 0x9E3779B97F4A7C15ull ^
                                 static_cast<unsigned long long>(cy) * 0xC2B2AE3D27D4EB4Full;
    return static_cast<size_t>((h ^ (h >> 29)) & mask);
  };
  std::fill(bucket_head_.begin(), bucket_head_.end(), -1);
  for (size_t i = 0; i < n; ++i) {
    cell_x_[i] = static_cast<long long>(std::floor(poses[i].x / cell));
    cell_y_[i] = static_cast<long long>(std::floor(poses[i].y / cell));
    const size_t b = bucket_of(cell_x_[i], cell_y_[i]);
    next_in_bucket_[i] = bucket_head_[b];
    bucket_head_[b] = static_cast<int>(i);
  }
  for (size_t i = 0; i < n; ++i) {
    for (long long dx = -1; dx <= 1; ++dx) {
      for (long long dy = -1; dy <= 1; ++dy) {
        const long long cx = cell_x_[i] + dx, cy = cell_y_[i] + dy;
        // A bucket lists its vehicles by falling index (each was put at its head): past the
        // first j <= i there is no pair left that this i has to count.
        for (int k = bucket_head_[bucket_of(cx, cy)]; k > static_cast<int>(i); k = next_in_bucket_[static_cast<size_t>(k)]) {
          const size_t j = static_cast<size_t>(k);
          if (cell_x_[j] != cx || cell_y_[j] != cy) continue;  // other cells sharing the bucket
          consider(poses, i, j);
        }
      }
    }
  }
}

ClearanceMeter::ClearanceMeter(const Scenario& scenario) : scenario_(scenario) {
  for (const Obstacle& o : scenario.world.obstacles) {
    Bounds box{o.center - Vec2::Constant(o.radius), o.center + Vec2::Constant(o.radius)};
    for (const Vec2& p : o.vertices) {
      box.min = box.min.cwiseMin(p);
      box.max = box.max.cwiseMax(p);
    }
    obstacle_box_.push_back(box);
  }
}

void ClearanceMeter::add(const std::vector<Pose>& poses) {
  const auto& obstacles = scenario_.world.obstacles;
  if (obstacles.empty()) return;
  for (size_t i = 0; i < poses.size(); ++i) {
    const VehicleModel& m = scenario_.vehicles[i].model;
    const Vec2 centre = poses[i].position();
    const double r = m.bounding_radius();
    bool have_footprint = false;
    for (size_t k = 0; k < obstacles.size(); ++k) {
      // Distance from the vehicle's bounding circle to the obstacle's bounding box.
      const Bounds& box = obstacle_box_[k];
      const Vec2 outside = (box.min - centre).cwiseMax(centre - box.max).cwiseMax(Vec2::Zero());
      if (outside.norm() - r >= minimum_) continue;
      if (!have_footprint) {
        footprint_ = rectangle_corners(centre, poses[i].heading, m.length, m.width);
        have_footprint = true;
      }
      minimum_ = std::min(minimum_, polygon_obstacle_distance(footprint_, obstacles[k]));
    }
  }
}

void plan_curvature_violations(const Trajectory& trajectory, const VehicleModel& model, int& count, double& worst_ratio) {
  const PlanVehicleMetrics m = plan_curvature_metrics(trajectory, model);
  count = m.violations;
  worst_ratio = m.worst_violation;
}

}  // namespace fleetbed::sim
