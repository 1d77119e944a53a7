#pragma once
// The search planner's motions (private): the speed profile of every primitive and of the
// analytic shot, sampled at the fleet's uniform dt. Every profile is a continuous speed with
// |dv/dt| <= the planned acceleration that starts and ends each stretch between rests at
// zero, so the mean speeds of consecutive samples differ by at most accel * dt and the first
// and last sample of a stretch move at most accel * dt / 2 (docs/planner.md, "Time").

#include "fleetbed/core/geometry.h"
#include "fleetbed/core/trajectory.h"

#include <optional>
#include <vector>

namespace fleetbed::search {

/// The samples of one vehicle's plan: a pose per sample and the gear of the segment into it.
struct Samples {
  std::vector<Pose> poses;
  std::vector<Gear> gears;
};

/// One edge of the search: stand still for `dwell` samples, then drive on curvature
/// `kappa` in `gear` for `moves` samples at constant acceleration from `v0` to `v1` (m/s);
/// a creep instead accelerates from rest to v1 over `moves` samples and brakes back to rest
/// over as many. moves 0: a wait.
struct Motion {
  double kappa = 0.0;
  Gear gear = Gear::forward;
  int dwell = 0;
  int moves = 0;
  double v0 = 0.0;
  double v1 = 0.0;
  bool creep = false;
};

/// Distance (m, >= 0) driven by `m` after j of its driving samples of `dt` s.
double motion_distance(const Motion& m, int j, double dt);

/// Samples driven by `m` (its dwell excluded).
int motion_samples(const Motion& m);

/// True if `m` ends moving (at v1 > 0), false if it ends at rest.
inline bool ends_moving(const Motion& m) { return m.moves > 0 && !m.creep && m.v1 > 0.0; }

/// Appends the poses of `m` from `from` to `out` (the gear of each segment too). The poses
/// driven are the body's (body_pose()) of a car of `wheelbase` (0: the path's own); the
/// dwell's are `from`.
void append_motion(const Pose& from, Gear previous, const Motion& m, double dt, Samples& out,
                   double wheelbase = 0.0);

/// Appends `local`, samples driven from the pose (0, 0, 0), driven from `from` instead: each
/// pose turned by from.heading and moved to `from`, its gear kept. One motion's samples are
/// the same from every pose, so a search samples each motion once (append_motion agrees
/// with it to rounding).
void append_placed(const Pose& from, const Samples& local, Samples& out);

/// One piece of a car curve: a curvature (1/m) and a signed length (m, negative reverse).
struct CurvePiece {
  double kappa = 0.0;
  double length = 0.0;
};

/// The body's pose where the path pose `path` (heading along the body centre's tangent) lies
/// on an arc of curvature `kappa` (1/m, 0 a straight): its heading turned back by
/// bicycle_slip(kappa, wheelbase), the heading of a bicycle whose centre runs that circle,
/// as the plan checker derives it from the plan's points (waypoint_headings()).
Pose body_pose(const Pose& path, double kappa, double wheelbase);

/// The path's pose (its heading the centre's tangent) where the body is `body` on an arc of
/// bicycle_slip() `slip`: the inverse of body_pose().
Pose path_pose(const Pose& body, double slip);

/// Samples first ... first + count - 1 of `s` (those it has) face `heading`: a car standing.
void stand(Samples& s, std::size_t first, std::size_t count, double heading);

/// The pose after driving `length` (m, negative in reverse) from `from` on curvature
/// `kappa` (1/m, positive left): a circular arc of the body centre, or a straight line.
Pose drive(const Pose& from, double kappa, double length);

/// Speeds and acceleration of the shot's profile, per gear (m/s, m/s^2).
struct ShotProfile {
  double forward_speed = 0.0;
  double reverse_speed = 0.0;
  double accel = 0.0;
  double v0 = 0.0;           ///< m/s, the speed at the shot's start (in its first piece's gear)
  int dwell = 0;             ///< samples standing at every change of gear
  bool dwell_first = false;  ///< stand `dwell` samples before the first piece too
  double min_stretch = 0.0;  ///< m, a stretch between cusps shorter than this is refused
  /// m, a stretch that ends in a cusp must end in a straight at least this long
  double cusp_straight = 0.0;
  double wheelbase = 0.0;  ///< m, the car whose body poses are sampled (0: the path's)
  /// rad, bicycle_slip() of the arc the car stands on at `from` (after an arc): its body
  /// faces from.heading minus this
  double start_slip = 0.0;
};

/// Samples of `pieces` driven from `from`: the pieces of one gear form a stretch that is
/// driven at a trapezoidal speed (from v0 on the first, from rest on the others, to rest at
/// its end, at most the gear's speed, at `accel`), its duration the quickest one rounded up
/// to whole samples (the peak lowered to fit, so the stop falls on a sample and the last
/// sample moves accel dt^2 / 2); pieces shorter than a sample fall between samples.
/// Driven samples are body poses (body_pose() with profile.wheelbase); those standing at a
/// cusp keep the body of the piece before it.
/// nullopt when the first stretch is too short to brake from v0 to rest, starts moving in
/// the other gear, a stretch is shorter than min_stretch, or one ends in a cusp after less
/// than cusp_straight of straight.
std::optional<Samples> sample_curve(const Pose& from, Gear gear,
                                    const std::vector<CurvePiece>& pieces,
                                    const ShotProfile& profile, double dt);

/// Moves the samples of a curve driven from `from` so that the last one is `goal` exactly:
/// the gap between the curve's end and the goal, at most `tolerance` (m), is spread over
/// the samples in proportion to the distance driven to each, so that no chord turns by
/// more than gap / length (a gap put on the last sample alone would turn the last chord,
/// a fraction of a millimetre where the car brakes to rest, by gap / chord). The last
/// heading becomes the goal's. False, samples untouched, when the gap exceeds the tolerance.
bool end_exactly_at(Samples& samples, const Pose& from, const Pose& goal, double tolerance);

}  // namespace fleetbed::search
