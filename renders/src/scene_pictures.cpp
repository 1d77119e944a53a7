// World-space parts of the scene pictures: walls, obstacles, plans, trails, vehicles,
// markers. Sizes meant in pixels are converted to metres through the view.
#include "fleetbed/renders/scene_pictures.h"

#include "fleetbed/renders/colors.h"
#include "overlay.h"
#include "shape_util.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fleetbed::renders {
namespace {

using detail::circle_points;
using detail::make_shape;
using detail::pt;
using detail::to_points;

constexpr double kCollisionFlashSeconds = 1.0;
constexpr double kMaxLegendShare = 0.34;  // of the frame width

void add_walls(const Scenario& scenario, const View& view, float ui, Picture& picture) {
  if (!scenario.world.bounds) return;
  const Bounds& b = *scenario.world.bounds;
  const double t = view.metres(4.0 * ui);  // walls drawn as a band just outside the bounds
  const double x0 = b.min.x(), y0 = b.min.y(), x1 = b.max.x(), y1 = b.max.y();
  for (const auto& r :
       {detail::rect_points(x0 - t, y0 - t, x1 + t, y0),
        detail::rect_points(x0 - t, y1, x1 + t, y1 + t), detail::rect_points(x0 - t, y0, x0, y1),
        detail::rect_points(x1, y0, x1 + t, y1)})
    picture.world.push_back(make_shape(ShapeType::fill, palette::wall, r));
}

void add_obstacles(const Scenario& scenario, float ui, Picture& picture) {
  for (const Obstacle& o : scenario.world.obstacles) {
    std::vector<Point2> outline =
        o.kind == ShapeKind::circle ? circle_points(o.center, o.radius, 64) : to_points(o.vertices);
    picture.world.push_back(make_shape(ShapeType::fill, palette::obstacle_fill, outline));
    picture.world.push_back(
        make_shape(ShapeType::line_loop, palette::obstacle_edge, outline, 1.5f * ui));
  }
}

// Plan polylines under everything else of the vehicles, then the time-coloured waypoints
// and the violation rings on top.
void add_plans(const SceneData& scene, const View& view, float ui, Picture& picture) {
  for (const VehicleScene& v : scene.vehicles) {
    if (!v.plan) continue;
    picture.world.push_back(make_shape(ShapeType::line_strip, lighten(v.color, 0.3),
                                       to_points(v.plan->points), 1.5f * ui));
  }
  const double dot = view.metres(2.5 * ui);
  const double ring = view.metres(5.5 * ui);
  for (const VehicleScene& v : scene.vehicles) {
    if (!v.plan) continue;
    for (size_t k = 0; k < v.plan->points.size(); ++k) {
      const double fraction =
          scene.plan_duration > 0.0 ? v.plan_times[k] / scene.plan_duration : 0.0;
      picture.world.push_back(make_shape(ShapeType::fill, time_color(fraction),
                                         circle_points(v.plan->points[k], dot, 12)));
    }
    for (size_t k : v.violations)
      picture.world.push_back(make_shape(ShapeType::line_loop, palette::violation,
                                         circle_points(v.plan->points[k], ring, 16), 1.5f * ui));
  }
}

// The executed path from the first sample up to time t (the whole trace when t is +inf).
void add_trail(const VehicleScene& v, const SceneData& scene, size_t index, double t, float ui,
               Picture& picture) {
  if (v.track.empty()) return;
  std::vector<Point2> trail;
  for (const TraceSample& s : v.track) {
    if (s.t > t) break;
    trail.push_back(pt(s.x, s.y));
  }
  if (std::isfinite(t)) trail.push_back(pt(vehicle_state_at(scene, index, t).pose.position()));
  if (trail.size() >= 2)
    picture.world.push_back(
        make_shape(ShapeType::line_strip, darken(v.color, 0.15), trail, 2.5f * ui));
}

// A rectangle `length` x `width` at `center` along `heading`, as a fill shape.
std::vector<Point2> oriented_rect(const Vec2& center, double heading, double length, double width) {
  return to_points(rectangle_corners(center, heading, length, width));
}

// Body, wheels (rear fixed, front at the steering angle) and a heading mark.
void add_vehicle_body(const VehicleScene& v, const VehicleState& s, float ui, Picture& picture) {
  const VehicleModel& m = v.spec->model;
  const Vec2 c = s.pose.position();
  const Vec2 fwd(std::cos(s.pose.heading), std::sin(s.pose.heading));
  const Vec2 left(-fwd.y(), fwd.x());
  const double wheel_len = std::min(0.28 * m.length, 0.6 * m.wheelbase);
  const double wheel_w = 0.16 * m.width;
  const double track = 0.5 * m.width - 0.5 * wheel_w;
  const Vec2 rear = c - 0.5 * m.wheelbase * fwd, front = c + 0.5 * m.wheelbase * fwd;
  const auto body = to_points(body_rectangle(m, s.pose));
  picture.world.push_back(make_shape(ShapeType::fill, v.color, body));
  for (double side : {-1.0, 1.0}) {
    picture.world.push_back(
        make_shape(ShapeType::fill, palette::wheel,
                   oriented_rect(rear + side * track * left, s.pose.heading, wheel_len, wheel_w)));
    picture.world.push_back(make_shape(
        ShapeType::fill, palette::wheel,
        oriented_rect(front + side * track * left, s.pose.heading + s.steer, wheel_len, wheel_w)));
  }
  // Heading mark: a white arrowhead in the front half.
  const Vec2 tip = c + 0.42 * m.length * fwd;
  const Vec2 base = c + 0.05 * m.length * fwd;
  picture.world.push_back(
      make_shape(ShapeType::fill, palette::heading_mark,
                 {pt(tip), pt(base + 0.22 * m.width * left), pt(base - 0.22 * m.width * left)}));
  picture.world.push_back(make_shape(ShapeType::line_loop, darken(v.color, 0.45), body, 1.5f * ui));
}

// An outline of the vehicle's footprint at a pose: solid for the start, dashed for the goal.
void add_pose_marker(const VehicleScene& v, const Pose& pose, bool goal, const View& view, float ui,
                     Picture& picture) {
  const VehicleModel& m = v.spec->model;
  auto corners = body_rectangle(m, pose);
  const Color c = darken(v.color, 0.2);
  if (goal) {
    corners.push_back(corners.front());
    picture.world.push_back(make_shape(
        ShapeType::lines, c, detail::dashed(corners, view.metres(4.0 * ui), view.metres(3.0 * ui)),
        1.5f * ui));
    // A cross at the goal point.
    const double r = 0.25 * std::min(m.length, m.width);
    const Vec2 p = pose.position();
    picture.world.push_back(make_shape(ShapeType::lines, c,
                                       {pt(p.x() - r, p.y() - r), pt(p.x() + r, p.y() + r),
                                        pt(p.x() - r, p.y() + r), pt(p.x() + r, p.y() - r)},
                                       1.5f * ui));
  } else {
    picture.world.push_back(make_shape(ShapeType::line_loop, c, to_points(corners), 1.5f * ui));
    const Vec2 fwd(std::cos(pose.heading), std::sin(pose.heading));
    picture.world.push_back(
        make_shape(ShapeType::lines, c,
                   {pt(pose.position()), pt(pose.position() + 0.5 * m.length * fwd)}, 1.5f * ui));
  }
}

// A red cross with a ring where a collision happened; a fading, growing ring for a second
// after it happened.
void add_collision_markers(const SceneData& scene, const View& view, double t, float ui,
                           Picture& picture) {
  const double arm = view.metres(6.0 * ui);
  for (const CollisionEvent& e : scene.collisions) {
    if (e.t > t) break;
    const Vec2 p(e.x, e.y);
    picture.world.push_back(make_shape(ShapeType::lines, palette::collision,
                                       {pt(e.x - arm, e.y - arm), pt(e.x + arm, e.y + arm),
                                        pt(e.x - arm, e.y + arm), pt(e.x + arm, e.y - arm)},
                                       2.5f * ui));
    picture.world.push_back(make_shape(ShapeType::line_loop, palette::collision,
                                       circle_points(p, 1.3 * arm, 20), 1.5f * ui));
    const double age = t - e.t;
    if (std::isfinite(t) && age < kCollisionFlashSeconds) {
      const double f = age / kCollisionFlashSeconds;
      const auto alpha = static_cast<std::uint8_t>(255.0 * (1.0 - f));
      picture.world.push_back(
          make_shape(ShapeType::line_loop, with_alpha(palette::collision, alpha),
                     circle_points(p, view.metres((10.0 + 25.0 * f) * ui), 32), 3.0f * ui));
    }
  }
}

Picture empty_picture(const View& view) {
  Picture picture;
  picture.width = view.width;
  picture.height = view.height;
  picture.background = palette::background;
  picture.window = view.window();
  return picture;
}

}  // namespace

Bounds scene_extent(const SceneData& scene) {
  Bounds extent = scenario_extent(*scene.scenario);
  auto include = [&extent](const Vec2& p, double radius) {
    if (!p.allFinite() || !std::isfinite(radius)) return;
    extent.min = extent.min.cwiseMin((p.array() - radius).matrix());
    extent.max = extent.max.cwiseMax((p.array() + radius).matrix());
  };
  for (const VehicleScene& v : scene.vehicles) {
    const double radius = v.spec->model.bounding_radius();
    if (v.plan)
      for (const Vec2& p : v.plan->points) include(p, radius);
    for (const TraceSample& s : v.track) include(Vec2(s.x, s.y), radius);
  }
  for (const CollisionEvent& c : scene.collisions) include(Vec2(c.x, c.y), 0.0);
  return extent;
}

View scene_view(const SceneData& scene, int width, int height, double margin, bool figure) {
  const float ui = std::max(1.0f, std::round(static_cast<float>(height) / 360.0f));
  double column = detail::legend_column_width(scene, figure, ui);
  // A legend column only when it leaves most of the frame to the world.
  if (column > kMaxLegendShare * width) column = 0.0;
  return fit_view(scene_extent(scene), width, height, margin, column);
}

float ui_scale(const View& view) {
  return std::max(1.0f, std::round(static_cast<float>(view.height) / 360.0f));
}

Picture build_frame_picture(const SceneData& scene, const View& view, double t) {
  const float ui = ui_scale(view);
  Picture picture = empty_picture(view);
  const Scenario& scenario = *scene.scenario;
  add_walls(scenario, view, ui, picture);
  add_obstacles(scenario, ui, picture);
  for (const VehicleScene& v : scene.vehicles)
    add_pose_marker(v, v.spec->goal, true, view, ui, picture);
  for (size_t i = 0; i < scene.vehicles.size(); ++i)
    add_trail(scene.vehicles[i], scene, i, t, ui, picture);
  add_plans(scene, view, ui, picture);
  // Where the plan wants each vehicle now: a hollow ring in its colour.
  for (const VehicleScene& v : scene.vehicles) {
    if (!v.plan) continue;
    picture.world.push_back(make_shape(
        ShapeType::line_loop, darken(v.color, 0.3),
        circle_points(position_at_time(*v.plan, t), view.metres(4.5 * ui), 16), 2.0f * ui));
  }
  for (size_t i = 0; i < scene.vehicles.size(); ++i)
    add_vehicle_body(scene.vehicles[i], vehicle_state_at(scene, i, t), ui, picture);
  add_collision_markers(scene, view, t, ui, picture);

  detail::add_vehicle_labels(scene, view, t, ui, picture);
  detail::add_overlay(scene, view, scenario.name, false, t, ui, picture);
  return picture;
}

Picture build_plan_figure(const SceneData& scene, const View& view) {
  const float ui = ui_scale(view);
  Picture picture = empty_picture(view);
  const Scenario& scenario = *scene.scenario;
  const double all_time = std::numeric_limits<double>::infinity();
  add_walls(scenario, view, ui, picture);
  add_obstacles(scenario, ui, picture);
  for (size_t i = 0; i < scene.vehicles.size(); ++i)
    add_trail(scene.vehicles[i], scene, i, all_time, ui, picture);
  add_plans(scene, view, ui, picture);
  for (const VehicleScene& v : scene.vehicles) {
    add_pose_marker(v, v.spec->start, false, view, ui, picture);
    add_pose_marker(v, v.spec->goal, true, view, ui, picture);
  }
  add_collision_markers(scene, view, all_time, ui, picture);
  detail::add_overlay(scene, view, scenario.name + ": plan", true, 0.0, ui, picture);
  return picture;
}

}  // namespace fleetbed::renders
