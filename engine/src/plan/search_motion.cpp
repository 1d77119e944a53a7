#include "plan/search_motion.h"

#include <algorithm>
#include <cmath>

namespace fleetbed::search {

Pose drive(const Pose& from, double kappa, double length) {
  if (kappa == 0.0)
    return {from.x + length * std::cos(from.heading), from.y + length * std::sin(from.heading),
            from.heading};
  // A circular arc of radius 1 / kappa about the centre of turning beside the pose.
  const double heading = from.heading + kappa * length;
  return {from.x + (std::sin(heading) - std::sin(from.heading)) / kappa,
          from.y - (std::cos(heading) - std::cos(from.heading)) / kappa, wrap_angle(heading)};
}

Pose body_pose(const Pose& path, double kappa, double wheelbase) {
  const double slip = bicycle_slip(kappa, wheelbase);
  if (slip == 0.0) return path;
  return {path.x, path.y, wrap_angle(path.heading - slip)};
}

Pose path_pose(const Pose& body, double slip) {
  return {body.x, body.y, wrap_angle(body.heading + slip)};
}

void stand(Samples& s, std::size_t first, std::size_t count, double heading) {
  for (std::size_t i = first; i < first + count && i < s.poses.size(); ++i)
    s.poses[i].heading = heading;
}

// Motions ----------------------------------------------------------------------------------

double motion_distance(const Motion& m, int j, double dt) {
  if (m.moves <= 0 || j <= 0) return 0.0;
  const double ramp_time = m.moves * dt;
  if (m.creep) {
    // Up to v1 at v1 / ramp_time, then down again at the same rate: s = a t^2 / 2 per half.
    const double a = m.v1 / ramp_time;
    const int up = std::min(j, m.moves);
    const double t_up = up * dt;
    const double t_down = std::min(j - up, m.moves) * dt;
    return 0.5 * a * t_up * t_up + m.v1 * t_down - 0.5 * a * t_down * t_down;
  }
  const double t = std::min(j, m.moves) * dt;
  const double a = (m.v1 - m.v0) / ramp_time;
  return m.v0 * t + 0.5 * a * t * t;
}

int motion_samples(const Motion& m) { return m.creep ? 2 * m.moves : m.moves; }

void append_motion(const Pose& from, Gear previous, const Motion& m, double dt, Samples& out,
                   double wheelbase) {
  for (int j = 0; j < m.dwell; ++j) {
    out.poses.push_back(from);
    out.gears.push_back(previous);
  }
  const double sign = gear_sign(m.gear);
  const int n = motion_samples(m);
  for (int j = 1; j <= n; ++j) {
    out.poses.push_back(
        body_pose(drive(from, m.kappa, sign * motion_distance(m, j, dt)), m.kappa, wheelbase));
    out.gears.push_back(m.gear);
  }
}

void append_placed(const Pose& from, const Samples& local, Samples& out) {
  const double c = std::cos(from.heading);
  const double s = std::sin(from.heading);
  for (const Pose& p : local.poses)
    out.poses.push_back({from.x + c * p.x - s * p.y, from.y + s * p.x + c * p.y,
                         wrap_angle(from.heading + p.heading)});
  out.gears.insert(out.gears.end(), local.gears.begin(), local.gears.end());
}

// The shot's profile ------------------------------------------------------------------------

namespace {

/// A speed profile over `length` m that lasts a whole number of samples: from v_start to
/// the peak at `accel` (up from rest, or down from cruise), the peak held, and down to rest
/// at `accel`, so that the stop falls on a sample and the last sample moves accel dt^2 / 2.
struct Trapezoid {
  double v_start = 0.0, peak = 0.0, accel = 0.0;
  double t_change = 0.0, t_hold = 0.0, t_down = 0.0;
  double d_change = 0.0, d_hold = 0.0, length = 0.0;
  int samples = 0;

  // Distance driven by time t (m), the length from the stop on.
  double distance(double t) const {
    const double a = peak >= v_start ? accel : -accel;
    if (t <= t_change) return v_start * t + 0.5 * a * t * t;
    if (t <= t_change + t_hold) return d_change + peak * (t - t_change);
    const double u = std::min(t - t_change - t_hold, t_down);
    return std::min(length, d_change + d_hold + peak * u - 0.5 * accel * u * u);
  }
};

// nullopt when the stretch cannot brake from v_start to rest within its length.
std::optional<Trapezoid> trapezoid(double length, double v_start, double speed, double accel,
                                   double dt) {
  Trapezoid p;
  p.v_start = v_start;
  p.accel = accel;
  p.length = length;
  const double braking = v_start * v_start / (2.0 * accel);
  if (v_start > 0.0 && length < braking * (1.0 - 1e-12)) return std::nullopt;
  // The quickest profile, then its duration rounded up to whole samples.
  const double quickest = v_start > 0.0
                              ? length / v_start + v_start / (2.0 * accel)
                              : (length >= speed * speed / accel ? length / speed + speed / accel
                                                                 : 2.0 * std::sqrt(length / accel));
  p.samples = std::max(1, static_cast<int>(std::ceil(quickest / dt - 1e-9)));
  const double duration = p.samples * dt;
  if (v_start > 0.0) {
    // Down from cruise to the peak, held, down to rest: length = braking + peak * hold.
    p.t_hold = std::max(0.0, duration - v_start / accel);
    p.peak = p.t_hold > 0.0 ? std::clamp((length - braking) / p.t_hold, 0.0, v_start) : 0.0;
    p.t_change = (v_start - p.peak) / accel;
    p.d_change = (v_start * v_start - p.peak * p.peak) / (2.0 * accel);
  } else {
    // Up to the peak, held, down: length = peak * duration - peak^2 / accel, the lower root.
    const double disc = std::max(0.0, accel * accel * duration * duration - 4.0 * accel * length);
    p.peak = std::min(speed, 0.5 * (accel * duration - std::sqrt(disc)));
    p.t_change = p.peak / accel;
    p.d_change = p.peak * p.peak / (2.0 * accel);
    p.t_hold = std::max(0.0, duration - 2.0 * p.t_change);
  }
  p.t_down = p.peak / accel;
  p.d_hold = p.peak * p.t_hold;
  return p;
}

}  // namespace

std::optional<Samples> sample_curve(const Pose& from, Gear gear,
                                    const std::vector<CurvePiece>& pieces,
                                    const ShotProfile& profile, double dt) {
  Samples s;
  if (pieces.empty() && profile.v0 > 0.0) return std::nullopt;  // at the goal, but moving
  Pose at = from;
  double slip = profile.start_slip;  // of the body standing at `at`
  for (std::size_t first = 0; first < pieces.size();) {
    // The stretch: pieces first ... last - 1 of one gear.
    const Gear stretch_gear = pieces[first].length >= 0.0 ? Gear::forward : Gear::reverse;
    std::size_t last = first;
    double length = 0.0;
    while (last < pieces.size() &&
           (pieces[last].length >= 0.0 ? Gear::forward : Gear::reverse) == stretch_gear)
      length += std::abs(pieces[last++].length);
    const bool opening = first == 0;
    if (opening && profile.v0 > 0.0 && stretch_gear != gear) return std::nullopt;
    if (stretch_gear != gear && (!opening || profile.dwell_first))
      for (int j = 0; j < profile.dwell; ++j) {
        s.poses.push_back({at.x, at.y, wrap_angle(at.heading - slip)});
        s.gears.push_back(gear);
      }
    gear = stretch_gear;
    const double speed = gear == Gear::forward ? profile.forward_speed : profile.reverse_speed;
    if (length < profile.min_stretch) return std::nullopt;
    if (last < pieces.size() &&
        !(pieces[last - 1].kappa == 0.0 &&
          std::abs(pieces[last - 1].length) >= profile.cusp_straight * (1.0 - 1e-9)))
      return std::nullopt;
    const auto p = trapezoid(length, opening ? profile.v0 : 0.0, speed, profile.accel, dt);
    if (!p) return std::nullopt;
    // The start pose of every piece, and the stretch's end exactly at its last piece's end.
    std::vector<Pose> starts{at};
    std::vector<double> arc{0.0};
    for (std::size_t i = first; i < last; ++i) {
      starts.push_back(drive(starts.back(), pieces[i].kappa, pieces[i].length));
      arc.push_back(arc.back() + std::abs(pieces[i].length));
    }
    const int n = p->samples;
    const double sign = gear_sign(gear);
    std::size_t piece = 0;
    for (int j = 1; j <= n; ++j) {
      const double d = j == n ? length : p->distance(j * dt);
      while (piece + 1 < last - first && d > arc[piece + 1]) ++piece;
      const Pose pose =
          j == n ? starts.back()
                 : drive(starts[piece], pieces[first + piece].kappa, sign * (d - arc[piece]));
      s.poses.push_back(body_pose(pose, pieces[first + piece].kappa, profile.wheelbase));
      s.gears.push_back(gear);
    }
    slip = bicycle_slip(pieces[last - 1].kappa, profile.wheelbase);
    at = starts.back();
    first = last;
  }
  return s;
}

bool end_exactly_at(Samples& samples, const Pose& from, const Pose& goal, double tolerance) {
  if (samples.poses.empty()) return (from.position() - goal.position()).norm() <= tolerance;
  const Vec2 gap = goal.position() - samples.poses.back().position();
  if (gap.norm() > tolerance) return false;
  std::vector<double> driven(samples.poses.size());
  Vec2 previous = from.position();
  double total = 0.0;
  for (std::size_t i = 0; i < samples.poses.size(); ++i) {
    total += (samples.poses[i].position() - previous).norm();
    previous = samples.poses[i].position();
    driven[i] = total;
  }
  if (total > 0.0)
    for (std::size_t i = 0; i < samples.poses.size(); ++i) {
      samples.poses[i].x += gap.x() * driven[i] / total;
      samples.poses[i].y += gap.y() * driven[i] / total;
    }
  samples.poses.back() = goal;
  return true;
}

}  // namespace fleetbed::search
