// Pure pursuit (DESIGN.md, Tracking; the equations are in docs/execution.md).
#include "fleetbed/tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fleetbed {

namespace {

constexpr double kDegenerateSegment = 1e-9;  // m: shorter segments carry no direction

Vec2 unit_heading(double heading) { return {std::cos(heading), std::sin(heading)}; }

// point_at_arc_length() for an s at or after the start of segment `from`: walks forward
// from there instead of searching the whole path (the lookahead point is a few segments
// past the projection).
Vec2 point_at_arc_length_from(const TrackedPath& path, double s, std::size_t from) {
  const std::size_t segments = path.segments.size();
  if (segments == 0 || s >= path.total_length || from >= segments || s < path.segments[from].arc_start)
    return point_at_arc_length(path, s);
  std::size_t k = from;
  while (k + 1 < segments && path.segments[k + 1].arc_start <= s) ++k;
  const PathSegment& g = path.segments[k];
  // (s - s_k) / |delta| without a division: |delta| / |delta|^2 (0 for a degenerate segment).
  const double f = (s - g.arc_start) * g.length * g.inverse_squared_length;
  return g.start + f * g.delta;
}

}  // namespace

TrackedPath make_tracked_path(const Trajectory& trajectory, double goal_heading,
                              std::pmr::memory_resource* segment_memory) {
  // The segment table's memory is fixed when the vector is built (a polymorphic allocator
  // does not follow assignment), so it is built in place.
  TrackedPath path{std::vector<Vec2>{}, std::vector<double>{}, std::pmr::vector<PathSegment>(segment_memory)};
  path.points = trajectory.points;
  path.dt = trajectory.dt;
  path.arc_length = cumulative_arc_length(trajectory);
  path.end_direction = unit_heading(goal_heading);
  if (!path.points.empty()) {
    path.total_length = path.arc_length.back();
    path.end_point = path.points.back();
  }
  path.segments.reserve(path.points.size());
  for (std::size_t k = 0; k + 1 < path.points.size(); ++k) {
    PathSegment g;
    g.arc_start = path.arc_length[k];
    g.start = path.points[k];
    g.delta = path.points[k + 1] - path.points[k];
    const double len2 = g.delta.squaredNorm();
    if (len2 > kDegenerateSegment * kDegenerateSegment) g.inverse_squared_length = 1.0 / len2;
    g.length = std::sqrt(len2);
    path.segments.push_back(g);
  }
  for (std::size_t k = path.points.size(); k-- > 1;) {
    const Vec2 d = path.points[k] - path.points[k - 1];
    if (d.norm() > kDegenerateSegment) {
      path.end_direction = d.normalized();
      break;
    }
  }
  return path;
}

namespace {

// project_onto_path(), in a form the tracker below inlines: it runs for every car at every
// step, and a call returning the projection through memory cost a tenth of the tracker.
inline PathProjection project_segments(const TrackedPath& path, const Vec2& p,
                                      std::size_t hint, double window) {
  PathProjection best;
  if (path.points.empty()) return best;
  if (path.points.size() == 1) {
    best.point = path.points.front();
    best.distance = (p - best.point).norm();
    return best;
  }
  const std::size_t segments = path.segment_count();
  hint = std::min(hint, segments - 1);
  double best_dist2 = std::numeric_limits<double>::infinity();
  double best_dist = best_dist2;
  double best_f = 0.0;
  const double horizon = path.segments[hint].arc_start + window;
  for (std::size_t k = hint; k < segments; ++k) {
    const PathSegment& g = path.segments[k];
    if (k > hint && g.arc_start > horizon) break;
    // Every point of the segment is within |delta| / 2 of its middle m: when |p - m| exceeds
    // the best distance by more than that, no point of it is closer (four flops instead of
    // the projection).
    const double reach = best_dist + 0.5 * g.length;
    if ((p - (g.start + 0.5 * g.delta)).squaredNorm() > reach * reach) continue;
    const double f = std::clamp((p - g.start).dot(g.delta) * g.inverse_squared_length, 0.0, 1.0);
    const double dist2 = (p - (g.start + f * g.delta)).squaredNorm();
    // Strictly closer only: on a tie the earlier segment keeps progress from skipping ahead.
    // (Squared distances order the segments as distances do.)
    if (dist2 < best_dist2) {
      best_dist2 = dist2;
      best_dist = std::sqrt(dist2);
      best.segment = k;
      best_f = f;
    }
  }
  const PathSegment& g = path.segments[best.segment];
  best.point = g.start + best_f * g.delta;
  best.distance = best_dist;
  best.arc_length = g.arc_start + best_f * g.length;
  return best;
}

}  // namespace

PathProjection project_onto_path(const TrackedPath& path, const Vec2& p, std::size_t hint, double window) {
  return project_segments(path, p, hint, window);
}

Vec2 point_at_arc_length(const TrackedPath& path, double s) {
  if (path.points.empty()) return Vec2::Zero();
  if (s <= 0.0) return path.points.front();
  const double total = path.length();
  if (s >= total) return path.points.back() + (s - total) * path.end_direction;
  // First waypoint whose arc length exceeds s; the segment before it contains s.
  const auto it = std::upper_bound(path.arc_length.begin(), path.arc_length.end(), s);
  const std::size_t k = static_cast<std::size_t>(it - path.arc_length.begin()) - 1;
  const double len = path.arc_length[k + 1] - path.arc_length[k];
  const double f = len > 0.0 ? (s - path.arc_length[k]) / len : 0.0;
  return path.points[k] + f * (path.points[k + 1] - path.points[k]);
}

PlanSchedule plan_schedule_at(const TrackedPath& path, double t) {
  PlanSchedule schedule;
  const std::size_t segments = path.segments.size();
  if (segments == 0 || !(t > 0.0)) return schedule;
  const double u = t / path.dt;
  if (!(u < static_cast<double>(segments))) {  // at or past the last waypoint
    schedule.arc_length = path.length();
    return schedule;
  }
  const std::size_t k = static_cast<std::size_t>(u);  // 0 < u < segments: truncation is the floor, and cheaper
  const PathSegment& g = path.segments[k];
  schedule.arc_length = g.arc_start + (u - static_cast<double>(k)) * g.length;
  schedule.speed = g.length / path.dt;
  return schedule;
}

double lookahead_distance(double speed, const TrackerParams& params) {
  return std::clamp(params.lookahead_gain * std::abs(speed), params.lookahead, params.lookahead_max);
}

double pure_pursuit_curvature(double alpha, double distance) {
  if (!(distance > 0.0)) return 0.0;
  return 2.0 * std::sin(alpha) / distance;
}

double pure_pursuit_steer(double alpha, double distance, double wheelbase) {
  return std::atan(wheelbase * pure_pursuit_curvature(alpha, distance));
}

double schedule_speed(double plan_speed, double plan_arc_length, double vehicle_arc_length, double speed_gain,
                      double max_speed) {
  const double v = plan_speed + speed_gain * (plan_arc_length - vehicle_arc_length);
  return std::clamp(v, 0.0, max_speed);
}

double stopping_speed(double remaining, double decel) {
  if (!(remaining > 0.0) || !(decel > 0.0)) return 0.0;
  return std::sqrt(2.0 * decel * remaining);
}

TrackerOutput pure_pursuit(const TrackedPath& path, const VehicleModel& model, const TrackerParams& params,
                           const VehicleState& state, double t, const TrackerMemory& memory) {
  return pure_pursuit(path, model, params, state, unit_heading(state.pose.heading), t, memory, model.max_curvature());
}

TrackerOutput pure_pursuit(const TrackedPath& path, const VehicleModel& model, const TrackerParams& params,
                           const VehicleState& state, const Vec2& forward, double t, const TrackerMemory& memory,
                           double max_curvature) {
  TrackerOutput out;
  out.memory = memory;
  const Vec2 centre = state.pose.position();

  // Progress: project the body centre, never behind the last projection.
  out.projection = project_segments(path, centre, memory.segment, params.projection_window);
  out.memory.segment = std::max(memory.segment, out.projection.segment);
  const PlanSchedule schedule = plan_schedule_at(path, t);
  out.plan_arc_length = schedule.arc_length;
  out.schedule_error = schedule.arc_length - out.projection.arc_length;

  // Goal: latch arrival once the centre is within tolerance, along the path and in the plane.
  const Vec2 goal = path.points.empty() ? centre : path.end_point;
  const double remaining = path.length() - out.projection.arc_length;
  if (!memory.arrived && remaining <= params.goal_tolerance &&
      (goal - centre).squaredNorm() <= params.goal_tolerance * params.goal_tolerance)
    out.memory.arrived = true;
  out.arrived = out.memory.arrived;
  if (out.arrived) {
    out.steer_cmd = state.steer;
    out.steer_demanded = state.steer;
    out.speed_cmd = 0.0;
    return out;
  }

  // Steering: the rear-axle arc through the lookahead point (DESIGN.md; docs eq. PP-1..3).
  out.lookahead = lookahead_distance(state.speed, params);
  out.lookahead_point = point_at_arc_length_from(path, out.projection.arc_length + out.lookahead, out.projection.segment);
  const Vec2 rear_axle = centre - 0.5 * model.wheelbase * forward;
  const Vec2 to_target = out.lookahead_point - rear_axle;
  // sin(alpha) = (forward x to_target) / D, so kappa = 2 sin(alpha) / D = 2 (forward x
  // to_target) / D^2: no angle, no square root.
  const double distance2 = to_target.squaredNorm();
  const double cross = forward.x() * to_target.y() - forward.y() * to_target.x();
  out.curvature_demanded = distance2 > 0.0 ? 2.0 * cross / distance2 : 0.0;
  out.steer_demanded = std::atan(model.wheelbase * out.curvature_demanded);
  out.saturated = std::abs(out.curvature_demanded) > max_curvature;
  out.steer_cmd = std::clamp(out.steer_demanded, -model.max_steer, model.max_steer);

  // Speed: keep the schedule, but never faster than braking for the goal allows.
  const double v_schedule =
      schedule_speed(schedule.speed, schedule.arc_length, out.projection.arc_length, params.speed_gain, model.max_speed);
  // v_schedule >= 0, so it exceeds sqrt(2 a r) exactly when its square exceeds 2 a r: the
  // square root only when braking.
  const double decel = params.goal_decel_fraction * model.max_accel;
  out.speed_cmd = v_schedule;
  if (v_schedule * v_schedule > 2.0 * decel * remaining)
    out.speed_cmd = std::min(v_schedule, stopping_speed(remaining, decel));
  return out;
}

}  // namespace fleetbed
