#pragma once
// Measurements taken every step (DESIGN.md, Measurement): the per-vehicle tracking
// figures and the smallest separations. Private to fleetbed::sim.

#include "fleetbed/core/uniform_grid.h"
#include "fleetbed/scenario/scenario.h"
#include "fleetbed/sim/runner.h"
#include "fleetbed/track/tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace fleetbed::sim {

/// Sums and extremes of one vehicle's tracking over the run.
struct TrackingAccumulator {
  double cross_track_sq_sum = 0.0;
  long cross_track_samples = 0;
  double cross_track_max = 0.0;
  double schedule_error_max = 0.0;
  double steer_saturation_s = 0.0;
  double demanded_ratio_max = 0.0;  ///< |kappa_demanded| * R_min
  double path_length = 0.0;
  double time_to_goal = -1.0;

  /// Adds one tracker decision taken at time t, lasting dt (s). Decisions after arrival
  /// only mark the arrival time.
  void add(const TrackerOutput& out, double t, double dt, double min_turning_radius);
};

inline void TrackingAccumulator::add(const TrackerOutput& out, double t, double dt,
                                     double min_turning_radius) {
  if (out.arrived) {
    if (time_to_goal < 0.0) time_to_goal = t;
    return;
  }
  const double e = out.projection.distance;
  cross_track_sq_sum += e * e;
  ++cross_track_samples;
  cross_track_max = std::max(cross_track_max, e);
  schedule_error_max = std::max(schedule_error_max, std::abs(out.schedule_error));
  if (out.saturated) steer_saturation_s += dt;
  demanded_ratio_max =
      std::max(demanded_ratio_max, std::abs(out.curvature_demanded) * min_turning_radius);
}

/// Smallest distance between two vehicle footprints, over all steps (the first step checks
/// every pair).
///
/// Candidates: a Verlet list, as in molecular dynamics. Only a pair whose bounding circles
/// are closer than the current minimum can beat it, i.e. centres closer than r_i + r_j +
/// minimum. The list holds the pairs closer than that plus a skin, found on a uniform grid
/// when it is built; it stays complete while no vehicle has moved more than half the skin
/// from where it was then (the minimum only falls), and is rebuilt when one has.
///
/// A candidate's exact footprint distance is recomputed only when a bound says it might have
/// fallen below the minimum: since its last exact value d0 the distance can have shrunk by
/// at most |change of c_i - c_j| + r_i |change of heading_i| + r_j |change of heading_j|
/// (rigid bodies). Cars moving together are thus never recomputed. The minimum is exact to
/// 0.1 mm.
class SeparationMeter {
 public:
  explicit SeparationMeter(const Scenario& scenario);
  /// Measures the poses (body centres) of one step.
  void add(const std::vector<Pose>& poses);
  /// The minimum so far (m), or infinity with fewer than two vehicles.
  double minimum() const { return minimum_; }
  /// How often the candidate list was built (for tests and profiles).
  long rebuilds() const { return rebuilds_; }
  /// The candidate pairs now.
  size_t candidates() const { return candidates_.size(); }

  /// m: the list's skin. Larger means fewer rebuilds and more candidates per step.
  static constexpr double kSkin = 1.0;

 private:
  struct Candidate {
    unsigned i = 0, j = 0;       // i < j
    bool known = false;          // the fields below hold the last exact computation
    double distance = 0.0;       // exact footprint distance then
    Vec2 offset = Vec2::Zero();  // c_i - c_j then
    double heading_i = 0.0;
    double heading_j = 0.0;
  };
  void consider(const std::vector<Pose>& poses, Candidate& c);
  bool list_expired(const std::vector<Pose>& poses) const;
  void rebuild(const std::vector<Pose>& poses);

  const Scenario& scenario_;
  std::vector<double> radius_;  // bounding radius of each footprint
  double largest_radius_ = 0.0;
  std::vector<Candidate> candidates_, previous_;  // sorted by (i, j); previous_: scratch
  std::vector<Vec2> anchor_;                      // each centre when the list was built
  ClosePairFinder close_pairs_;                   // rebuilds' search
  std::vector<IndexPair> pairs_;                  // scratch
  std::vector<Vec2> footprint_a_, footprint_b_;   // scratch
  double minimum_ = std::numeric_limits<double>::infinity();
  long rebuilds_ = 0;
};

/// Smallest distance between a vehicle footprint and an obstacle, over all steps (negative:
/// the overlap depth). Only an obstacle whose bounding box is closer than r + max(minimum,
/// 0) to a vehicle's centre (r its bounding radius) can beat the minimum or overlap the
/// footprint, and the minimum only falls: each vehicle asks a uniform grid of the
/// obstacles' bounding boxes for the cells within that reach of its centre (all of them
/// while there is no minimum yet), and of those obstacles computes only the ones whose box
/// passes that test. A yard of hundreds of container stacks thus
/// costs each vehicle the few stacks near it, not all of them.
class ClearanceMeter {
 public:
  explicit ClearanceMeter(const Scenario& scenario);
  void add(const std::vector<Pose>& poses);
  /// The minimum so far (m), or infinity without obstacles.
  double minimum() const { return minimum_; }

 private:
  void consider(const Pose& pose, const VehicleModel& model, size_t obstacle, bool& have_footprint);

  const Scenario& scenario_;
  std::vector<Bounds> obstacle_box_;  // axis-aligned bounding box of each obstacle
  // The grid over all boxes, each cell listing the obstacles whose box overlaps it.
  UniformGrid grid_;
  GridLists cell_obstacles_;
  std::vector<unsigned> seen_;  // per obstacle: the query that last visited it (dedup)
  unsigned query_ = 0;
  std::vector<Vec2> footprint_;  // scratch
  double minimum_ = std::numeric_limits<double>::infinity();
};

/// A vehicle at the goal slower than this rests (m/s).
inline constexpr double kRestingSpeed = 0.01;

/// Collision events in `collisions` that `vehicle` (a name) took part in.
int collisions_of(const std::vector<CollisionEvent>& collisions, const std::string& vehicle);

/// How `vehicle` ended the run (docs/execution.md, "What is measured"): from its centre
/// pose and |speed| at the end, whether it ever reached its goal (the tracker's latch), the
/// collision events it took part in and whether the run completed. It succeeds when the
/// run completed, it took part in no collision, it reached its goal and ends at rest within
/// tracker.goal_tolerance of it and tracker.heading_tolerance of its heading; otherwise
/// every reason that applies is listed.
VehicleOutcome vehicle_outcome(const VehicleSpec& vehicle, const TrackerParams& tracker,
                               const Pose& final_pose, double final_speed, bool reached_goal,
                               int collisions, bool run_completed);

/// Planned waypoints whose |curvature| exceeds the model's kappa_max, and the worst
/// |kappa| * R_min.
void plan_curvature_violations(const Trajectory& trajectory, const VehicleModel& model, int& count,
                               double& worst_ratio);

}  // namespace fleetbed::sim
