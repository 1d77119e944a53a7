#pragma once
// Small scenarios and plans built in code for the sim tests, and measurements taken back
// from a trace.

#include "fleetbed/plan/chomp.h"
#include "fleetbed/scenario/scenario.h"
#include "fleetbed/sim/runner.h"
#include "fleetbed/track/tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace fleetbed::test {

/// A vehicle of the default `agv` model.
inline VehicleSpec agv(const std::string& name, Pose start, Pose goal) {
  VehicleSpec v;
  v.name = name;
  v.start = start;
  v.goal = goal;
  v.model = VehicleModel{};
  return v;
}

/// A trajectory sampled every dt from a path p(s) and a schedule s(t), over [0, duration].
inline Trajectory sampled_trajectory(const std::string& vehicle, double dt, double duration,
                                     const std::function<Vec2(double)>& path_at_s,
                                     const std::function<double(double)>& s_at_t) {
  Trajectory tr;
  tr.vehicle = vehicle;
  tr.dt = dt;
  const int n = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k <= n; ++k) tr.points.push_back(path_at_s(s_at_t(k * dt)));
  return tr;
}

/// s(t) that accelerates at `accel` to `speed`, then cruises until `length`.
inline std::function<double(double)> ramp_schedule(double accel, double speed, double length) {
  return [=](double t) {
    const double t_ramp = speed / accel;
    const double s =
        t < t_ramp ? 0.5 * accel * t * t : 0.5 * accel * t_ramp * t_ramp + speed * (t - t_ramp);
    return std::min(s, length);
  };
}

/// A plan of the given trajectories, as a planner would return it.
inline PlanResult plan_of(std::vector<Trajectory> trajectories) {
  PlanResult plan;
  plan.status = PlannerStatus::converged;
  plan.trajectories = std::move(trajectories);
  return plan;
}

/// Samples of one vehicle from a trace.
inline std::vector<TraceSample> samples_of(const Trace& trace, int vehicle) {
  std::vector<TraceSample> out;
  for (const TraceSample& s : trace)
    if (s.vehicle == vehicle) out.push_back(s);
  return out;
}

/// Largest distance of the vehicle's centre to its planned path over samples with t >= from.
inline double cross_track_max_after(const Trace& trace, int vehicle, const Trajectory& plan,
                                    double from) {
  const TrackedPath path = make_tracked_path(plan, 0.0);
  double worst = 0.0;
  for (const TraceSample& s : samples_of(trace, vehicle))
    if (s.t >= from) worst = std::max(worst, project_onto_path(path, {s.x, s.y}, 0, 1e9).distance);
  return worst;
}

/// Fails the test on any numerical warning of a run (STYLE.md 11).
inline void expect_clean(const sim::RunResult& run) {
  EXPECT_EQ(run.status, sim::RunStatus::completed) << run.message;
  EXPECT_EQ(run.warnings.total(), 0);
}

}  // namespace fleetbed::test
