#include "fleetbed/renders/view.h"

#include <algorithm>
#include <cmath>

namespace fleetbed::renders {

WorldWindow View::window() const {
  const double half_w = 0.5 * width / pixels_per_metre;
  const double half_h = 0.5 * height / pixels_per_metre;
  return {center.x() - half_w, center.x() + half_w, center.y() - half_h, center.y() + half_h};
}

Vec2 View::to_pixel(const Vec2& world) const {
  return {0.5 * width + (world.x() - center.x()) * pixels_per_metre,
          0.5 * height - (world.y() - center.y()) * pixels_per_metre};
}

Vec2 View::to_world(const Vec2& pixel) const {
  return {center.x() + (pixel.x() - 0.5 * width) / pixels_per_metre,
          center.y() - (pixel.y() - 0.5 * height) / pixels_per_metre};
}

Bounds scenario_extent(const Scenario& scenario) {
  if (scenario.world.bounds) return *scenario.world.bounds;
  Bounds b;
  bool any = false;
  auto include = [&](const Vec2& p, double radius) {
    const Vec2 lo = p.array() - radius, hi = p.array() + radius;
    if (!any) {
      b.min = lo;
      b.max = hi;
      any = true;
      return;
    }
    b.min = b.min.cwiseMin(lo);
    b.max = b.max.cwiseMax(hi);
  };
  for (const Obstacle& o : scenario.world.obstacles) {
    if (o.kind == ShapeKind::circle) {
      include(o.center, o.radius);
    } else {
      for (const Vec2& v : o.vertices) include(v, 0.0);
    }
  }
  for (const VehicleSpec& v : scenario.vehicles) {
    include(v.start.position(), v.model.bounding_radius());
    include(v.goal.position(), v.model.bounding_radius());
  }
  if (!any) return {Vec2(-0.5, -0.5), Vec2(0.5, 0.5)};
  return b;
}

View fit_view(const Bounds& extent, int width, int height, double margin, double reserved_right) {
  View view;
  view.width = std::max(width, 1);
  view.height = std::max(height, 1);
  double w = extent.width(), h = extent.height();
  if (!(w > 0.0) || !std::isfinite(w)) w = 1.0;
  if (!(h > 0.0) || !std::isfinite(h)) h = 1.0;
  const double pad = std::max(0.0, std::isfinite(margin) ? margin : 0.0) * std::max(w, h);
  w += 2.0 * pad;
  h += 2.0 * pad;
  view.reserved_right =
      std::clamp(std::isfinite(reserved_right) ? reserved_right : 0.0, 0.0, view.width - 1.0);
  const double free_width = view.width - view.reserved_right;
  view.pixels_per_metre = std::min(free_width / w, view.height / h);
  // The world's centre lands in the middle of the free part: shift the view's centre right.
  view.center = 0.5 * (extent.min + extent.max);
  if (!view.center.allFinite()) view.center = Vec2::Zero();
  view.center.x() += 0.5 * view.reserved_right / view.pixels_per_metre;
  return view;
}

}  // namespace fleetbed::renders
