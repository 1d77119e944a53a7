// Pure pursuit (DESIGN.md, Tracking; the equations are in docs/execution.md).
#include "fleetbed/track/tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fleetbed {

namespace {

Vec2 unit_heading(double heading) { return {std::cos(heading), std::sin(heading)}; }

// The point at arc length s of the rear-axle path on `stretch`, for an s at or after the
// start of segment `from`: walks forward from there (the lookahead point is a few segments
// past the projection); past the stretch's end it continues along its direction of travel.
Vec2 rear_point_at_arc_length_from(const TrackedPath& path, const PathStretch& stretch, double s,
                                   std::size_t from) {
  const std::vector<PathSegment>& rear = path.rear_segments;
  if (rear.empty() || s >= stretch.rear_end_arc)
    return stretch.rear_end_point + (s - stretch.rear_end_arc) * stretch.rear_end_direction;
  std::size_t k = std::min(from, rear.size() - 1);
  if (s < rear[k].arc_start) return rear[k].start;
  while (k + 1 < stretch.end_segment && rear[k + 1].arc_start <= s) ++k;
  const PathSegment& g = rear[k];
  // (s - s_k) / |delta| without a division: |delta| / |delta|^2 (0 for a degenerate segment).
  const double f = (s - g.arc_start) * g.length * g.inverse_squared_length;
  return g.start + f * g.delta;
}

}  // namespace

namespace {

constexpr double kCertificateSlack = 1e-9;  // m kept off a margin for rounding

// The foot of p on segment g: the parameter f in [0, 1] of the closest point and its
// squared distance. The one formula of both the search and the certified projection, so
// that they give the same bits.
inline double segment_foot(const PathSegment& g, const Vec2& p, double& f) {
  f = std::clamp((p - g.start).dot(g.delta) * g.inverse_squared_length, 0.0, 1.0);
  return (p - (g.start + f * g.delta)).squaredNorm();
}

// project_onto_path(), in a form the tracker below inlines: it runs for every car at every
// step, and a call returning the projection through memory cost a tenth of the tracker.
// With `margin`, it also certifies the result (TrackerMemory::margin): *margin = (a lower
// bound on the distance from p to every other segment searched) - (the best distance), or
// -1 when the best is not strictly closest. Each segment's bound is its exact distance when
// it was projected on, and |p - m| - |delta| / 2 when the midpoint test skipped it.
// The search covers segments first ... end - 1 only (a stretch; 0 and the segment count for
// the whole path).
inline PathProjection project_segments(const TrackedPath& path,
                                       const std::vector<PathSegment>& line, const Vec2& p,
                                       std::size_t hint, double window, std::size_t first,
                                       std::size_t end, double* margin = nullptr) {
  if (margin) *margin = -1.0;
  PathProjection best;
  const std::size_t segments = end;
  if (line.empty()) {
    if (!path.has_waypoints) return best;
    best.point = path.end_point;
    best.distance = (p - best.point).norm();
    return best;
  }
  hint = std::clamp(hint, first, segments - 1);
  double best_dist2 = std::numeric_limits<double>::infinity();
  double best_dist = best_dist2;
  double best_f = 0.0;
  double others = std::numeric_limits<double>::infinity();  // bound on the other segments
  const double horizon = line[hint].arc_start + window;
  for (std::size_t k = hint; k < segments; ++k) {
    const PathSegment& g = line[k];
    // The window, but always the next segment: a hint segment longer than the window would
    // otherwise hold progress at its end forever.
    if (k > hint + 1 && g.arc_start > horizon) break;
    // Every point of the segment is within |delta| / 2 of its middle m: when |p - m| exceeds
    // the best distance by more than that, no point of it is closer (four flops instead of
    // the projection).
    const double reach = best_dist + 0.5 * g.length;
    const double to_middle2 = (p - (g.start + 0.5 * g.delta)).squaredNorm();
    if (to_middle2 > reach * reach) {
      if (margin) others = std::min(others, std::sqrt(to_middle2) - 0.5 * g.length);
      continue;
    }
    double f = 0.0;
    const double dist2 = segment_foot(g, p, f);
    // Strictly closer only: on a tie the earlier segment keeps progress from skipping ahead.
    // (Squared distances order the segments as distances do.)
    if (dist2 < best_dist2) {
      if (margin) others = std::min(others, best_dist);  // the former best is an other now
      best_dist2 = dist2;
      best_dist = std::sqrt(dist2);
      best.segment = k;
      best_f = f;
    } else if (margin) {
      others = std::min(others, std::sqrt(dist2));
    }
  }
  if (margin && others > best_dist) *margin = others - best_dist;
  const PathSegment& g = line[best.segment];
  best.point = g.start + best_f * g.delta;
  best.distance = best_dist;
  best.arc_length = g.arc_start + best_f * g.length;
  return best;
}

// The projection onto segment k alone, computed as project_segments() computes it (so with
// the same bits when k is its hint and the result).
inline PathProjection project_on_segment(const std::vector<PathSegment>& line, const Vec2& p,
                                         std::size_t k) {
  const PathSegment& g = line[k];
  double f = 0.0;
  PathProjection out;
  out.segment = k;
  out.distance = std::sqrt(segment_foot(g, p, f));
  out.point = g.start + f * g.delta;
  out.arc_length = g.arc_start + f * g.length;
  return out;
}

// The tracker's projection of `point` onto `line` (the centre's or the rear axle's
// segments): certified (TrackerMemory::margin) when it can be, searched and certified anew
// otherwise. `segment`, `anchor` and `margin` are the memory of this projection; the new
// anchor and margin are written to next_anchor and next_margin.
inline PathProjection project_tracked(const TrackedPath& path, const std::vector<PathSegment>& line,
                                      const PathStretch& stretch, const Vec2& point,
                                      std::size_t segment, const Vec2& anchor, double margin,
                                      double window, Vec2& next_anchor, double& next_margin) {
  if (margin > 0.0 && segment < stretch.end_segment &&
      4.0 * (point - anchor).squaredNorm() < margin * margin)
    return project_on_segment(line, point, segment);
  double found_margin = -1.0;
  const PathProjection found =
      project_segments(path, line, point, segment, window, stretch.first_segment,
                       stretch.end_segment, &found_margin);
  // Only a result at the hint is certified: the next search starts there, over the same window.
  next_anchor = point;
  next_margin = found.segment == segment && found_margin > kCertificateSlack
                    ? found_margin - kCertificateSlack
                    : -1.0;
  return found;
}

}  // namespace

PathProjection project_onto_path(const TrackedPath& path, const Vec2& p, std::size_t hint,
                                 double window) {
  return project_segments(path, path.segments, p, hint, window, 0, path.segments.size());
}

Vec2 point_at_arc_length(const TrackedPath& path, double s) {
  if (!path.has_waypoints) return Vec2::Zero();
  if (s <= 0.0) return path.start_point();
  const double total = path.length();
  if (s >= total) return path.end_point + (s - total) * path.end_direction;
  // First segment that starts past s; the one before it contains s (0 < s < total).
  const auto it = std::upper_bound(path.segments.begin(), path.segments.end(), s,
                                   [](double v, const PathSegment& g) { return v < g.arc_start; });
  const std::size_t k = static_cast<std::size_t>(it - path.segments.begin()) - 1;
  const PathSegment& g = path.segments[k];
  const double end = k + 1 < path.segments.size() ? path.segments[k + 1].arc_start : total;
  const double len = end - g.arc_start;
  const double f = len > 0.0 ? (s - g.arc_start) / len : 0.0;
  return g.start + f * g.delta;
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
  const std::size_t k =
      static_cast<std::size_t>(u);  // 0 < u < segments: truncation is the floor, and cheaper
  const PathSegment& g = path.segments[k];
  schedule.arc_length = g.arc_start + (u - static_cast<double>(k)) * g.length;
  schedule.speed = g.length / path.dt;
  return schedule;
}

double lookahead_distance(double speed, const TrackerParams& params) {
  return std::clamp(params.lookahead_gain * std::abs(speed), params.lookahead,
                    params.lookahead_max);
}

double pure_pursuit_curvature(double alpha, double distance) {
  if (!(distance > 0.0)) return 0.0;
  return 2.0 * std::sin(alpha) / distance;
}

double pure_pursuit_steer(double alpha, double distance, double wheelbase) {
  return std::atan(wheelbase * pure_pursuit_curvature(alpha, distance));
}

double schedule_speed(double plan_speed, double plan_arc_length, double vehicle_arc_length,
                      double speed_gain, double max_speed) {
  const double v = plan_speed + speed_gain * (plan_arc_length - vehicle_arc_length);
  return std::clamp(v, 0.0, max_speed);
}

double stopping_speed(double remaining, double decel) {
  if (!(remaining > 0.0) || !(decel > 0.0)) return 0.0;
  return std::sqrt(2.0 * decel * remaining);
}

TrackerOutput pure_pursuit(const TrackedPath& path, const VehicleModel& model,
                           const TrackerParams& params, const VehicleState& state, double t,
                           const TrackerMemory& memory) {
  const Vec2 forward = state.forward ? *state.forward : unit_heading(state.pose.heading);
  TrackerOutput out;
  out.memory = memory;
  const Vec2 centre = state.pose.position();
  const Vec2 rear_axle = centre - 0.5 * model.wheelbase * forward;
  // The stretch being tracked; a path without segments is one point, its own end.
  PathStretch point_stretch;
  point_stretch.end_point = path.end_point;
  point_stretch.end_direction = path.end_direction;
  point_stretch.rear_end_point = path.end_point - 0.5 * path.wheelbase * path.end_direction;
  point_stretch.rear_end_direction = path.end_direction;
  const bool has_stretches = memory.stretch < path.stretches.size();
  const PathStretch& stretch = has_stretches ? path.stretches[memory.stretch] : point_stretch;
  const bool last_stretch = memory.stretch + 1 >= path.stretches.size();

  // Progress: project the body centre onto the centre's path (the errors measured) and the
  // rear axle onto the rear-axle path (the steering), never behind the last projections.
  out.projection = project_tracked(path, path.segments, stretch, centre, memory.segment,
                                   memory.anchor, memory.margin, params.projection_window,
                                   out.memory.anchor, out.memory.margin);
  out.memory.segment = std::max(memory.segment, out.projection.segment);
  out.rear_projection = project_tracked(
      path, path.rear_segments, stretch, rear_axle, memory.rear_segment, memory.rear_anchor,
      memory.rear_margin, params.projection_window, out.memory.rear_anchor, out.memory.rear_margin);
  out.memory.rear_segment = std::max(memory.rear_segment, out.rear_projection.segment);
  const PlanSchedule schedule = plan_schedule_at(path, t);
  out.plan_arc_length = schedule.arc_length;
  out.schedule_error = schedule.arc_length - out.projection.arc_length;

  // What is left of the stretch, for the rear axle, along its path.
  const double remaining = stretch.rear_end_arc - out.rear_projection.arc_length;
  // At a cusp: once the vehicle has braked to a stop there (eq. PP-4 brings it to rest at
  // the end; within goal_tolerance of it), change gear and take the next stretch from its
  // start. At the goal: latch arrival once the centre is within tolerance, along the
  // centre's path and in the plane, and the car has stopped or its rear axle has reached
  // the end (so that it drives the last arc to its end instead of stopping on it).
  if (!last_stretch) {
    if (remaining <= params.goal_tolerance && std::abs(state.speed) < kCuspStopSpeed) {
      TrackerMemory next = out.memory;
      next.stretch = memory.stretch + 1;
      next.segment = path.stretches[next.stretch].first_segment;
      next.rear_segment = next.segment;
      next.margin = -1.0;
      next.rear_margin = -1.0;
      return pure_pursuit(path, model, params, state, t, next);
    }
  } else {
    const Vec2 goal = path.has_waypoints ? path.end_point : centre;
    if (!memory.arrived && stretch.end_arc - out.projection.arc_length <= params.goal_tolerance &&
        (goal - centre).squaredNorm() <= params.goal_tolerance * params.goal_tolerance &&
        (remaining <= 0.0 || std::abs(state.speed) < kCuspStopSpeed))
      out.memory.arrived = true;
  }
  out.arrived = out.memory.arrived;
  if (out.arrived) {
    out.steer_cmd = state.steer;
    out.steer_demanded = state.steer;
    out.speed_cmd = 0.0;
    return out;
  }

  // Steering: the rear-axle arc through the lookahead point (DESIGN.md; docs eq. PP-1..3),
  // l_d along the rear-axle path in the direction of travel (behind the car in reverse: the
  // arc tangent to the heading at the rear axle through it has the same curvature formula,
  // and a bicycle driven backwards on it steers the same way, w = u tan(delta) / L with
  // u < 0). Near the stretch's end l_d shrinks to what is left, down to a floor, so that the
  // point stays on the path's last arc instead of its continuation, which the car would cut
  // towards.
  const bool reverse = stretch.gear == Gear::reverse;
  const double floor = kLookaheadFloorFraction * params.lookahead;
  out.lookahead = std::min(lookahead_distance(state.speed, params), std::max(remaining, floor));
  out.lookahead_point = rear_point_at_arc_length_from(
      path, stretch, out.rear_projection.arc_length + out.lookahead, out.rear_projection.segment);
  const Vec2 to_target = out.lookahead_point - rear_axle;
  // sin(alpha) = (forward x to_target) / D, so kappa = 2 sin(alpha) / D = 2 (forward x
  // to_target) / D^2: no angle, no square root.
  const double distance2 = to_target.squaredNorm();
  const double cross = forward.x() * to_target.y() - forward.y() * to_target.x();
  out.curvature_demanded = distance2 > 0.0 ? 2.0 * cross / distance2 : 0.0;
  out.steer_demanded = std::atan(model.wheelbase * out.curvature_demanded);
  // |atan(L kappa)| > max_steer exactly when |kappa| > tan(max_steer) / L (atan is monotonic):
  // the angle just computed, without a tan per car and step.
  out.saturated = std::abs(out.steer_demanded) > model.max_steer;
  out.steer_cmd = std::clamp(out.steer_demanded, -model.max_steer, model.max_steer);

  // Speed: keep the schedule, but never faster than braking for the stretch's end allows;
  // negative in reverse.
  const double v_schedule =
      schedule_speed(schedule.speed, schedule.arc_length, out.projection.arc_length,
                     params.speed_gain, reverse ? model.max_reverse_speed : model.max_speed);
  // v_schedule >= 0, so it exceeds sqrt(2 a r) exactly when its square exceeds 2 a r: the
  // square root only when braking.
  const double decel = params.goal_decel_fraction * model.max_accel;
  out.speed_cmd = v_schedule;
  if (v_schedule * v_schedule > 2.0 * decel * remaining)
    out.speed_cmd = std::min(v_schedule, stopping_speed(remaining, decel));
  if (reverse) out.speed_cmd = -out.speed_cmd;
  return out;
}

}  // namespace fleetbed
