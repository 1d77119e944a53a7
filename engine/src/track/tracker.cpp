// Pure pursuit (DESIGN.md, Tracking; the equations are in docs/execution.md).
#include "fleetbed/track/tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fleetbed {

namespace {

constexpr double kDegenerateSegment = 1e-9;  // m: shorter segments carry no direction

Vec2 unit_heading(double heading) { return {std::cos(heading), std::sin(heading)}; }

// point_at_arc_length() on `stretch` for an s at or after the start of segment `from`:
// walks forward from there instead of searching the whole path (the lookahead point is a few
// segments past the projection); past the stretch's end it continues along its direction.
Vec2 point_at_arc_length_from(const TrackedPath& path, const PathStretch& stretch, double s,
                              std::size_t from) {
  const std::size_t segments = path.segments.size();
  if (segments != 0 && s >= stretch.end_arc)
    return stretch.end_point + (s - stretch.end_arc) * stretch.end_direction;
  if (segments == 0 || from >= segments || s < path.segments[from].arc_start)
    return point_at_arc_length(path, s);
  std::size_t k = from;
  while (k + 1 < segments && path.segments[k + 1].arc_start <= s) ++k;
  const PathSegment& g = path.segments[k];
  // (s - s_k) / |delta| without a division: |delta| / |delta|^2 (0 for a degenerate segment).
  const double f = (s - g.arc_start) * g.length * g.inverse_squared_length;
  return g.start + f * g.delta;
}

}  // namespace

TrackedPath make_tracked_path(const Trajectory& trajectory, double goal_heading) {
  const std::vector<Vec2>& points = trajectory.points;
  const std::vector<double> arc_length = cumulative_arc_length(trajectory);
  TrackedPath path;
  path.dt = trajectory.dt;
  path.end_direction = unit_heading(goal_heading);
  if (points.empty()) return path;
  path.has_waypoints = true;
  path.total_length = arc_length.back();
  path.end_point = points.back();
  path.segments.reserve(points.size() - 1);
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    PathSegment g;
    g.arc_start = arc_length[k];
    g.start = points[k];
    g.delta = points[k + 1] - points[k];
    const double len2 = g.delta.squaredNorm();
    if (len2 > kDegenerateSegment * kDegenerateSegment) g.inverse_squared_length = 1.0 / len2;
    g.length = std::sqrt(len2);
    path.segments.push_back(g);
  }
  for (std::size_t k = points.size(); k-- > 1;) {
    const Vec2 d = points[k] - points[k - 1];
    if (d.norm() > kDegenerateSegment) {
      path.end_direction = d.normalized();
      break;
    }
  }
  for (const GearStretch& g : gear_stretches(trajectory)) {
    PathStretch st;
    st.first_segment = g.first;
    st.end_segment = g.last;
    st.gear = g.gear;
    st.end_arc = arc_length[g.last];
    st.end_point = points[g.last];
    // Travel past the end: its last segment that has a direction, else the goal heading's
    // in its gear (the whole path's end_direction for a forward last stretch).
    if (g.last + 1 == points.size() && g.gear == Gear::forward) {
      st.end_direction = path.end_direction;
    } else {
      st.end_direction = gear_sign(g.gear) * unit_heading(goal_heading);
      for (std::size_t k = g.last; k > g.first; --k) {
        const Vec2 d = points[k] - points[k - 1];
        if (d.norm() > kDegenerateSegment) {
          st.end_direction = d.normalized();
          break;
        }
      }
    }
    path.stretches.push_back(st);
  }
  return path;
}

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
inline PathProjection project_segments(const TrackedPath& path, const Vec2& p, std::size_t hint,
                                       double window, std::size_t first, std::size_t end,
                                       double* margin = nullptr) {
  if (margin) *margin = -1.0;
  PathProjection best;
  const std::size_t segments = end;
  if (path.segments.empty()) {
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
  const double horizon = path.segments[hint].arc_start + window;
  for (std::size_t k = hint; k < segments; ++k) {
    const PathSegment& g = path.segments[k];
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
  const PathSegment& g = path.segments[best.segment];
  best.point = g.start + best_f * g.delta;
  best.distance = best_dist;
  best.arc_length = g.arc_start + best_f * g.length;
  return best;
}

// The projection onto segment k alone, computed as project_segments() computes it (so with
// the same bits when k is its hint and the result).
inline PathProjection project_on_segment(const TrackedPath& path, const Vec2& p, std::size_t k) {
  const PathSegment& g = path.segments[k];
  double f = 0.0;
  PathProjection out;
  out.segment = k;
  out.distance = std::sqrt(segment_foot(g, p, f));
  out.point = g.start + f * g.delta;
  out.arc_length = g.arc_start + f * g.length;
  return out;
}

// The tracker's projection: certified (TrackerMemory::margin) when it can be, searched and
// certified anew otherwise.
inline PathProjection project_tracked(const TrackedPath& path, const PathStretch& stretch,
                                      const Vec2& centre, const TrackerMemory& memory,
                                      double window, TrackerMemory& next) {
  if (memory.margin > 0.0 && memory.segment < stretch.end_segment &&
      4.0 * (centre - memory.anchor).squaredNorm() < memory.margin * memory.margin)
    return project_on_segment(path, centre, memory.segment);
  double margin = -1.0;
  const PathProjection found = project_segments(
      path, centre, memory.segment, window, stretch.first_segment, stretch.end_segment, &margin);
  // Only a result at the hint is certified: the next search starts there, over the same window.
  next.anchor = centre;
  next.margin = found.segment == memory.segment && margin > kCertificateSlack
                    ? margin - kCertificateSlack
                    : -1.0;
  return found;
}

}  // namespace

PathProjection project_onto_path(const TrackedPath& path, const Vec2& p, std::size_t hint,
                                 double window) {
  return project_segments(path, p, hint, window, 0, path.segments.size());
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
  // The stretch being tracked; a path without segments is one point, its own end.
  PathStretch point_stretch;
  point_stretch.end_point = path.end_point;
  point_stretch.end_direction = path.end_direction;
  const bool has_stretches = memory.stretch < path.stretches.size();
  const PathStretch& stretch = has_stretches ? path.stretches[memory.stretch] : point_stretch;
  const bool last_stretch = memory.stretch + 1 >= path.stretches.size();

  // Progress: project the body centre onto the stretch, never behind the last projection.
  out.projection =
      project_tracked(path, stretch, centre, memory, params.projection_window, out.memory);
  out.memory.segment = std::max(memory.segment, out.projection.segment);
  const PlanSchedule schedule = plan_schedule_at(path, t);
  out.plan_arc_length = schedule.arc_length;
  out.schedule_error = schedule.arc_length - out.projection.arc_length;

  // The stretch's end. At a cusp: once the vehicle has braked to a stop there (eq. PP-4
  // brings it to rest at the end; within goal_tolerance of it along the path), change gear
  // and take the next stretch from its start. At the goal: latch arrival once the centre
  // is within tolerance, along the path and in the plane.
  const double remaining = stretch.end_arc - out.projection.arc_length;
  if (!last_stretch) {
    if (remaining <= params.goal_tolerance && std::abs(state.speed) < kCuspStopSpeed) {
      TrackerMemory next = out.memory;
      next.stretch = memory.stretch + 1;
      next.segment = path.stretches[next.stretch].first_segment;
      next.margin = -1.0;
      return pure_pursuit(path, model, params, state, t, next);
    }
  } else {
    const Vec2 goal = path.has_waypoints ? path.end_point : centre;
    if (!memory.arrived && remaining <= params.goal_tolerance &&
        (goal - centre).squaredNorm() <= params.goal_tolerance * params.goal_tolerance)
      out.memory.arrived = true;
  }
  out.arrived = out.memory.arrived;
  if (out.arrived) {
    out.steer_cmd = state.steer;
    out.steer_demanded = state.steer;
    out.speed_cmd = 0.0;
    return out;
  }

  // Steering: the rear-axle arc through the lookahead point (DESIGN.md; docs eq. PP-1..3).
  // In reverse the point lies behind the car, l_d + L past the centre's projection (about
  // l_d + L/2 behind the rear axle, as it is ahead of it in forward); the arc tangent to the
  // heading at the rear axle through it has the same curvature formula, and a bicycle
  // driven backwards on it steers the same way (w = u tan(delta) / L with u < 0).
  const bool reverse = stretch.gear == Gear::reverse;
  out.lookahead = lookahead_distance(state.speed, params);
  const double ahead = reverse ? out.lookahead + model.wheelbase : out.lookahead;
  out.lookahead_point = point_at_arc_length_from(path, stretch, out.projection.arc_length + ahead,
                                                 out.projection.segment);
  const Vec2 rear_axle = centre - 0.5 * model.wheelbase * forward;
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
