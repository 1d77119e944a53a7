#pragma once
// Measurements taken every step (DESIGN.md, Measurement): the per-vehicle tracking
// figures and the smallest separations. Private to fleetbed::sim.

#include "fleetbed/scenario.h"
#include "fleetbed/sim/runner.h"
#include "fleetbed/tracker.h"

#include <limits>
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

/// Smallest distance between two vehicle footprints, over all steps. A sweep along x over
/// bounding circles, in an order kept sorted between steps, visits only pairs that could
/// beat the current minimum; their exact footprint distance is then computed.
class SeparationMeter {
 public:
  explicit SeparationMeter(const Scenario& scenario);
  /// Measures the poses (body centres) of one step.
  void add(const std::vector<Pose>& poses);
  /// The minimum so far (m), or infinity with fewer than two vehicles.
  double minimum() const { return minimum_; }

 private:
  const Scenario& scenario_;
  std::vector<int> order_;      // vehicle indices sorted by x - radius
  std::vector<double> radius_;  // bounding radius of each footprint
  std::vector<double> low_x_;   // scratch: x - radius for this step
  double minimum_ = std::numeric_limits<double>::infinity();
};

/// Smallest distance between a vehicle footprint and an obstacle, over all steps. Pairs
/// whose bounding boxes are already farther apart than the minimum are skipped (a box
/// prunes long container stacks far better than a bounding circle).
class ClearanceMeter {
 public:
  explicit ClearanceMeter(const Scenario& scenario);
  void add(const std::vector<Pose>& poses);
  /// The minimum so far (m), or infinity without obstacles.
  double minimum() const { return minimum_; }

 private:
  const Scenario& scenario_;
  std::vector<Bounds> obstacle_box_;  // axis-aligned bounding box of each obstacle
  std::vector<Vec2> footprint_;       // scratch
  double minimum_ = std::numeric_limits<double>::infinity();
};

/// Planned waypoints whose |curvature| exceeds the model's kappa_max, and the worst
/// |kappa| * R_min.
void plan_curvature_violations(const Trajectory& trajectory, const VehicleModel& model, int& count, double& worst_ratio);

}  // namespace fleetbed::sim
