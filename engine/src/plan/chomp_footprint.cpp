#include "plan/chomp_footprint.h"

#include <algorithm>
#include <cmath>

namespace fleetbed {

double Footprint::reach() const {
  double far = 0.0;
  for (double o : offsets) far = std::max(far, std::abs(o));
  return far + radius;
}

Footprint make_footprint(const VehicleModel& model, DistanceMode mode) {
  Footprint f;
  if (model.point || mode == DistanceMode::center) return f;
  const double length = std::max(model.length, 0.0);
  const double width = std::max(model.width, 1e-9);
  // Slices no longer than the width keep each disc's overhang past the sides small.
  const int count = std::max(1, static_cast<int>(std::ceil(length / width - 1e-9)));
  const double slice = length / count;
  f.offsets.clear();
  for (int i = 0; i < count; ++i) f.offsets.push_back(-0.5 * length + (i + 0.5) * slice);
  f.radius = std::hypot(0.5 * slice, 0.5 * model.width);
  return f;
}

}  // namespace fleetbed
