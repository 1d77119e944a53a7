#include "fleetbed/core/vehicle_model.h"

#include "fleetbed/core/geometry.h"

#include <cmath>
#include <limits>

namespace fleetbed {

double VehicleModel::max_curvature() const {
  if (point) return std::numeric_limits<double>::infinity();
  return std::tan(max_steer) / wheelbase;
}

double VehicleModel::min_turning_radius() const {
  if (point) return 0.0;
  return wheelbase / std::tan(max_steer);
}

double VehicleModel::bounding_radius() const {
  if (point) return 0.0;
  return 0.5 * std::hypot(length, width);
}

bool valid_steering_lock(double max_steer) { return max_steer > 0.0 && max_steer < 0.5 * kPi; }

std::vector<Vec2> body_rectangle(const VehicleModel& model, const Pose& pose, double margin) {
  return rectangle_corners(pose.position(), pose.heading, model.length + 2.0 * margin,
                           model.width + 2.0 * margin);
}

std::vector<Vec2> vehicle_footprint(const VehicleModel& model, const Pose& pose) {
  if (model.point)
    return rectangle_corners(pose.position(), pose.heading, kPointFootprintSide,
                             kPointFootprintSide);
  return body_rectangle(model, pose);
}

std::optional<VehicleModel> named_vehicle_model(const std::string& name) {
  VehicleModel m;  // the defaults are the `agv`
  if (name == "agv") {
    m.name = "agv";
    return m;
  }
  if (name == "point") {
    // The thesis' point robot. It keeps a small body so that it can still be drawn,
    // but it is planned as a point and has no turning limit.
    m.name = "point";
    m.point = true;
    m.length = 0.5;
    m.width = 0.5;
    m.wheelbase = 0.4;
    m.max_steer = deg_to_rad(60.0);
    return m;
  }
  if (name == "straddle_carrier") {
    // A port straddle carrier: long, wide and slow to turn.
    m.name = "straddle_carrier";
    m.length = 9.0;
    m.width = 5.0;
    m.wheelbase = 6.0;
    m.max_steer = deg_to_rad(30.0);
    m.max_speed = 4.0;
    m.max_reverse_speed = 2.0;
    m.max_accel = 0.5;
    m.max_steer_rate = deg_to_rad(20.0);
    m.mass = 60000.0;
    return m;
  }
  if (name == "clcbs") {
    // The car of the CL-CBS benchmark (APRIL-ZJU/CL-CBS, src/config.yaml): 3 m x 2 m, the
    // rear axle 1 m from the back, minimum turning radius 3 m. With the rear axle
    // wheelbase / 2 behind the centre, that is a 1 m wheelbase and a lock of atan(1 / 3).
    m.name = "clcbs";
    m.length = 3.0;
    m.width = 2.0;
    m.wheelbase = 1.0;
    m.max_steer = std::atan(1.0 / 3.0);
    m.max_speed = 2.0;
    m.max_reverse_speed = 2.0;  // CL-CBS's motion primitives reverse at the forward step
    m.max_accel = 1.0;
    m.max_steer_rate = deg_to_rad(30.0);
    m.mass = 1500.0;
    return m;
  }
  return std::nullopt;
}

std::vector<std::string> named_vehicle_model_names() {
  return {"agv", "clcbs", "point", "straddle_carrier"};
}

}  // namespace fleetbed
