#pragma once
// The search planner's curvature ramps (private): the curves of the search (arcs and
// straights of the body centre) turn their curvature at once where two pieces meet, and
// with it the body's heading by the arc's bicycle slip in one sample, which no car does: its
// heading turns as its steering turns. ramp_curvature() turns those steps into ramps, so
// that the footprints the search tests are those of a car that can follow them
// (docs/planner.md, "Curvature ramps").

#include "fleetbed/core/vehicle_model.h"
#include "plan/search_motion.h"

#include <optional>

namespace fleetbed::search {

/// m of path over which a car of `model` cruising at `speed` (m/s) turns its steering from
/// one arc of curvature `kappa` (1/m, the rear axle's) to the opposite one at its steering
/// rate: speed x 2 atan(wheelbase x kappa) / max_steer_rate. 0 when the model cannot say.
double curvature_ramp_length(const VehicleModel& model, double speed, double kappa);

/// What a ramped path must keep: the car's, and the fleet's sample time.
struct RampBounds {
  double wheelbase = 0.0;      ///< m, of the bicycle whose body headings are sampled
  double max_curvature = 0.0;  ///< 1/m, the body centre's at full lock
  double max_accel = 0.0;      ///< m/s^2, the plan's largest change of speed
  double dt = 0.0;             ///< s per sample
};

/// The samples `s` (a vehicle's plan from its start, one pose per sample) with the body
/// centre's path smoothed so that its curvature changes continuously: within each stretch
/// driven in one gear the direction of every chord becomes the mean, over `ramp` m of path
/// centred on it (less near the stretch's ends, whose directions are kept), of the
/// directions of the chords there. On the curves of the search that turns every step of
/// curvature into a linear ramp `ramp` long, never exceeds the largest curvature and keeps
/// each stretch's turn and every chord's length. The end of each stretch is then put back
/// where it was: the gap spread over the stretch by a weight with zero slope at both ends,
/// which bends a stretch of length S by up to about 6 |gap| / S^2 1/m and changes its chords'
/// lengths (its speeds) by as little. Headings are the checker's (waypoint_headings() with
/// `start_heading`, `goal_heading` and bounds.wheelbase).
///
/// nullopt when that takes an interior sample's curvature (interior_curvature()) above
/// bounds.max_curvature, as on arcs planned at the lock itself, or the change of speed
/// between two samples (mean speeds over each dt, from rest and to rest over dt / 2) above
/// bounds.max_accel where `s` kept it. ramp <= 0: `s` unchanged.
std::optional<Samples> ramp_curvature(const Samples& s, double ramp, double start_heading,
                                      double goal_heading, const RampBounds& bounds);

}  // namespace fleetbed::search
