#pragma once
/// \file vehicle_model.h
/// The constant description of a car-like vehicle: footprint, steering geometry, limits.

#include "fleetbed/core/geometry.h"

#include <optional>
#include <string>
#include <vector>

namespace fleetbed {

/// A car-like (bicycle) vehicle. Lengths in metres, angles in radians, speeds in m/s.
/// The body is a rectangle `length` x `width` centred on its reference point; the rear
/// axle lies `wheelbase / 2` behind the centre, the steered front axle `wheelbase / 2`
/// ahead of it.
struct VehicleModel {
  std::string name = "agv";  ///< the named model it came from, or "custom"
  bool point = false;        ///< the thesis' point robot: planned as a point, no turning limit
  double length = 1.2;       ///< m, along the heading
  double width = 0.7;        ///< m
  double wheelbase = 0.8;    ///< m, rear axle to front axle
  double max_steer = 0.6108652381980153;  ///< rad, steering lock (35 deg)
  double max_speed = 1.5;                 ///< m/s, forward
  /// m/s, the fastest it drives in reverse; 0: it cannot reverse. The named models back up
  /// at half their forward speed (the driver or the sensors see less behind), except
  /// `clcbs`, whose benchmark car reverses as fast as it drives forward.
  double max_reverse_speed = 0.75;
  double max_accel = 1.0;                      ///< m/s^2, drive and brake limit
  double max_steer_rate = 1.0471975511965976;  ///< rad/s, steering rate limit (60 deg/s)
  double mass = 400.0;                         ///< kg

  /// Largest path curvature the vehicle can follow, tan(max_steer) / wheelbase (1/m);
  /// infinity for the point model.
  double max_curvature() const;
  /// Smallest turning radius, wheelbase / tan(max_steer) (m); zero for the point model.
  double min_turning_radius() const;
  /// Radius of the circle around the reference point that contains the footprint (m).
  double bounding_radius() const;
  /// The wheelbase a plan's headings are derived with (waypoint_headings()): `wheelbase`
  /// for a car, whose heading is the bicycle's; 0 for the point model, whose is the chord's.
  double heading_wheelbase() const { return point ? 0.0 : wheelbase; }
};

/// True if `max_steer` (rad) is a usable steering lock for a car-like model: above 0 and
/// below 90 deg, so that tan(max_steer), max_curvature() and min_turning_radius() are
/// finite and positive. False for NaN. The one rule behind the loader's check, the
/// planner's and the runner's (the point model has no lock and is not checked).
bool valid_steering_lock(double max_steer);

/// Side (m) of the square that stands for the point model's footprint: the thesis' point
/// robot occupies (almost) no room.
constexpr double kPointFootprintSide = 1e-3;

/// The rectangle of the vehicle's body at `pose`, grown by `margin` (m) on every side:
/// length + 2 margin along the heading, width + 2 margin across, centred on the pose,
/// corners counter-clockwise from the rear right (rectangle_corners()). What Box2D
/// simulates and the pictures draw; the point model has its small drawn body too.
std::vector<Vec2> body_rectangle(const VehicleModel& model, const Pose& pose, double margin = 0.0);

/// The footprint: the room a vehicle at `pose` occupies in every overlap, clearance and
/// separation check (loader, plan metrics, execution measurement). The body_rectangle()
/// of a car-like model; a square of side kPointFootprintSide for the point model, which
/// is planned as a point.
std::vector<Vec2> vehicle_footprint(const VehicleModel& model, const Pose& pose);

/// The built-in named models (`point`, `agv`, ...), or nullopt for an unknown name.
std::optional<VehicleModel> named_vehicle_model(const std::string& name);

/// Names accepted by named_vehicle_model(), in a stable order.
std::vector<std::string> named_vehicle_model_names();

}  // namespace fleetbed
