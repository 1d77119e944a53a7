#include "plan/search_space.h"

#include "fleetbed/core/physics_limits.h"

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

// Discs -------------------------------------------------------------------------------------

DiscCover disc_cover(const VehicleModel& model) {
  DiscCover cover;
  const auto count = static_cast<int>(std::ceil(model.length / std::max(1e-9, model.width))) + 1;
  const double slice = model.length / count;
  cover.radius = std::hypot(0.5 * slice, 0.5 * model.width);
  for (int i = 0; i < count; ++i) cover.offsets.push_back((i + 0.5) * slice - 0.5 * model.length);
  return cover;
}

void disc_centres(const DiscCover& cover, const Pose& pose, std::vector<Vec2>& out) {
  const Vec2 u(std::cos(pose.heading), std::sin(pose.heading));
  for (double offset : cover.offsets) out.push_back(pose.position() + offset * u);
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
  footprints.clear();
  discs.clear();
  cover = disc_cover(model);
  for (const Pose& pose : poses) {
    footprints.push_back(vehicle_footprint(model, pose));
    disc_centres(cover, pose, discs);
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

ClearanceField::ClearanceField(const World& world, const Bounds& area, double reach, double spacing)
    : grid_(UniformGrid::covering(area, spacing)), half_diagonal_(0.5 * std::sqrt(2.0) * spacing) {
  distance_.assign(grid_.cell_count(), static_cast<float>(reach));
  for (const Obstacle& o : world.obstacles) {
    const double grow = obstacle_reach(o) + reach + grid_.cell;
    GridCellRange range;
    if (!grid_.cells_overlapping({o.center - Vec2(grow, grow), o.center + Vec2(grow, grow)}, range))
      continue;
    for (int y = range.y0; y <= range.y1; ++y)
      for (int x = range.x0; x <= range.x1; ++x) {
        const double d = signed_distance(o, grid_.center(x, y)).value;
        float& cell = distance_[grid_.index(x, y)];
        // Rounded down to a float, so that the stored value never exceeds the distance.
        const float f = std::nextafter(static_cast<float>(d), -std::numeric_limits<float>::max());
        if (f < cell) cell = f;
      }
  }
}

CollisionWorld::CollisionWorld(const World& world, const Bounds& area, const VehicleModel& model,
                               const ClearanceField* field, double obstacle_clearance,
                               double vehicle_clearance)
    : model_(model),
      field_(field),
      bound_(model.bounding_radius()),
      obstacle_clearance_(obstacle_clearance),
      vehicle_clearance_(vehicle_clearance),
      obstacles_(world.obstacles),
      walls_(world.bounds),
      area_(area) {
  cover_ = disc_cover(model);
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
  if (field_ != nullptr) {
    // The discs hold the footprint: each clear of obstacles and walls by the clearance (and
    // a hair for rounding) proves the exact test would pass; any doubt asks the exact test.
    const double need = cover_.radius + obstacle_clearance_ + 1e-9;
    const Vec2 u(std::cos(pose.heading), std::sin(pose.heading));
    bool clear = true;
    for (double offset : cover_.offsets) {
      const Vec2 c = pose.position() + offset * u;
      if ((walls_ && (c.x() - walls_->min.x() < need || walls_->max.x() - c.x() < need ||
                      c.y() - walls_->min.y() < need || walls_->max.y() - c.y() < need)) ||
          field_->lower_bound(c) < need) {
        clear = false;
        break;
      }
    }
    if (clear) return true;
  }
  return static_free_exact(pose);
}

bool CollisionWorld::static_free_exact(const Pose& pose) const {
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

double CollisionWorld::static_excess(const Pose& pose) const {
  const std::vector<Vec2> footprint = vehicle_footprint(model_, pose);
  // Obstacles outside the pose's cell list are farther than obstacle_clearance.
  double excess = obstacle_clearance_ - 2.0 * physics::kPolygonRadius;
  if (walls_)
    excess = std::min(excess, margin_inside(*walls_, footprint) - physics::kCarWallContactDistance);
  const auto [cx, cy] = grid_.cell_of(pose.position());
  const std::size_t cell = grid_.index(cx, cy);
  for (const int* i = lists_.begin(cell); i != lists_.end(cell); ++i) {
    const Obstacle& o = obstacles_[static_cast<std::size_t>(*i)];
    excess = std::min(excess, polygon_obstacle_distance(footprint, o) -
                                  physics::car_obstacle_contact_distance(o));
  }
  return excess;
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

bool CollisionWorld::point_clear_by(const Vec2& p, double d) const {
  if (field_ != nullptr && field_->lower_bound(p) >= d &&
      (!walls_ || std::min({p.x() - walls_->min.x(), walls_->max.x() - p.x(),
                            p.y() - walls_->min.y(), walls_->max.y() - p.y()}) >= d))
    return true;
  return point_clearance(p, d) >= d;
}

bool CollisionWorld::pair_free(Shape& mine, const Pose& pose, const Reservation& r, long k) const {
  if (!r.present(k)) return true;
  const auto at =
      static_cast<std::size_t>(std::min<long>(k, static_cast<long>(r.poses.size()) - 1));
  if ((r.poses[at].position() - pose.position()).norm() >= bound_ + r.bound + vehicle_clearance_)
    return true;
  // The discs holding both footprints apart by the clearance (and a hair for rounding)
  // prove the polygons are; any doubt asks the polygons.
  if (mine.discs.empty()) disc_centres(cover_, pose, mine.discs);
  const double apart = cover_.radius + r.cover.radius + vehicle_clearance_ + 1e-9;
  const std::size_t n = r.cover.offsets.size();
  bool discs_apart = true;
  for (std::size_t j = 0; j < n && discs_apart; ++j)
    for (const Vec2& c : mine.discs)
      if ((c - r.discs[at * n + j]).squaredNorm() < apart * apart) {
        discs_apart = false;
        break;
      }
  if (discs_apart) return true;
  if (mine.footprint.empty()) mine.footprint = vehicle_footprint(model_, pose);
  return convex_polygon_distance(mine.footprint, r.footprints[at]) >= vehicle_clearance_;
}

bool CollisionWorld::dynamic_free(const std::vector<Pose>& samples, long k_first,
                                  const Reserved& reserved, std::size_t* blocker) const {
  if (samples.empty()) return true;
  // One circle around all the samples' footprints, against each block's circle first.
  const Vec2 centre = samples.front().position();
  double radius = 0.0;
  for (const Pose& s : samples) radius = std::max(radius, (s.position() - centre).norm());
  radius += bound_ + vehicle_clearance_;
  const long k_last = k_first + static_cast<long>(samples.size()) - 1;
  std::vector<Shape> shapes(samples.size());  // made when first needed
  for (std::size_t e = 0; e < reserved.size(); ++e) {
    const Reservation& r = *reserved[e];
    const long n = static_cast<long>(r.poses.size());
    for (long k = k_first; k <= k_last && r.present(k);) {
      const long block = std::min(k, n - 1) / kReservationBlock;
      const long block_end =
          k >= n ? k_last : std::min(k_last, (block + 1) * kReservationBlock - 1);
      const double reach = radius + r.block_radius[static_cast<std::size_t>(block)];
      if ((r.block_centre[static_cast<std::size_t>(block)] - centre).norm() < reach) {
        for (long j = k; j <= block_end; ++j) {
          const auto i = static_cast<std::size_t>(j - k_first);
          if (!pair_free(shapes[i], samples[i], r, j)) {
            if (blocker != nullptr) *blocker = e;
            return false;
          }
        }
      }
      k = block_end + 1;
    }
  }
  return true;
}

bool CollisionWorld::hold_free(const Pose& pose, long k_first, const Reserved& reserved,
                               std::size_t* blocker) const {
  Shape shape;
  for (std::size_t e = 0; e < reserved.size(); ++e) {
    const Reservation& r = *reserved[e];
    const long n = static_cast<long>(r.poses.size());
    // Every sample from k_first on, and the held last pose once when k_first is past it.
    for (long k = r.holds_at_end ? std::min(k_first, n - 1) : k_first; k < n;) {
      const long block = k / kReservationBlock;
      const long block_end = std::min(n - 1, (block + 1) * kReservationBlock - 1);
      const double reach = bound_ + vehicle_clearance_ + r.block_radius[std::size_t(block)];
      if ((r.block_centre[std::size_t(block)] - pose.position()).norm() < reach)
        for (long j = k; j <= block_end; ++j)
          if (!pair_free(shape, pose, r, j)) {
            if (blocker != nullptr) *blocker = e;
            return false;
          }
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
      if (!world.point_clear_by(grid_.center(x, y), disc - half_diagonal))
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
