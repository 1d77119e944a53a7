// The tracked path: the centre's segments, the rear-axle path and the stretches between
// cusps (docs/execution.md, "Tracker").
#include "fleetbed/track/tracker.h"

#include <algorithm>
#include <cmath>

namespace fleetbed {

namespace {

constexpr double kDegenerateSegment = 1e-9;  // m: shorter segments carry no direction

Vec2 unit_heading(double heading) { return {std::cos(heading), std::sin(heading)}; }

}  // namespace

namespace {

PathSegment make_segment(const Vec2& a, const Vec2& b, double arc_start) {
  PathSegment g;
  g.arc_start = arc_start;
  g.start = a;
  g.delta = b - a;
  const double len2 = g.delta.squaredNorm();
  if (len2 > kDegenerateSegment * kDegenerateSegment) g.inverse_squared_length = 1.0 / len2;
  g.length = std::sqrt(len2);
  return g;
}

constexpr double kRearStep = 0.005;  // m of the centre's path per step of the rear axle

// The rear axle pulled from `rear` as the centre moves from a to b: it stays `half` behind
// the centre and moves towards it (a bicycle's rear axle moves along its heading).
Vec2 pull_rear_axle(Vec2 rear, const Vec2& a, const Vec2& b, double half) {
  const double length = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / kRearStep)));
  for (int j = 1; j <= steps; ++j) {
    const Vec2 c = a + (b - a) * (static_cast<double>(j) / steps);
    const Vec2 d = c - rear;
    const double n = d.norm();
    if (n > kDegenerateSegment) rear = c - (half / n) * d;
  }
  return rear;
}

// The rear-axle waypoints of each segment of the stretch (first and last waypoint) of
// make_tracked_path(): start[k] and end[k] of segment k.
void rear_stretch(const std::vector<Vec2>& c, const GearStretch& g, const Vec2& seed_heading,
                  double half, std::vector<Vec2>& start, std::vector<Vec2>& end) {
  if (g.gear == Gear::forward) {
    Vec2 r = c[g.first] - half * seed_heading;
    for (std::size_t k = g.first; k < g.last; ++k) {
      start[k] = r;
      r = pull_rear_axle(r, c[k], c[k + 1], half);
      end[k] = r;
    }
  } else {
    Vec2 r = c[g.last] - half * seed_heading;
    for (std::size_t k = g.last; k-- > g.first;) {
      end[k] = r;
      r = pull_rear_axle(r, c[k + 1], c[k], half);
      start[k] = r;
    }
  }
}

// The unit vector of the first (from_end: last) non-degenerate chord of waypoints
// first ... last, or `fallback`.
Vec2 chord_direction(const std::vector<Vec2>& c, std::size_t first, std::size_t last, bool from_end,
                     const Vec2& fallback) {
  for (std::size_t j = 0; j < last - first; ++j) {
    const std::size_t k = from_end ? last - 1 - j : first + j;
    const Vec2 d = c[k + 1] - c[k];
    if (d.norm() > kDegenerateSegment) return d.normalized();
  }
  return fallback;
}

}  // namespace

TrackedPath make_tracked_path(const Trajectory& trajectory, double goal_heading) {
  return make_tracked_path(trajectory, goal_heading, goal_heading, 0.0);
}

TrackedPath make_tracked_path(const Trajectory& trajectory, double start_heading,
                              double goal_heading, double wheelbase) {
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
  for (std::size_t k = 0; k + 1 < points.size(); ++k)
    path.segments.push_back(make_segment(points[k], points[k + 1], arc_length[k]));
  for (std::size_t k = points.size(); k-- > 1;) {
    const Vec2 d = points[k] - points[k - 1];
    if (d.norm() > kDegenerateSegment) {
      path.end_direction = d.normalized();
      break;
    }
  }
  const std::vector<GearStretch> stretches = gear_stretches(trajectory);
  // The rear-axle path: per stretch, pulled along behind the centre (header).
  path.wheelbase = wheelbase;
  const double half = 0.5 * wheelbase;
  std::vector<Vec2> rear_start(path.segments.size()), rear_end(path.segments.size());
  for (std::size_t i = 0; i < stretches.size(); ++i) {
    const GearStretch& g = stretches[i];
    Vec2 seed;
    if (g.gear == Gear::forward)
      seed = i == 0 ? unit_heading(start_heading)
                    : chord_direction(points, g.first, g.last, false, unit_heading(goal_heading));
    else
      seed = i + 1 == stretches.size()
                 ? unit_heading(goal_heading)
                 : -chord_direction(points, g.first, g.last, true, -unit_heading(goal_heading));
    rear_stretch(points, g, seed, half, rear_start, rear_end);
  }
  double rear_arc = 0.0;
  path.rear_segments.reserve(path.segments.size());
  for (std::size_t k = 0; k < path.segments.size(); ++k) {
    path.rear_segments.push_back(make_segment(rear_start[k], rear_end[k], rear_arc));
    rear_arc += path.rear_segments.back().length;
  }
  for (const GearStretch& g : stretches) {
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
    const PathSegment& last = path.rear_segments[g.last - 1];
    st.rear_end_arc = last.arc_start + last.length;
    st.rear_end_point = last.start + last.delta;
    st.rear_end_direction = st.end_direction;
    for (std::size_t k = g.last; k-- > g.first;) {
      if (path.rear_segments[k].length > kDegenerateSegment) {
        st.rear_end_direction = path.rear_segments[k].delta / path.rear_segments[k].length;
        break;
      }
    }
    path.stretches.push_back(st);
  }
  return path;
}

}  // namespace fleetbed
