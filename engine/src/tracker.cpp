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
  const std::size_t segments = path.segment_count();
  if (segments == 0 || s >= path.length() || from >= segments || s < path.arc_length[from])
    return point_at_arc_length(path, s);
  std::size_t k = from;
  while (k + 1 < segments && path.arc_length[k + 1] <= s) ++k;
  const double len = path.arc_length[k + 1] - path.arc_length[k];
  const double f = len > 0.0 ? (s - path.arc_length[k]) / len : 0.0;
  return path.points[k] + f * (path.points[k + 1] - path.points[k]);
}

}  // namespace

TrackedPath make_tracked_path(const Trajectory& trajectory, double goal_heading) {
  TrackedPath path;
  path.points = trajectory.points;
  path.dt = trajectory.dt;
  path.arc_length = cumulative_arc_length(trajectory);
  path.end_direction = unit_heading(goal_heading);
  for (std::size_t k = path.points.size(); k-- > 1;) {
    const Vec2 d = path.points[k] - path.points[k - 1];
    if (d.norm() > kDegenerateSegment) {
      path.end_direction = d.normalized();
      break;
    }
  }
  return path;
}

PathProjection project_onto_path(const TrackedPath& path, const Vec2& p, std::size_t hint, double window) {
  PathProjection best;
  if (path.points.empty()) return best;
  if (path.points.size() == 1) {
    best.point = path.points.front();
    best.distance = (p - best.point).norm();
    return best;
  }
  const std::size_t segments = path.segment_count();
  hint = std::min(hint, segments - 1);
  best.distance = std::numeric_limits<double>::infinity();
  double best_dist2 = best.distance;
  const double horizon = path.arc_length[hint] + window;
  for (std::size_t k = hint; k < segments && (k == hint || path.arc_length[k] <= horizon); ++k) {
    const Vec2& a = path.points[k];
    const Vec2 d = path.points[k + 1] - a;
    const double len2 = d.squaredNorm();
    const double f = len2 > kDegenerateSegment * kDegenerateSegment ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    const Vec2 q = a + f * d;
    const double dist2 = (p - q).squaredNorm();
    // The square root only for a candidate: dist < best.distance implies dist2 < best_dist2
    // (sqrt is monotone), so this picks the same segment as comparing every distance.
    if (!(dist2 < best_dist2)) continue;
    const double dist = std::sqrt(dist2);
    // Strictly closer only: on a tie the earlier segment keeps progress from skipping ahead.
    if (dist < best.distance) {
      best_dist2 = dist2;
      best.segment = k;
      best.point = q;
      best.distance = dist;
      best.arc_length = path.arc_length[k] + f * std::sqrt(len2);
    }
  }
  return best;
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
  if (path.points.size() < 2 || t <= 0.0) return schedule;
  const double u = t / path.dt;
  const std::size_t k = static_cast<std::size_t>(std::floor(u));
  if (k + 1 >= path.points.size()) {
    schedule.arc_length = path.length();
    return schedule;
  }
  const double f = u - static_cast<double>(k);
  const double len = path.arc_length[k + 1] - path.arc_length[k];
  schedule.arc_length = path.arc_length[k] + f * len;
  schedule.speed = len / path.dt;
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
  return pure_pursuit(path, model, params, state, t, memory, model.max_curvature());
}

TrackerOutput pure_pursuit(const TrackedPath& path, const VehicleModel& model, const TrackerParams& params,
                           const VehicleState& state, double t, const TrackerMemory& memory, double max_curvature) {
  TrackerOutput out;
  out.memory = memory;
  const Vec2 centre = state.pose.position();
  const Vec2 forward = unit_heading(state.pose.heading);
  out.forward = forward;

  // Progress: project the body centre, never behind the last projection.
  out.projection = project_onto_path(path, centre, memory.segment, params.projection_window);
  out.memory.segment = std::max(memory.segment, out.projection.segment);
  const PlanSchedule schedule = plan_schedule_at(path, t);
  out.plan_arc_length = schedule.arc_length;
  out.schedule_error = schedule.arc_length - out.projection.arc_length;

  // Goal: latch arrival once the centre is within tolerance, along the path and in the plane.
  const Vec2 goal = path.points.empty() ? centre : path.points.back();
  const double remaining = path.length() - out.projection.arc_length;
  if (!memory.arrived && (goal - centre).norm() <= params.goal_tolerance && remaining <= params.goal_tolerance)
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
  // sin(alpha) = (forward x to_target) / |to_target|, so kappa = 2 sin(alpha) / D needs no angle.
  const double distance = to_target.norm();
  const double sin_alpha = distance > 0.0 ? (forward.x() * to_target.y() - forward.y() * to_target.x()) / distance : 0.0;
  out.curvature_demanded = distance > 0.0 ? 2.0 * sin_alpha / distance : 0.0;
  out.steer_demanded = std::atan(model.wheelbase * out.curvature_demanded);
  out.saturated = std::abs(out.curvature_demanded) > max_curvature;
  out.steer_cmd = std::clamp(out.steer_demanded, -model.max_steer, model.max_steer);

  // Speed: keep the schedule, but never faster than braking for the goal allows.
  const double v_schedule =
      schedule_speed(schedule.speed, schedule.arc_length, out.projection.arc_length, params.speed_gain, model.max_speed);
  const double v_stop = stopping_speed(remaining, params.goal_decel_fraction * model.max_accel);
  out.speed_cmd = std::min(v_schedule, v_stop);
  return out;
}

}  // namespace fleetbed
