// Retiming a pose sequence with an acceleration-limited speed profile per stretch between
// stops (external_plan.h, retime_poses()).
#include "fleetbed/record/external_plan.h"

#include <algorithm>
#include <cmath>
#include <complex>

namespace fleetbed {

namespace {

using Complex = std::complex<double>;

constexpr double kStill = 1e-9;  // m: a step that does not move is a wait

/// One step of the pose sequence: the rear axle on a circular arc (or a line) from a0 to
/// a1 whose heading turns by `turn`, the body centre L / 2 ahead of it.
struct Piece {
  Complex axle;    // a0
  Complex chord;   // a1 - a0
  double heading;  // car heading at a0 (rad)
  double turn;     // heading change over the step (rad)
  double length;   // m driven by the centre
};

/// The point at fraction f of an arc with chord `chord` that turns by `turn`, from its
/// start: chord * sin(f turn / 2) / sin(turn / 2) * exp(i (f - 1) turn / 2), exactly the
/// chord at f = 1 (a line for a turn of 0).
Complex along_arc(Complex chord, double turn, double f) {
  const double half = 0.5 * turn;
  if (std::abs(half) < 1e-9) return f * chord;
  return chord * (std::sin(f * half) / std::sin(half)) * std::polar(1.0, (f - 1.0) * half);
}

Vec2 centre_at(const Piece& p, double f, double wheelbase) {
  const Complex c = p.axle + along_arc(p.chord, p.turn, f) +
                    0.5 * wheelbase * std::polar(1.0, p.heading + f * p.turn);
  return {c.real(), c.imag()};
}

Piece make_piece(const Pose& from, const Pose& to, double wheelbase) {
  const Complex f0 = std::polar(0.5 * wheelbase, from.heading);
  const Complex f1 = std::polar(0.5 * wheelbase, to.heading);
  Piece p;
  p.axle = Complex(from.x, from.y) - f0;
  p.chord = Complex(to.x, to.y) - f1 - p.axle;
  p.heading = from.heading;
  p.turn = wrap_angle(to.heading - from.heading);
  // The axle drives the arc's length, the centre sqrt(length^2 + (L turn / 2)^2) (it turns
  // about the axle as the axle moves).
  const double half = 0.5 * p.turn;
  const double axle_length =
      std::abs(half) < 1e-9 ? std::abs(p.chord) : std::abs(p.chord) * half / std::sin(half);
  p.length = std::hypot(axle_length, 0.5 * wheelbase * p.turn);
  return p;
}

/// Distance covered at time t (s) of a trapezoid of peak speed `peak`, acceleration `accel`
/// and duration `total` over `length`.
double trapezoid_distance(double t, double peak, double accel, double total, double length) {
  const double ramp = peak / accel;
  if (t <= 0.0) return 0.0;
  if (t >= total) return length;
  if (t < ramp) return 0.5 * accel * t * t;
  if (t > total - ramp) return length - 0.5 * accel * (total - t) * (total - t);
  return 0.5 * peak * ramp + peak * (t - ramp);
}

}  // namespace

Trajectory retime_poses(const std::vector<Pose>& poses, const std::vector<Gear>& gears,
                        const VehicleModel& model, double wait_time, const RetimeOptions& options) {
  Trajectory tr;
  tr.dt = options.dt;
  if (poses.empty()) return tr;
  tr.points.emplace_back(poses.front().x, poses.front().y);
  const double accel = options.accel_fraction * model.max_accel;
  const auto hold = [&](double seconds) {
    const auto n = static_cast<std::size_t>(std::ceil(seconds / tr.dt - 1e-9));
    for (std::size_t i = 0; i < n; ++i) {
      tr.points.push_back(tr.points.back());
      tr.gears.push_back(tr.gears.empty() ? Gear::forward : tr.gears.back());
    }
  };
  std::size_t k = 0;
  const std::size_t steps = poses.size() - 1;
  while (k < steps) {
    const Vec2 a(poses[k].x, poses[k].y), b(poses[k + 1].x, poses[k + 1].y);
    if ((b - a).norm() < kStill) {
      hold(wait_time);  // a wait keeps its step's time
      ++k;
      continue;
    }
    // A stretch: the moving steps up to the next change of gear or wait.
    std::vector<Piece> pieces;
    const Gear gear = gears[k];
    double length = 0.0;
    for (; k < steps && gears[k] == gear; ++k) {
      const Vec2 q(poses[k + 1].x, poses[k + 1].y), r(poses[k].x, poses[k].y);
      if ((q - r).norm() < kStill) break;
      pieces.push_back(make_piece(poses[k], poses[k + 1], model.wheelbase));
      length += pieces.back().length;
    }
    const double top =
        options.speed_fraction * (gear == Gear::reverse && model.max_reverse_speed > 0.0
                                      ? model.max_reverse_speed
                                      : model.max_speed);
    // The shortest trapezoid (or triangle), rounded up to whole time steps: the peak speed
    // then solves length = peak total - peak^2 / accel.
    const double shortest =
        length >= top * top / accel ? length / top + top / accel : 2.0 * std::sqrt(length / accel);
    const double total = std::ceil(shortest / tr.dt - 1e-9) * tr.dt;
    const double peak =
        0.5 * accel * (total - std::sqrt(std::max(0.0, total * total - 4.0 * length / accel)));
    const auto samples = static_cast<std::size_t>(std::llround(total / tr.dt));
    std::size_t piece = 0;
    double before = 0.0;  // centre length of the pieces before `piece`
    for (std::size_t i = 1; i <= samples; ++i) {
      const double s =
          trapezoid_distance(static_cast<double>(i) * tr.dt, peak, accel, total, length);
      while (piece + 1 < pieces.size() && s > before + pieces[piece].length) {
        before += pieces[piece].length;
        ++piece;
      }
      const double f =
          i == samples ? 1.0 : std::clamp((s - before) / pieces[piece].length, 0.0, 1.0);
      tr.points.push_back(
          centre_at(pieces[i == samples ? pieces.size() - 1 : piece], f, model.wheelbase));
      tr.gears.push_back(gear);
    }
  }
  if (tr.points.size() == 1) hold(tr.dt);  // a vehicle that never moves waits one step
  tr.end_headings = EndHeadings{poses.front().heading, poses.back().heading};
  if (!tr.has_reverse()) tr.gears.clear();
  return tr;
}

}  // namespace fleetbed
