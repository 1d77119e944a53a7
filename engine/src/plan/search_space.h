#pragma once
// The search planner's space (private): the car's motion sampled in time, the collision
// tests of sampled poses against the static world and against vehicles already planned,
// the shortest Reeds-Shepp or Dubins curves (OMPL) and a holonomic grid distance, both
// lower bounds of the remaining path length.

#include "fleetbed/core/geometry.h"
#include "fleetbed/core/trajectory.h"
#include "fleetbed/core/uniform_grid.h"
#include "fleetbed/core/vehicle_model.h"
#include "fleetbed/scenario/scenario.h"
#include "plan/search_motion.h"

#include <algorithm>
#include <memory>
#include <optional>
#include <vector>

namespace fleetbed::search {

/// Radius of the circle the body centre drives when the rear axle drives one of
/// `rear_factor` * R_min: the centre lies wheelbase / 2 ahead of the rear axle, so
/// hypot(rear_factor * R_min, wheelbase / 2) (m); rear_factor 1 is full lock.
double centre_turning_radius(const VehicleModel& model, double rear_factor = 1.0);

/// Shortest curves of bounded curvature between poses: Reeds-Shepp with reverse, Dubins
/// without (OMPL's state spaces), for a turning radius `radius` (m).
class CarCurves {
 public:
  CarCurves(double radius, bool allow_reverse);
  ~CarCurves();
  CarCurves(const CarCurves&) = delete;
  CarCurves& operator=(const CarCurves&) = delete;
  /// Length of the shortest curve from `a` to `b` (m): a lower bound of any car path.
  double distance(const Pose& a, const Pose& b) const;
  /// The shortest curve as pieces, zero-length pieces left out.
  std::vector<CurvePiece> shortest(const Pose& a, const Pose& b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Discs that hold a vehicle's footprint: `count` of radius `radius` (m) centred on its axis
/// at `offsets` (m ahead of the centre), each covering a length / count slice of the body.
struct DiscCover {
  std::vector<double> offsets;
  double radius = 0.0;
};
DiscCover disc_cover(const VehicleModel& model);
/// The cover's disc centres at `pose`, appended to `out`.
void disc_centres(const DiscCover& cover, const Pose& pose, std::vector<Vec2>& out);

/// A vehicle as the vehicle being planned sees it: its pose at every sample k * dt, the last
/// one held for ever after (a planned vehicle at its goal) or gone (a vehicle not planned
/// yet, standing at its start for a while), and bounding circles per block of samples.
struct Reservation {
  VehicleModel model;
  double bound = 0.0;  ///< bounding_radius() of the model (m)
  std::vector<Pose> poses;
  bool holds_at_end = true;                   ///< false: no longer there after the last sample
  std::vector<Vec2> block_centre;             ///< centre of the circle holding block b's footprints
  std::vector<double> block_radius;           ///< its radius (m)
  std::vector<std::vector<Vec2>> footprints;  ///< vehicle_footprint at every pose
  DiscCover cover;                            ///< disc_cover of the model
  std::vector<Vec2> discs;                    ///< its centres, cover.offsets.size() per pose

  /// Fills the blocks and the footprints from `poses`.
  void index();
  /// True if it is there at sample k.
  bool present(long k) const { return holds_at_end || k < static_cast<long>(poses.size()); }
  /// Pose at sample k (the last one after the end).
  const Pose& at(long k) const {
    return poses[static_cast<std::size_t>(std::min<long>(k, static_cast<long>(poses.size()) - 1))];
  }
};

/// Samples per block of a Reservation.
constexpr long kReservationBlock = 32;

/// The vehicles another one is planned against (not owned).
using Reserved = std::vector<const Reservation*>;

/// A lower bound of the distance (m) from any point to the world's obstacles (walls not
/// included), read off a grid of `spacing` m: the distance at the centre of the point's cell,
/// capped at `reach`, less the half diagonal (a distance moves by no more than the point).
class ClearanceField {
 public:
  ClearanceField(const World& world, const Bounds& area, double reach, double spacing);
  /// At most the distance from `p` to the nearest obstacle, and below 0 outside the grid.
  double lower_bound(const Vec2& p) const {
    const Vec2 local = (p - grid_.origin) / grid_.cell;
    if (!(local.x() >= 0.0 && local.y() >= 0.0 && local.x() < grid_.columns &&
          local.y() < grid_.rows))
      return -1.0;
    return distance_[grid_.index(static_cast<int>(local.x()), static_cast<int>(local.y()))] -
           half_diagonal_;
  }

 private:
  UniformGrid grid_;
  double half_diagonal_ = 0.0;
  std::vector<float> distance_;  // floats rounded down: still lower bounds
};

/// Collision tests of one vehicle: its footprint grown by the clearances against the
/// world's obstacles and walls and against reservations at equal samples.
class CollisionWorld {
 public:
  /// `area` bounds the heuristic grid (the walls, or a box around everything); `field`, the
  /// world's (it must outlive this), lets free poses pass without the exact test.
  CollisionWorld(const World& world, const Bounds& area, const VehicleModel& model,
                 const ClearanceField* field, double obstacle_clearance, double vehicle_clearance);
  /// True if the footprint at `pose` keeps obstacle_clearance from every obstacle and wall.
  bool static_free(const Pose& pose) const;
  /// static_free by the exact test alone (polygon distances), without the field.
  bool static_free_exact(const Pose& pose) const;
  /// True if the footprints at `samples` (samples[i] at sample k_first + i) keep
  /// vehicle_clearance from every reservation at the same samples; when false and `blocker`
  /// is not null, it is set to the index in `reserved` of the first one they touch.
  bool dynamic_free(const std::vector<Pose>& samples, long k_first, const Reserved& reserved,
                    std::size_t* blocker = nullptr) const;
  /// True if the footprint standing at `pose` from sample k_first to the last sample of
  /// every reservation keeps vehicle_clearance from them all (`blocker` as above).
  bool hold_free(const Pose& pose, long k_first, const Reserved& reserved,
                 std::size_t* blocker = nullptr) const;
  /// The smallest gap (m) from the footprint at `pose` to an obstacle or wall, less the
  /// distance at which the simulation's Box2D counts the two touching (physics_limits.h): positive
  /// when the car stands clear of everything as Box2D holds it. Where nothing is nearer than
  /// obstacle_clearance it returns obstacle_clearance less the largest contact distance, a
  /// lower bound. A gap that moves by at most m between two poses stays above
  /// (excess_a + excess_b - m) / 2 in between.
  double static_excess(const Pose& pose) const;
  /// The area the tests know (obstacles, walls), for the heuristic grid.
  const Bounds& area() const { return area_; }
  /// Signed distance (m) from a point to the nearest obstacle within `reach` of it
  /// (reach when none is nearer), walls included.
  double point_clearance(const Vec2& p, double reach) const;
  /// point_clearance(p, d) >= d, asked of the field first.
  bool point_clear_by(const Vec2& p, double d) const;

 private:
  // The footprint and the disc centres at one pose, each made when first needed.
  struct Shape {
    std::vector<Vec2> footprint;
    std::vector<Vec2> discs;
  };
  // True if the vehicle at `pose` (its shape `mine`) keeps clear of `r` at sample k.
  bool pair_free(Shape& mine, const Pose& pose, const Reservation& r, long k) const;
  VehicleModel model_;
  const ClearanceField* field_ = nullptr;
  DiscCover cover_;
  double bound_ = 0.0;
  double obstacle_clearance_ = 0.0;
  double vehicle_clearance_ = 0.0;
  std::vector<Obstacle> obstacles_;
  std::vector<double> obstacle_reach_;  // farthest point of each obstacle from its centre
  std::optional<Bounds> walls_;
  Bounds area_;
  UniformGrid grid_;
  GridLists lists_;  // obstacles within reach of each cell
};

/// Shortest 8-connected grid distance (m) to the goal for the body centre, whose footprint
/// holds the disc of radius width / 2: cells where that disc must touch an obstacle are
/// closed. Scaled down so that it never exceeds the true remaining path length.
class GridDistance {
 public:
  GridDistance(const CollisionWorld& world, const VehicleModel& model, const Vec2& goal,
               double cell);
  /// Lower bound of the path length from `p` to the goal (m); 0 outside the grid.
  double lower_bound(const Vec2& p) const;

 private:
  UniformGrid grid_;
  std::vector<double> distance_;
};

}  // namespace fleetbed::search
