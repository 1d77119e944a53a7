#pragma once
/// \file run_folder.h
/// A run folder (DESIGN.md, Measurement) and its one owner: `RunRecord`, the plain value of
/// everything the folder holds, written by write_run_folder() and read back by
/// read_run_folder(), one writer and one reader per file side by side (output.h for the CSV
/// files, run_folder.cpp and report_json.cpp for the rest).
///
/// Who fills what. The record room owns the file formats, report.json included; it knows
/// nothing of Box2D. The report's execution part is measured by sim, which sits above
/// record, so sim fills the plain value `ExecutionReport` (sim/run_report.h: run_record())
/// and report_json() turns it into text; the plan part of report.json (separations,
/// curvature, lengths) is measured here from the scenario and the plan (plan_metrics.h),
/// so it is never stored twice.
///
/// Files: scenario.yaml (the resolved scenario), plan.csv, convergence.csv, report.json,
/// and with an execution trace.csv. Not saved: PlanResult::profile (a wall-clock breakdown
/// of the planner, like report.json's timing only useful live); it reads back as zeros.
///
/// Complete or visibly incomplete. write_run_folder() first writes the marker file
/// INCOMPLETE (durably), then every file, and removes the marker only after the last one:
/// a run killed or failed half way (a full disk) leaves the marker beside whatever it
/// wrote, and read_run_folder() refuses such a folder. It also removes the temporaries of
/// the folder's files that a killed fleetbed left behind (remove_stale_temporaries()).

#include "fleetbed/plan/plan_check.h"
#include "fleetbed/plan/plan_result.h"
#include "fleetbed/record/trace.h"
#include "fleetbed/scenario/scenario.h"

#include <optional>
#include <string>
#include <vector>

namespace fleetbed {

/// One vehicle's execution as measured by the simulator (report.json, "vehicles").
struct VehicleExecution {
  std::string name;
  bool reached_goal = false;              ///< its centre came within the goal tolerance
  std::optional<double> time_to_goal;     ///< s at which it first did; empty if it never did
  double path_length = 0.0;               ///< m driven by the body centre
  double cross_track_rms = 0.0;           ///< m, distance to the planned path, RMS over steps
  double cross_track_max = 0.0;           ///< m
  double schedule_error_max = 0.0;        ///< m, largest |s_plan(t) - s_vehicle|
  int plan_violations = 0;                ///< planned waypoints with curvature above kappa_max
  double plan_curvature_ratio_max = 0.0;  ///< largest planned |kappa| R_min
  double steer_saturation_s = 0.0;        ///< s the tracker demanded more than the lock
  double demanded_curvature_max = 0.0;    ///< largest demanded |kappa| R_min while tracking
  // How it ended (docs/execution.md, "What is measured"):
  double goal_distance = 0.0;  ///< m from its centre to the goal at the end of the run
  double heading_error = 0.0;  ///< rad, |goal heading - heading| at the end, in [0, pi]
  bool at_rest = false;        ///< |v| < 0.01 m/s at the end
  int collisions = 0;          ///< collision events it took part in
  bool succeeded = false;      ///< at rest at its goal within both tolerances, no contact
  /// Why not, every reason that applies, in this order: "run_failed", "collision",
  /// "timeout" (never reached its goal), "off_goal", "moving", "heading"; empty on success.
  std::vector<std::string> failures;
};

/// The wall-clock profile of a run (report.json, "timing"), s. Varies from run to run.
struct RunTiming {
  double plan_s = 0.0;
  double setup_s = 0.0;
  // The phases of the simulation step, summed over the steps (sim::RunProfile):
  double sense_s = 0.0;
  double track_s = 0.0;
  double record_s = 0.0;
  double measure_s = 0.0;
  double actuate_s = 0.0;
  double step_s = 0.0;
  double contacts_s = 0.0;
  double total_s = 0.0;  ///< planning included
  long steps = 0;        ///< physics steps taken
};

/// The measured execution of a plan (report.json's top level, DESIGN.md, Measurement).
struct ExecutionReport {
  std::string planner_choice = "chomp";          ///< "chomp", "straight" or "external"
  std::string status;                            ///< the run's status name ("completed", ...)
  std::string message;                           ///< why, for every status but completed
  bool success = false;                          ///< completed and every vehicle succeeded
  double simulated_time = 0.0;                   ///< s
  std::vector<CollisionEvent> collisions;        ///< in time order
  std::optional<double> min_vehicle_separation;  ///< m; empty with fewer than two vehicles
  std::optional<double> min_obstacle_clearance;  ///< m; empty without obstacles
  int non_finite_state = 0;                      ///< warnings: a body state became non-finite
  int non_finite_command = 0;                    ///< warnings: a tracker command was non-finite
  std::vector<VehicleExecution> vehicles;
  RunTiming timing;
};

/// Everything a run folder holds, as plain values.
struct RunRecord {
  Scenario scenario;  ///< resolved: every default filled in (scenario.yaml)
  /// The plan with its status, message, iterations, final |grad U| and wall time
  /// (report.json "planner"), trajectories (plan.csv) with their end headings
  /// (report.json "vehicles"), history (convergence.csv). `profile` is not saved.
  PlanResult plan;
  Trace trace;  ///< trace.csv; empty without an execution
  /// The execution (`fleetbed run`); empty for a plan alone (`fleetbed plan`).
  std::optional<ExecutionReport> execution;
};

/// The names of the files fleetbed writes in a run folder: the record's files, the marker
/// and the renders (video.mp4, plan.png, convergence.png, curvature.png).
const std::vector<std::string>& run_folder_file_names();

/// The marker file of a folder being written (or whose writing failed): "INCOMPLETE".
extern const char* const kIncompleteMarker;

/// report.json text of a record, the one builder: {"scenario", "planner": {...}, "plan":
/// {...}, "plan_check": {...} (plan_verdict_json() of check_plan() on the plan), "vehicles":
/// [...]} and, with an execution, "planner_choice", the execution keys
/// at top level ("status", "success", "collision_count", "collisions", ...), each vehicle's
/// execution metrics and outcome ("goal_distance", "heading_error", "at_rest",
/// "collisions", "succeeded", "failures") in its object, and "timing". Keys sorted, two-space
/// indent, final newline. Everything but "timing" and "planner.wall_time_s" is the same for two
/// runs of the same scenario.
std::string report_json(const RunRecord& record);

/// The plan checker's verdict as JSON text (report.json's "plan_check", `fleetbed check
/// --json`): {"valid", "vehicles_checked", "violation_counts": {kind: n, every kind},
/// "violations": [{"kind", "vehicles", "obstacle" (obstacle_overlap only), "t", "x", "y",
/// "amount"}]}. Two-space indent, final newline.
std::string plan_verdict_json(const PlanVerdict& verdict);

/// Reads report.json text back into `record`, whose scenario and plan trajectories must
/// already be read: the planner's status, message, iterations, final |grad U| (null: NaN)
/// and wall time, the end headings of the plans marked `plan_end_headings`, and the
/// execution when the report has one (a top-level "status"). Keys missing (older reports)
/// keep their defaults; a key of the wrong type is an error. The plan measurements are not
/// read: they follow from the scenario and the plan. Returns "" or an error naming
/// `source` and the key.
std::string parse_report_json(const std::string& text, RunRecord& record,
                              const std::string& source = "report.json");

/// Writes `record` into the folder `dir` (created if missing): marker, scenario.yaml,
/// plan.csv, convergence.csv, trace.csv (with an execution; a trace.csv left by an earlier
/// run is removed without one), report.json, then the marker is removed. Stale
/// temporaries of these files are removed first. Every file is written atomically and
/// durably (write_file_atomic). Throws std::runtime_error naming the file on failure; the
/// folder then keeps the marker.
void write_run_folder(const std::string& dir, const RunRecord& record);

/// Removes the stale temporaries (remove_stale_temporaries()) of run_folder_file_names()
/// in `dir`: called by write_run_folder() and before rendering into a folder.
void remove_stale_run_temporaries(const std::string& dir);

/// A run folder read back, or an error for the user (record then default).
struct RunFolderRead {
  RunRecord record;
  std::string error;
  bool ok() const { return error.empty(); }
};

/// Reads the run folder `dir`: scenario.yaml is required (its absence, or a marker
/// INCOMPLETE, is an error), every other file is optional (a `fleetbed plan` folder has no
/// trace, an old one may have no report). Malformed files give an error naming the file
/// and the line or key. Throws std::runtime_error when a file exists but cannot be read.
RunFolderRead read_run_folder(const std::string& dir);

}  // namespace fleetbed
