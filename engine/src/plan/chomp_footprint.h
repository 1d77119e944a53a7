#pragma once
/// \file chomp_footprint.h
/// Private: a vehicle body as the planner sees it, a row of equal discs along the
/// heading that covers the rectangle of vehicle_footprint() (core/vehicle_model.h, the one
/// footprint the checks and plan metrics use); a point for the point model and in center
/// mode.

#include "fleetbed/core/geometry.h"
#include "fleetbed/core/vehicle_model.h"
#include "fleetbed/scenario/planner_params.h"

#include <vector>

namespace fleetbed {

/// Covering discs in the vehicle frame: centres at `offsets` (m along the heading from
/// the reference point), all of radius `radius` (m).
struct Footprint {
  std::vector<double> offsets{0.0};
  double radius = 0.0;

  /// Radius (m) of the circle around the reference point that holds every disc.
  double reach() const;
};

/// The covering of `model`: ceil(length / width) discs (at least one), evenly spaced,
/// each just large enough to cover its slice of the rectangle. A single point for the
/// point model or when `mode` is center.
Footprint make_footprint(const VehicleModel& model, DistanceMode mode);

/// World position of disc `i` for a vehicle at `position` with `heading` (rad).
inline Vec2 disc_center(const Footprint& footprint, size_t i, const Vec2& position,
                        double heading_cos, double heading_sin) {
  const double o = footprint.offsets[i];
  return position + Vec2(o * heading_cos, o * heading_sin);
}

}  // namespace fleetbed
