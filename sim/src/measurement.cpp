#include "measurement.h"

#include <algorithm>
#include <cmath>

namespace fleetbed::sim {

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
  order_.resize(n);
  for (size_t i = 0; i < n; ++i) order_[i] = static_cast<int>(i);
  radius_.resize(n);
  low_x_.resize(n);
  for (size_t i = 0; i < n; ++i) radius_[i] = scenario.vehicles[i].model.bounding_radius();
}

void SeparationMeter::add(const std::vector<Pose>& poses) {
  const size_t n = poses.size();
  if (n < 2) return;
  for (size_t i = 0; i < n; ++i) low_x_[i] = poses[i].x - radius_[i];
  // Insertion sort: the order barely changes between steps, so this is nearly linear.
  for (size_t i = 1; i < n; ++i) {
    const int v = order_[i];
    size_t j = i;
    while (j > 0 && low_x_[static_cast<size_t>(order_[j - 1])] > low_x_[static_cast<size_t>(v)]) {
      order_[j] = order_[j - 1];
      --j;
    }
    order_[j] = v;
  }
  for (size_t oi = 0; oi < n; ++oi) {
    const size_t i = static_cast<size_t>(order_[oi]);
    const double reach = poses[i].x + radius_[i] + minimum_;  // beyond it no pair can beat the minimum
    for (size_t oj = oi + 1; oj < n; ++oj) {
      const size_t j = static_cast<size_t>(order_[oj]);
      if (low_x_[j] >= reach) break;
      const double centre_gap = std::hypot(poses[i].x - poses[j].x, poses[i].y - poses[j].y) - radius_[i] - radius_[j];
      if (centre_gap >= minimum_) continue;  // bounding circles already farther apart
      const VehicleModel& mi = scenario_.vehicles[i].model;
      const VehicleModel& mj = scenario_.vehicles[j].model;
      const double d = convex_polygon_distance(
          rectangle_corners(poses[i].position(), poses[i].heading, mi.length, mi.width),
          rectangle_corners(poses[j].position(), poses[j].heading, mj.length, mj.width));
      minimum_ = std::min(minimum_, d);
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
  count = 0;
  worst_ratio = 0.0;
  if (model.point) return;
  const double kappa_max = model.max_curvature();
  const double r_min = model.min_turning_radius();
  for (double kappa : waypoint_curvatures(trajectory)) {
    if (std::abs(kappa) > kappa_max * (1.0 + 1e-9)) ++count;
    worst_ratio = std::max(worst_ratio, std::abs(kappa) * r_min);
  }
}

}  // namespace fleetbed::sim
