// Departure and arrival arcs (departure.h): the footprint swept by a car driving forward
// out of a start or into a goal at full lock or straight, sampled finely enough that the
// grown samples cover the continuous sweep.
#include "fleetbed/scenario/departure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fleetbed {
namespace {

/// +1 for a left turn, -1 for a right turn, 0 straight (and always 0 for the point model).
double turn_sign(const VehicleModel& model, ArcTurn turn) {
  if (model.point || !(model.min_turning_radius() > 0.0)) return 0.0;
  return turn == ArcTurn::left ? 1.0 : (turn == ArcTurn::right ? -1.0 : 0.0);
}

/// The footprint at `pose` grown by `margin` on every side.
std::vector<Vec2> grown_footprint(const VehicleModel& model, const Pose& pose, double margin) {
  if (!model.point) return body_rectangle(model, pose, margin);
  return rectangle_corners(pose.position(), pose.heading, kPointFootprintSide + 2.0 * margin,
                           kPointFootprintSide + 2.0 * margin);
}

/// Samples along an arc of `distance` m such that no point of the body moves more than
/// 2 kSweepTolerance between two of them. On a turn a body point at distance rho from the
/// turning centre moves rho / R_min per metre of rear-axle travel; the farthest is a
/// corner of the footprint.
int sweep_samples(const VehicleModel& model, const Pose& pose, ArcTurn turn, double distance) {
  double stretch = 1.0;
  const double sign = turn_sign(model, turn);
  if (sign != 0.0) {
    const double radius = model.min_turning_radius();
    const Vec2 heading(std::cos(pose.heading), std::sin(pose.heading));
    const Vec2 rear = pose.position() - 0.5 * model.wheelbase * heading;
    const Vec2 centre = rear + sign * radius * Vec2(-heading.y(), heading.x());
    for (const Vec2& corner : vehicle_footprint(model, pose))
      stretch = std::max(stretch, (corner - centre).norm() / radius);
  }
  const double steps = std::ceil(distance * stretch / (2.0 * kSweepTolerance));
  return std::max(1, static_cast<int>(std::min(steps, 1e6)));
}

bool strictly_inside(const Bounds& b, const std::vector<Vec2>& polygon) {
  for (const Vec2& p : polygon)
    if (!(p.x() > b.min.x() && p.x() < b.max.x() && p.y() > b.min.y() && p.y() < b.max.y()))
      return false;
  return true;
}

}  // namespace

double departure_distance(const VehicleModel& model) {
  if (model.point) return 0.0;
  return 0.5 * kPi * model.min_turning_radius();
}

std::vector<Pose> arc_poses(const VehicleModel& model, const Pose& pose, TripEnd end, ArcTurn turn,
                            double distance, int samples) {
  samples = std::max(1, samples);
  const double sign = turn_sign(model, turn);
  const double radius = model.min_turning_radius();
  const double half_base = model.point ? 0.0 : 0.5 * model.wheelbase;
  const Vec2 heading0(std::cos(pose.heading), std::sin(pose.heading));
  const Vec2 rear0 = pose.position() - half_base * heading0;
  // Turning centre: R_min to the left of the rear axle (left turn) or to its right.
  const Vec2 centre = rear0 + sign * radius * Vec2(-heading0.y(), heading0.x());
  const double first = end == TripEnd::start ? 0.0 : -distance;  // rear-axle travel
  std::vector<Pose> poses;
  poses.reserve(samples + 1);
  for (int k = 0; k <= samples; ++k) {
    const double s = first + distance * k / samples;
    double theta = pose.heading;
    Vec2 rear = rear0 + s * heading0;
    if (sign != 0.0) {
      theta = pose.heading + sign * s / radius;
      rear = centre + sign * radius * Vec2(std::sin(theta), -std::cos(theta));
    }
    const Vec2 body = rear + half_base * Vec2(std::cos(theta), std::sin(theta));
    poses.push_back(Pose{body.x(), body.y(), wrap_angle(theta)});
  }
  return poses;
}

bool leave_arc_clear(const VehicleModel& model, const Pose& pose, TripEnd end, ArcTurn turn,
                     double distance, const World& world,
                     const std::vector<std::vector<Vec2>>& keep_out) {
  // Everything the sweep can touch lies within `reach` of the pose: the rear axle moves
  // at most `distance`, the body centre stays a half wheelbase from it, and the grown
  // footprint within its bounding radius of the centre.
  const double grown_radius = model.point ? kPointFootprintSide + 2.0 * kSweepTolerance
                                          : model.bounding_radius() + 1.5 * kSweepTolerance;
  const double reach = distance + (model.point ? 0.0 : model.wheelbase) + grown_radius;
  const Vec2 here = pose.position();
  std::vector<const Obstacle*> obstacles;
  for (const Obstacle& o : world.obstacles)
    if (signed_distance(o, here).value <= reach) obstacles.push_back(&o);
  std::vector<const std::vector<Vec2>*> others;
  for (const std::vector<Vec2>& polygon : keep_out)
    if (polygon_signed_distance(polygon, here).value <= reach) others.push_back(&polygon);

  const int samples = sweep_samples(model, pose, turn, distance);
  for (const Pose& p : arc_poses(model, pose, end, turn, distance, samples)) {
    const std::vector<Vec2> swept = grown_footprint(model, p, kSweepTolerance);
    if (world.bounds && !strictly_inside(*world.bounds, swept)) return false;
    for (const Obstacle* o : obstacles)
      if (polygon_obstacle_distance(swept, *o) <= 0.0) return false;
    for (const std::vector<Vec2>* other : others)
      if (convex_polygon_distance(swept, *other) <= 0.0) return false;
  }
  return true;
}

bool departure_clear(const VehicleModel& model, const Pose& pose, TripEnd end, double distance,
                     const World& world, const std::vector<std::vector<Vec2>>& keep_out) {
  for (ArcTurn turn : kArcTurns)
    if (leave_arc_clear(model, pose, end, turn, distance, world, keep_out)) return true;
  return false;
}

std::optional<std::string> unleaveable_end(const Scenario& scenario) {
  const auto& vehicles = scenario.vehicles;
  for (TripEnd end : {TripEnd::start, TripEnd::goal}) {
    auto pose_of = [end](const VehicleSpec& v) -> const Pose& {
      return end == TripEnd::start ? v.start : v.goal;
    };
    std::vector<std::vector<Vec2>> footprints;
    for (const VehicleSpec& v : vehicles)
      footprints.push_back(vehicle_footprint(v.model, pose_of(v)));
    for (std::size_t i = 0; i < vehicles.size(); ++i) {
      std::vector<std::vector<Vec2>> others;
      for (std::size_t j = 0; j < vehicles.size(); ++j)
        if (j != i) others.push_back(footprints[j]);
      const VehicleSpec& v = vehicles[i];
      const double distance = departure_distance(v.model);
      if (departure_clear(v.model, pose_of(v), end, distance, scenario.world, others)) continue;
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.3f m", distance);
      const bool start = end == TripEnd::start;
      return "vehicle '" + v.name + "' " +
             (start ? "start cannot be left" : "goal cannot be reached") + " forward over " + buf +
             " on an arc of R_min (left, straight or right) with its footprint clear of the "
             "obstacles, the walls and the other vehicles' " +
             (start ? "starts" : "goals");
    }
  }
  return std::nullopt;
}

}  // namespace fleetbed
