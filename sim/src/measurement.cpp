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
  cell_x_.resize(n);
  cell_y_.resize(n);
  next_in_bucket_.resize(n);
  size_t buckets = 16;
  while (buckets < 2 * n) buckets *= 2;
  bucket_head_.resize(buckets);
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
    const double shrink = (offset - c.offset).norm() + ri * std::abs(wrap_angle(a.heading - c.heading_i)) +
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
  // Pairs closer than r_i + r_j + minimum + skin lie in the same or neighbouring cells of a
  // grid of 2 r_max + minimum + skin. Cells are hashed into buckets.
  const double reach = std::max(minimum_, 0.0) + kSkin;
  const double cell = 2.0 * largest_radius_ + reach + 1e-9;
  const size_t mask = bucket_head_.size() - 1;
  auto bucket_of = [mask](long long cx, long long cy) {
    const unsigned long long h = static_cast<unsigned long long>(cx) * 0x9E3779B97F4A7C15ull ^
                                 static_cast<unsigned long long>(cy) * 0xC2B2AE3D27D4EB4Full;
    return static_cast<size_t>((h ^ (h >> 29)) & mask);
  };
  std::fill(bucket_head_.begin(), bucket_head_.end(), -1);
  for (size_t i = 0; i < n; ++i) {
    anchor_[i] = poses[i].position();
    cell_x_[i] = static_cast<long long>(std::floor(poses[i].x / cell));
    cell_y_[i] = static_cast<long long>(std::floor(poses[i].y / cell));
    const size_t b = bucket_of(cell_x_[i], cell_y_[i]);
    next_in_bucket_[i] = bucket_head_[b];
    bucket_head_[b] = static_cast<int>(i);
  }
  previous_.swap(candidates_);
  candidates_.clear();
  size_t old = 0;  // walks previous_ (sorted by (i, j)) to carry the records over
  for (size_t i = 0; i < n; ++i) {
    const size_t first = candidates_.size();
    for (long long dx = -1; dx <= 1; ++dx) {
      for (long long dy = -1; dy <= 1; ++dy) {
        const long long cx = cell_x_[i] + dx, cy = cell_y_[i] + dy;
        // A bucket lists its vehicles by falling index (each was put at its head): past the
        // first j <= i there is no pair left that this i has to list.
        for (int k = bucket_head_[bucket_of(cx, cy)]; k > static_cast<int>(i); k = next_in_bucket_[static_cast<size_t>(k)]) {
          const size_t j = static_cast<size_t>(k);
          if (cell_x_[j] != cx || cell_y_[j] != cy) continue;  // other cells sharing the bucket
          const double limit = radius_[i] + radius_[j] + reach;
          if ((anchor_[i] - anchor_[j]).squaredNorm() >= limit * limit) continue;
          Candidate c;
          c.i = static_cast<unsigned>(i);
          c.j = static_cast<unsigned>(j);
          candidates_.push_back(c);
        }
      }
    }
    std::sort(candidates_.begin() + static_cast<std::ptrdiff_t>(first), candidates_.end(),
              [](const Candidate& a, const Candidate& b) { return a.j < b.j; });
    for (auto c = candidates_.begin() + static_cast<std::ptrdiff_t>(first); c != candidates_.end(); ++c) {
      while (old < previous_.size() && (previous_[old].i < c->i || (previous_[old].i == c->i && previous_[old].j < c->j)))
        ++old;
      if (old < previous_.size() && previous_[old].i == c->i && previous_[old].j == c->j) *c = previous_[old];
    }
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
  cell_ = std::max(extent_sum / static_cast<double>(obstacles.size()), 1e-3);
  const double most_cells = 64.0 * static_cast<double>(obstacles.size()) + 16.0;
  if (size.x() / cell_ * (size.y() / cell_) > most_cells) cell_ = std::sqrt(size.x() * size.y() / most_cells);
  origin_ = all.min;
  columns_ = std::max(1L, static_cast<long>(std::ceil(size.x() / cell_)));
  rows_ = std::max(1L, static_cast<long>(std::ceil(size.y() / cell_)));
  // Counting sort of (cell, obstacle) pairs: counts, prefix sums, fill.
  cell_start_.assign(static_cast<size_t>(columns_ * rows_) + 1, 0);
  for (const Bounds& b : obstacle_box_) {
    long x0, x1, y0, y1;
    cells_of(b, x0, x1, y0, y1);
    for (long y = y0; y <= y1; ++y)
      for (long x = x0; x <= x1; ++x) ++cell_start_[static_cast<size_t>(y * columns_ + x) + 1];
  }
  for (size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  cell_obstacles_.resize(cell_start_.back());
  std::vector<size_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (size_t k = 0; k < obstacle_box_.size(); ++k) {
    long x0, x1, y0, y1;
    cells_of(obstacle_box_[k], x0, x1, y0, y1);
    for (long y = y0; y <= y1; ++y)
      for (long x = x0; x <= x1; ++x) cell_obstacles_[fill[static_cast<size_t>(y * columns_ + x)]++] = static_cast<unsigned>(k);
  }
  seen_.assign(obstacles.size(), 0);
}

bool ClearanceMeter::cells_of(const Bounds& b, long& x0, long& x1, long& y0, long& y1) const {
  // In doubles until clamped: a far-away square must not overflow a long.
  const double fx0 = std::floor((b.min.x() - origin_.x()) / cell_);
  const double fx1 = std::floor((b.max.x() - origin_.x()) / cell_);
  const double fy0 = std::floor((b.min.y() - origin_.y()) / cell_);
  const double fy1 = std::floor((b.max.y() - origin_.y()) / cell_);
  if (fx1 < 0.0 || fy1 < 0.0 || fx0 >= static_cast<double>(columns_) || fy0 >= static_cast<double>(rows_)) return false;
  x0 = static_cast<long>(std::max(fx0, 0.0));
  x1 = static_cast<long>(std::min(fx1, static_cast<double>(columns_ - 1)));
  y0 = static_cast<long>(std::max(fy0, 0.0));
  y1 = static_cast<long>(std::min(fy1, static_cast<double>(rows_ - 1)));
  return true;
}

void ClearanceMeter::consider(const Pose& pose, const VehicleModel& m, size_t k, bool& have_footprint) {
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
  minimum_ = std::min(minimum_, polygon_obstacle_distance(footprint_, scenario_.world.obstacles[k]));
}

void ClearanceMeter::add(const std::vector<Pose>& poses) {
  if (obstacle_box_.empty()) return;
  for (size_t i = 0; i < poses.size(); ++i) {
    const VehicleModel& m = scenario_.vehicles[i].model;
    const Vec2 centre = poses[i].position();
    // Boxes farther than reach from the centre cannot beat the minimum, nor overlap (the
    // test in consider()); a square of that half-width holds every nearer one.
    const double reach = m.bounding_radius() + std::max(minimum_, 0.0);
    long x0 = 0, x1 = columns_ - 1, y0 = 0, y1 = rows_ - 1;
    if (std::isfinite(reach) &&
        !cells_of(Bounds{centre - Vec2::Constant(reach), centre + Vec2::Constant(reach)}, x0, x1, y0, y1))
      continue;  // the square misses the grid, so every box
    if (++query_ == 0) {  // the stamp wrapped around: forget every visit
      std::fill(seen_.begin(), seen_.end(), 0u);
      query_ = 1;
    }
    bool have_footprint = false;
    for (long y = y0; y <= y1; ++y)
      for (long x = x0; x <= x1; ++x) {
        const size_t c = static_cast<size_t>(y * columns_ + x);
        for (size_t e = cell_start_[c]; e < cell_start_[c + 1]; ++e) {
          const unsigned k = cell_obstacles_[e];
          if (seen_[k] == query_) continue;
          seen_[k] = query_;
          consider(poses[i], m, k, have_footprint);
        }
      }
  }
}

void plan_curvature_violations(const Trajectory& trajectory, const VehicleModel& model, int& count, double& worst_ratio) {
  const PlanVehicleMetrics m = plan_curvature_metrics(trajectory, model);
  count = m.violations;
  worst_ratio = m.worst_violation;
}

}  // namespace fleetbed::sim
