#pragma once
/// \file external_plan.h
/// Plans made elsewhere, read for execution (`fleetbed run --plan`, `fleetbed check --plan`,
/// `fleetbed batch --plans`; docs/interop.md): fleetbed's own plan.csv, or a CL-CBS
/// solution file (`schedule: {agentN: [{x, y, yaw, t}, ...]}`, the output of
/// APRIL-ZJU/CL-CBS). Either becomes a PlanResult with status PlannerStatus::external whose
/// trajectories are in the scenario's vehicle order, matched by name.

#include "fleetbed/core/geometry.h"
#include "fleetbed/core/trajectory.h"
#include "fleetbed/plan/plan_result.h"
#include "fleetbed/scenario/scenario.h"

#include <optional>
#include <string>
#include <vector>

namespace fleetbed {

/// The two plan file formats. A file whose name ends in `.csv` is read as plan.csv, any
/// other as a CL-CBS solution (YAML).
enum class ExternalPlanFormat {
  plan_csv,        ///< fleetbed's plan.csv: its own times (uniform per vehicle) and gears
  clcbs_solution,  ///< CL-CBS: rear-axle poses, yaw clockwise, t an integer step index
};

/// How retime_poses() times a pose sequence (`--retime`; docs/interop.md, "Retiming").
struct RetimeOptions {
  double dt = 0.1;              ///< s between the waypoints of the retimed plan
  double accel_fraction = 0.9;  ///< share of the model's max_accel the profile uses
  double speed_fraction = 1.0;  ///< share of the gear's speed limit it cruises at
};

/// How to read an external plan. Defaults suit `fleetbed run --plan`.
struct ExternalPlanOptions {
  /// s per CL-CBS step; 0 (the default) chooses clcbs_step_time(). Must be 0 for plan.csv,
  /// which carries its own times.
  double step_time = 0.0;
  /// A scenario vehicle the file has no plan for is an error when true; when false it gets
  /// an empty trajectory (the checker then reports it: `fleetbed check`).
  bool require_every_vehicle = true;
  /// Set: a CL-CBS solution is retimed (retime_poses()) instead of one step per step time,
  /// each vehicle at rest at its start, at every cusp, wait and at its goal.
  std::optional<RetimeOptions> retime;
};

/// What reading gave: the plan, or an error "file:line:column: key: message" (line and
/// column 0 when the error has no single place, key empty when it has none).
struct ExternalPlanRead {
  std::optional<PlanResult> plan;
  ExternalPlanFormat format = ExternalPlanFormat::clcbs_solution;
  std::string error;
  /// m, how far a waypoint may lie from the pose its planner meant: half a unit in the last
  /// digit the file writes (a CL-CBS solution's six significant digits), the position's
  /// and the heading's share (L / 2 times the heading's) together; 0 for plan.csv, which
  /// round-trips doubles. Raise the scenario's check.coordinate_resolution to it
  /// (with_plan_resolution()).
  double coordinate_resolution = 0.0;
  bool ok() const { return plan.has_value(); }
};

/// The format of the file at `path`, from its name (see ExternalPlanFormat).
ExternalPlanFormat external_plan_format(const std::string& path);

/// Reads a plan from `text`; `source` names the file in errors and in PlanResult::source
/// and decides the format. Every trajectory of a plan.csv keeps its own dt and the gears
/// parse_plan_csv() gives it; CL-CBS poses become body-centre points
/// (clcbs_pose_to_fleetbed()), one dt for the whole plan, and gears from the motion
/// (gears_from_motion()). A file vehicle the scenario lacks, a scenario vehicle the file
/// lacks (see ExternalPlanOptions), a malformed file, a plan.csv whose times are not
/// k * dt, a CL-CBS step index that is not the waypoint's index: errors.
ExternalPlanRead read_external_plan_text(const Scenario& scenario, const std::string& text,
                                         const std::string& source,
                                         const ExternalPlanOptions& options = {});

/// Reads the plan file at `path` (read_external_plan_text()); a missing file is an error.
ExternalPlanRead read_external_plan_file(const Scenario& scenario, const std::string& path,
                                         const ExternalPlanOptions& options = {});

/// The gear of each segment of a pose sequence (poses.size() - 1 entries): reverse when
/// the displacement points against the mean of the two headings, forward otherwise. A
/// segment that does not move (a wait, below 1e-9 m) keeps the gear of the segment before
/// it (the first moving segment's gear at the start; forward when none moves), so that a
/// wait never makes a cusp.
std::vector<Gear> gears_from_motion(const std::vector<Pose>& poses);

/// `scenario` with check.coordinate_resolution raised to what `read` says of its file, so
/// that the checker judges the plan's curvature within the file's rounding.
Scenario with_plan_resolution(Scenario scenario, const ExternalPlanRead& read);

/// with_plan_resolution() of the plan file at `path` as `options` read it (`scenario`
/// unchanged when it cannot be read): the scenario a run of that file is recorded with.
Scenario with_plan_file_resolution(const Scenario& scenario, const std::string& path,
                                   const ExternalPlanOptions& options);

/// Times a sequence of body-centre poses (a CL-CBS solution's states, `gears` one per step
/// from gears_from_motion()) for `model`: each step becomes the rear axle's circular arc
/// (or line) between the two poses, the centre L / 2 ahead of it, and each stretch of
/// moving steps in one gear is driven with a trapezoid speed profile from rest to rest
/// (options.accel_fraction of max_accel, up to options.speed_fraction of the gear's
/// limit), its duration rounded up to whole options.dt. A step that does not move (a wait)
/// holds for `wait_time` seconds (rounded up to options.dt). The waypoints are at options.dt;
/// accelerations the checker measures then stay within the profile's, and the stretches
/// end exactly at the given poses. The vehicles' steps are no longer simultaneous, as they
/// were planned: each keeps its own pace.
Trajectory retime_poses(const std::vector<Pose>& poses, const std::vector<Gear>& gears,
                        const VehicleModel& model, double wait_time, const RetimeOptions& options);

/// The time per CL-CBS step: the smallest dt at which no step of any vehicle needs more
/// than its model's speed limit in that step's gear, max over vehicles and steps of
/// |p[k+1] - p[k]| / limit, the limit max_speed forward and max_reverse_speed in reverse
/// (body-centre chords, the speed the plan checker measures). `trajectories` are in the
/// scenario's order; 1 s when no vehicle moves.
double clcbs_step_time(const Scenario& scenario, const std::vector<Trajectory>& trajectories);

}  // namespace fleetbed

namespace fleetbed {

template <>
struct EnumTable<ExternalPlanFormat> {
  static constexpr std::array<std::pair<ExternalPlanFormat, const char*>, 2> entries{
      {{ExternalPlanFormat::plan_csv, "plan_csv"},
       {ExternalPlanFormat::clcbs_solution, "clcbs_solution"}}};
};

}  // namespace fleetbed
