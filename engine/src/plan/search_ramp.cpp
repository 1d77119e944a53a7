#include "plan/search_ramp.h"

#include <algorithm>
#include <cmath>

namespace fleetbed::search {

double curvature_ramp_length(const VehicleModel& model, double speed, double kappa) {
  if (!(model.max_steer_rate > 0.0) || !(speed > 0.0)) return 0.0;
  return speed * 2.0 * std::atan(model.wheelbase * std::abs(kappa)) / model.max_steer_rate;
}

namespace {

// One stretch: samples first ... last of `q`, driven in one gear; chord j runs from sample
// first + j to the next.
void ramp_stretch(std::vector<Vec2>& q, std::size_t first, std::size_t last, double ramp) {
  const std::size_t chords = last - first;
  std::vector<double> arc(chords + 1, 0.0), length(chords), angle(chords);
  double previous = 0.0;
  bool seen = false;
  for (std::size_t j = 0; j < chords; ++j) {
    const Vec2 d = q[first + j + 1] - q[first + j];
    length[j] = d.norm();
    arc[j + 1] = arc[j] + length[j];
    if (length[j] > 0.0) {
      const double a = std::atan2(d.y(), d.x());
      // Unwrapped: consecutive chords of a stretch turn by far less than pi.
      previous = seen ? previous + std::remainder(a - previous, 2.0 * kPi) : a;
      seen = true;
    }
    angle[j] = previous;
  }
  const double total = arc.back();
  if (!(total > 0.0)) return;
  // The integral of the chord direction over the path from the stretch's start to s.
  std::vector<double> integral(chords + 1, 0.0);
  for (std::size_t j = 0; j < chords; ++j) integral[j + 1] = integral[j] + angle[j] * length[j];
  const auto integral_to = [&](double s) {
    const auto it = std::upper_bound(arc.begin(), arc.end(), s);
    const std::size_t j = std::min<std::size_t>(
        static_cast<std::size_t>(std::max<long>(it - arc.begin() - 1, 0)), chords - 1);
    return integral[j] + angle[j] * (s - arc[j]);
  };
  std::vector<Vec2> out(chords + 1, q[first]);
  for (std::size_t j = 0; j < chords; ++j) {
    double direction = angle[j];
    const double middle = arc[j] + 0.5 * length[j];
    const double half = std::min({0.5 * ramp, middle, total - middle});
    if (length[j] > 0.0 && half > 0.5 * length[j])
      direction = (integral_to(middle + half) - integral_to(middle - half)) / (2.0 * half);
    out[j + 1] = out[j] + length[j] * Vec2(std::cos(direction), std::sin(direction));
  }
  // The end back where it was: the gap spread by a weight that rises from 0 to 1 with zero
  // slope at both ends (3u^2 - 2u^3 of the share u driven), so that the chords at the two
  // ends, a fraction of a millimetre long where the car starts and stops, keep their
  // directions (the checker's end curvature against the start and goal headings).
  const Vec2 gap = q[last] - out.back();
  for (std::size_t j = 1; j <= chords; ++j) {
    const double u = arc[j] / total;
    q[first + j] = out[j] + gap * (u * u * (3.0 - 2.0 * u));
  }
}

// The largest change of speed (m/s^2) between the mean speeds of consecutive samples of `q`,
// `dt` s apart, from rest before the first and to rest after the last (over dt / 2 each).
// Speeds are unsigned: a gear changes only at rest, where both sides are 0.
double largest_accel(const std::vector<Vec2>& q, double dt) {
  double worst = 0.0, previous = 0.0;
  for (std::size_t k = 0; k + 1 < q.size(); ++k) {
    const double v = (q[k + 1] - q[k]).norm() / dt;
    worst = std::max(worst, std::abs(v - previous) / (k == 0 ? 0.5 * dt : dt));
    previous = v;
  }
  return std::max(worst, previous / (0.5 * dt));
}

}  // namespace

std::optional<Samples> ramp_curvature(const Samples& s, double ramp, double start_heading,
                                      double goal_heading, const RampBounds& bounds) {
  if (!(ramp > 0.0) || s.poses.size() < 3) return s;
  std::vector<Vec2> q;
  for (const Pose& p : s.poses) q.push_back(p.position());
  const std::vector<Vec2> original = q;
  // Stretches end where a chord that moves is driven in the other gear than the stretch's.
  std::size_t first = 0;
  bool have_gear = false;
  Gear gear = Gear::forward;
  for (std::size_t i = 1; i < q.size(); ++i) {
    const bool moves = (original[i] - original[i - 1]).squaredNorm() > 0.0;
    if (!moves) continue;
    if (have_gear && s.gears[i] != gear) {
      ramp_stretch(q, first, i - 1, ramp);
      first = i - 1;
    }
    gear = s.gears[i];
    have_gear = true;
  }
  ramp_stretch(q, first, q.size() - 1, ramp);
  Trajectory tr;
  tr.points = q;
  tr.gears.assign(s.gears.begin() + 1, s.gears.end());
  for (std::size_t k = 1; k + 1 < q.size(); ++k)
    if (std::abs(interior_curvature(tr, k)) > bounds.max_curvature) return std::nullopt;
  if (largest_accel(q, bounds.dt) > std::max(bounds.max_accel, largest_accel(original, bounds.dt)))
    return std::nullopt;
  const std::vector<double> h =
      waypoint_headings(tr, start_heading, goal_heading, bounds.wheelbase);
  Samples out = s;
  for (std::size_t i = 0; i < q.size(); ++i) out.poses[i] = {q[i].x(), q[i].y(), h[i]};
  return out;
}

}  // namespace fleetbed::search
