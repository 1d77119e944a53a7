#include "fleetbed/core/trajectory.h"

#include <algorithm>
#include <cmath>

namespace fleetbed {

std::vector<GearStretch> gear_stretches(const Trajectory& tr) {
  std::vector<GearStretch> stretches;
  const size_t n = tr.points.size();
  if (n < 2) return stretches;
  GearStretch current{0, 1, tr.gear(0)};
  for (size_t k = 1; k + 1 < n; ++k) {
    if (tr.gear(k) != current.gear) {
      stretches.push_back(current);
      current = GearStretch{k, k, tr.gear(k)};
    }
    current.last = k + 1;
  }
  stretches.push_back(current);
  return stretches;
}

bool is_cusp(const Trajectory& tr, size_t k) {
  return k > 0 && k + 1 < tr.points.size() && tr.gear(k - 1) != tr.gear(k);
}

Vec2 unfolded_next(const Trajectory& tr, size_t k) { return 2.0 * tr.points[k] - tr.points[k + 1]; }

std::vector<double> waypoint_headings(const Trajectory& tr, double start_heading,
                                      double goal_heading, double wheelbase) {
  const size_t n = tr.points.size();
  std::vector<double> h(n, start_heading);
  if (n == 0) return h;
  double previous = start_heading;
  for (size_t k = 1; k + 1 < n; ++k) {
    const Vec2 next = is_cusp(tr, k) ? unfolded_next(tr, k) : tr.points[k + 1];
    const Vec2 chord = next - tr.points[k - 1];
    if (chord.norm() > 1e-9) {
      // In reverse the car faces away from its motion (the gear it arrives in at a cusp),
      // and its centre trails the rear axle: the slip turns the other way.
      const double slip =
          wheelbase > 0.0 ? bicycle_slip(interior_curvature(tr, k), wheelbase) : 0.0;
      previous = std::atan2(chord.y(), chord.x());
      if (tr.gear(k - 1) == Gear::reverse)
        previous = wrap_angle(previous + kPi + slip);
      else if (slip != 0.0)
        previous = wrap_angle(previous - slip);
    }
    h[k] = previous;
  }
  h.back() = goal_heading;
  h.front() = start_heading;
  return h;
}

double bicycle_slip(double kappa_centre, double wheelbase) {
  if (!(wheelbase > 0.0)) return 0.0;
  return std::asin(std::clamp(0.5 * wheelbase * kappa_centre, -1.0, 1.0));
}

// A waypoint closer than this to an end (m) is the vehicle still standing there.
constexpr double kSamePoint = 1e-9;

// The direction of motion of a car facing `heading` in `gear` (rad).
double motion_heading(double heading, Gear gear) {
  return gear == Gear::reverse ? heading + kPi : heading;
}

EndCurvatures end_curvatures(const Trajectory& tr, double start_heading, double goal_heading) {
  EndCurvatures c;
  const std::vector<Vec2>& q = tr.points;
  if (q.size() < 2) return c;
  for (size_t k = 1; k < q.size(); ++k) {
    if ((q[k] - q.front()).norm() <= kSamePoint) continue;
    c.start = tangent_arc_curvature(q.front(), motion_heading(start_heading, tr.gear(k - 1)), q[k]);
    break;
  }
  // Driven backwards from the goal the arc turns the other way.
  for (size_t k = q.size() - 1; k-- > 0;) {
    if ((q[k] - q.back()).norm() <= kSamePoint) continue;
    c.goal = -tangent_arc_curvature(q.back(), motion_heading(goal_heading, tr.gear(k)) + kPi, q[k]);
    break;
  }
  return c;
}

double interior_curvature(const Trajectory& tr, size_t k) {
  if (!is_cusp(tr, k)) return menger_curvature(tr.points[k - 1], tr.points[k], tr.points[k + 1]);
  // A car that waited at the cusp arrived from the last waypoint it stood elsewhere.
  size_t before = k - 1;
  while (before > 0 && (tr.points[before] - tr.points[k]).norm() <= kSamePoint) --before;
  return menger_curvature(tr.points[before], tr.points[k], unfolded_next(tr, k));
}

std::vector<double> waypoint_curvatures(const Trajectory& tr) {
  const size_t n = tr.points.size();
  std::vector<double> c(n, 0.0);
  for (size_t k = 1; k + 1 < n; ++k) c[k] = interior_curvature(tr, k);
  if (tr.end_headings && n >= 2) {
    const EndCurvatures ends = end_curvatures(tr, tr.end_headings->start, tr.end_headings->goal);
    c.front() = ends.start;
    c.back() = ends.goal;
  }
  return c;
}

std::vector<double> cumulative_arc_length(const Trajectory& tr) {
  std::vector<double> s(tr.points.size(), 0.0);
  for (size_t k = 1; k < tr.points.size(); ++k)
    s[k] = s[k - 1] + (tr.points[k] - tr.points[k - 1]).norm();
  return s;
}

double path_length(const Trajectory& tr) {
  const auto s = cumulative_arc_length(tr);
  return s.empty() ? 0.0 : s.back();
}

Vec2 position_at_time(const Trajectory& tr, double t) {
  if (tr.points.empty()) return Vec2::Zero();
  if (t <= 0.0 || tr.points.size() == 1) return tr.points.front();
  const double u = t / tr.dt;
  const size_t k = static_cast<size_t>(std::floor(u));
  if (k + 1 >= tr.points.size()) return tr.points.back();
  const double f = u - static_cast<double>(k);
  return (1.0 - f) * tr.points[k] + f * tr.points[k + 1];
}

}  // namespace fleetbed
