#include "plan/search_space.h"

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace fleetbed::search {

namespace ob = ompl::base;

double centre_turning_radius(const VehicleModel& model, double rear_factor) {
  return std::hypot(rear_factor * model.min_turning_radius(), 0.5 * model.wheelbase);
}

// CarCurves --------------------------------------------------------------------------------

struct CarCurves::Impl {
  double radius = 1.0;
  bool reverse = true;
  std::shared_ptr<ob::ReedsSheppStateSpace> reeds_shepp;
  std::shared_ptr<ob::DubinsStateSpace> dubins;
  ob::State* a = nullptr;
  ob::State* b = nullptr;

  ob::StateSpace& space() const {
    return reverse ? static_cast<ob::StateSpace&>(*reeds_shepp)
                   : static_cast<ob::StateSpace&>(*dubins);
  }
  void set(const Pose& from, const Pose& to) const {
    auto* sa = a->as<ob::SE2StateSpace::StateType>();
    auto* sb = b->as<ob::SE2StateSpace::StateType>();
    sa->setXY(from.x, from.y);
    sa->setYaw(from.heading);
    sb->setXY(to.x, to.y);
    sb->setYaw(to.heading);
  }
};

CarCurves::CarCurves(double radius, bool allow_reverse) : impl_(std::make_unique<Impl>()) {
  impl_->radius = radius;
  impl_->reverse = allow_reverse;
  impl_->reeds_shepp = std::make_shared<ob::ReedsSheppStateSpace>(radius);
  impl_->dubins = std::make_shared<ob::DubinsStateSpace>(radius);
  impl_->a = impl_->space().allocState();
  impl_->b = impl_->space().allocState();
}

CarCurves::~CarCurves() {
  impl_->space().freeState(impl_->a);
  impl_->space().freeState(impl_->b);
}

double CarCurves::distance(const Pose& a, const Pose& b) const {
  impl_->set(a, b);
  return impl_->space().distance(impl_->a, impl_->b);
}

std::vector<CurvePiece> CarCurves::shortest(const Pose& a, const Pose& b) const {
  impl_->set(a, b);
  const double rho = impl_->radius;
  std::vector<CurvePiece> pieces;
  auto add = [&](double kappa, double length) {
    if (std::abs(length) > 1e-12) pieces.push_back({kappa, length});
  };
  if (impl_->reverse) {
    using RS = ob::ReedsSheppStateSpace;
    const RS::ReedsSheppPath path = impl_->reeds_shepp->reedsShepp(impl_->a, impl_->b);
    for (int i = 0; i < 5 && path.type_[i] != RS::RS_NOP; ++i) {
      const double kappa = path.type_[i] == RS::RS_LEFT    ? 1.0 / rho
                           : path.type_[i] == RS::RS_RIGHT ? -1.0 / rho
                                                           : 0.0;
      add(kappa, rho * path.length_[i]);
    }
  } else {
    using D = ob::DubinsStateSpace;
    const D::DubinsPath path = impl_->dubins->dubins(impl_->a, impl_->b);
    for (int i = 0; i < 3; ++i) {
      const double kappa = path.type_[i] == D::DUBINS_LEFT    ? 1.0 / rho
                           : path.type_[i] == D::DUBINS_RIGHT ? -1.0 / rho
                                                              : 0.0;
      add(kappa, rho * path.length_[i]);
    }
  }
  return pieces;
}

// Reservation -------------------------------------------------------------------------------

void Reservation::index() {
  bound = model.bounding_radius();
  block_centre.clear();
  block_radius.clear();
  for (std::size_t b = 0; b * kReservationBlock < poses.size(); ++b) {
    const std::size_t end = std::min(poses.size(), (b + 1) * kReservationBlock);
    Bounds box{poses[b * kReservationBlock].position(), poses[b * kReservationBlock].position()};
    for (std::size_t k = b * kReservationBlock; k < end; ++k) {
      box.min = box.min.cwiseMin(poses[k].position());
      box.max = box.max.cwiseMax(poses[k].position());
    }
    block_centre.push_back(0.5 * (box.min + box.max));
    block_radius.push_back(0.5 * (box.max - box.min).norm() + bound);
  }
}

// CollisionWorld ----------------------------------------------------------------------------

namespace {

double obstacle_reach(const Obstacle& o) {
  if (o.kind == ShapeKind::circle) return o.radius;
  double reach = 0.0;
  for (const Vec2& v : o.vertices) reach = std::max(reach, (v - o.center).norm());
  return reach;
}

}  // namespace

CollisionWorld::CollisionWorld(const World& world, const Bounds& area, const VehicleModel& model,
                               std::vector<Obstacle> extra, double obstacle_clearance,
                               double vehicle_clearance)
    : model_(model),
      bound_(model.bounding_radius()),
      obstacle_clearance_(obstacle_clearance),
      vehicle_clearance_(vehicle_clearance),
      obstacles_(world.obstacles),
      walls_(world.bounds),
      area_(area) {
  obstacles_.insert(obstacles_.end(), extra.begin(), extra.end());
  grid_ = UniformGrid::covering(area_, std::max(1.0, bound_));
  std::vector<GridCellRange> ranges(obstacles_.size());
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    obstacle_reach_.push_back(obstacle_reach(obstacles_[i]));
    const double grow = obstacle_reach_[i] + bound_ + obstacle_clearance_;
    const Bounds box{obstacles_[i].center - Vec2(grow, grow),
                     obstacles_[i].center + Vec2(grow, grow)};
    grid_.cells_overlapping(box, ranges[i]);
  }
  lists_.build(grid_, ranges);
}

bool CollisionWorld::static_free(const Pose& pose) const {
  const std::vector<Vec2> footprint = vehicle_footprint(model_, pose);
  if (walls_) {
    for (const Vec2& c : footprint)
      if (c.x() < walls_->min.x() + obstacle_clearance_ ||
          c.x() > walls_->max.x() - obstacle_clearance_ ||
          c.y() < walls_->min.y() + obstacle_clearance_ ||
          c.y() > walls_->max.y() - obstacle_clearance_)
        return false;
  }
  const auto [cx, cy] = grid_.cell_of(pose.position());
  const std::size_t cell = grid_.index(cx, cy);
  for (const int* i = lists_.begin(cell); i != lists_.end(cell); ++i) {
    const Obstacle& o = obstacles_[static_cast<std::size_t>(*i)];
    const double gap = (o.center - pose.position()).norm() - obstacle_reach_[*i] - bound_;
    if (gap >= obstacle_clearance_) continue;
    if (polygon_obstacle_distance(footprint, o) < obstacle_clearance_) return false;
  }
  return true;
}

double CollisionWorld::point_clearance(const Vec2& p, double reach) const {
  double best = reach;
  if (walls_)
    best = std::min({best, p.x() - walls_->min.x(), walls_->max.x() - p.x(),
                     p.y() - walls_->min.y(), walls_->max.y() - p.y()});
  const auto [cx, cy] = grid_.cell_of(p);
  const std::size_t cell = grid_.index(cx, cy);
  for (const int* i = lists_.begin(cell); i != lists_.end(cell); ++i)
    best = std::min(best, signed_distance(obstacles_[static_cast<std::size_t>(*i)], p).value);
  return best;
}

bool CollisionWorld::pair_free(const std::vector<Vec2>& mine, const Pose& pose,
                               const Reservation& r, long k) const {
  if (!r.present(k)) return true;
  const Pose& other = r.at(k);
  if ((other.position() - pose.position()).norm() >= bound_ + r.bound + vehicle_clearance_)
    return true;
  return convex_polygon_distance(mine, vehicle_footprint(r.model, other)) >= vehicle_clearance_;
}

bool CollisionWorld::dynamic_free(const std::vector<Pose>& samples, long k_first,
                                  const std::vector<Reservation>& reserved) const {
  if (samples.empty()) return true;
  // One circle around all the samples' footprints, against each block's circle first.
  const Vec2 centre = samples.front().position();
  double radius = 0.0;
  for (const Pose& s : samples) radius = std::max(radius, (s.position() - centre).norm());
  radius += bound_ + vehicle_clearance_;
  const long k_last = k_first + static_cast<long>(samples.size()) - 1;
  std::vector<Vec2> footprint;
  for (const Reservation& r : reserved) {
    const long n = static_cast<long>(r.poses.size());
    for (long k = k_first; k <= k_last && r.present(k);) {
      const long block = std::min(k, n - 1) / kReservationBlock;
      const long block_end =
          k >= n ? k_last : std::min(k_last, (block + 1) * kReservationBlock - 1);
      const double reach = radius + r.block_radius[static_cast<std::size_t>(block)];
      if ((r.block_centre[static_cast<std::size_t>(block)] - centre).norm() < reach) {
        for (long j = k; j <= block_end; ++j) {
          const Pose& mine = samples[static_cast<std::size_t>(j - k_first)];
          footprint = vehicle_footprint(model_, mine);
          if (!pair_free(footprint, mine, r, j)) return false;
        }
      }
      k = block_end + 1;
    }
  }
  return true;
}

bool CollisionWorld::hold_free(const Pose& pose, long k_first,
                               const std::vector<Reservation>& reserved) const {
  const std::vector<Vec2> footprint = vehicle_footprint(model_, pose);
  for (const Reservation& r : reserved) {
    const long n = static_cast<long>(r.poses.size());
    // Every sample from k_first on, and the held last pose once when k_first is past it.
    for (long k = r.holds_at_end ? std::min(k_first, n - 1) : k_first; k < n;) {
      const long block = k / kReservationBlock;
      const long block_end = std::min(n - 1, (block + 1) * kReservationBlock - 1);
      const double reach = bound_ + vehicle_clearance_ + r.block_radius[std::size_t(block)];
      if ((r.block_centre[std::size_t(block)] - pose.position()).norm() < reach)
        for (long j = k; j <= block_end; ++j)
          if (!pair_free(footprint, pose, r, j)) return false;
      k = block_end + 1;
    }
  }
  return true;
}

// GridDistance ------------------------------------------------------------------------------

namespace {
// The octile distance of an 8-connected grid exceeds the Euclidean one by at most
// 1 / cos(22.5 deg) = 1.0824: dividing by it keeps the bound below any path's length.
constexpr double kOctileExcess = 1.0824;
}  // namespace

GridDistance::GridDistance(const CollisionWorld& world, const VehicleModel& model, const Vec2& goal,
                           double cell)
    : grid_(UniformGrid::covering(world.area(), cell)) {
  const double half_diagonal = 0.5 * std::sqrt(2.0) * cell;
  const double disc = 0.5 * model.width;
  std::vector<char> open(grid_.cell_count(), 1);
  for (int y = 0; y < grid_.rows; ++y)
    for (int x = 0; x < grid_.columns; ++x)
      // Closed only if no point of the cell can hold the centre (the disc would touch).
      if (world.point_clearance(grid_.center(x, y), disc) < disc - half_diagonal)
        open[grid_.index(x, y)] = 0;
  distance_.assign(grid_.cell_count(), std::numeric_limits<double>::infinity());
  const auto [gx, gy] = grid_.cell_of(goal);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  distance_[grid_.index(gx, gy)] = 0.0;
  queue.push({0.0, grid_.index(gx, gy)});
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > distance_[i]) continue;
    const int x = static_cast<int>(i % static_cast<std::size_t>(grid_.columns));
    const int y = static_cast<int>(i / static_cast<std::size_t>(grid_.columns));
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= grid_.columns || ny >= grid_.rows)
          continue;
        const std::size_t j = grid_.index(nx, ny);
        if (!open[j]) continue;
        const double step = (dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0) * cell;
        if (d + step < distance_[j]) {
          distance_[j] = d + step;
          queue.push({d + step, j});
        }
      }
  }
}

double GridDistance::lower_bound(const Vec2& p) const {
  const Vec2 local = p - grid_.origin;
  if (local.x() < 0.0 || local.y() < 0.0 || local.x() >= grid_.cell * grid_.columns ||
      local.y() >= grid_.cell * grid_.rows)
    return 0.0;
  const auto [x, y] = grid_.cell_of(p);
  const double d = distance_[grid_.index(x, y)];
  if (!std::isfinite(d)) return 0.0;  // an unreachable cell says nothing sure
  // The path from p may start anywhere in its cell and end anywhere in the goal's.
  return std::max(0.0, d / kOctileExcess - 2.0 * std::sqrt(2.0) * grid_.cell);
}

}  // namespace fleetbed::search
