#pragma once
/// \file runner.h
/// A run: plan a scenario (or take a given plan), execute every vehicle's trajectory in a
/// Box2D world with car-like bodies steered by pure pursuit, and measure what happened
/// (DESIGN.md, Execution and Measurement). This header knows nothing of Box2D: the app,
/// the batch runner and the renderer use it as plain data.

#include "fleetbed/core/fields.h"
#include "fleetbed/plan/chomp.h"
#include "fleetbed/plan/plan_check.h"
#include "fleetbed/plan/search_chomp.h"
#include "fleetbed/plan/search_planner.h"
#include "fleetbed/record/external_plan.h"
#include "fleetbed/record/trace.h"
#include "fleetbed/scenario/scenario.h"

#include <optional>
#include <string>
#include <vector>

namespace fleetbed::sim {

/// Which planner made the plan: the one run_scenario() calls, or none (external).
using fleetbed::PlannerChoice;

/// How a run ended. Collisions and missed goals are outcomes, not statuses.
enum class RunStatus {
  completed,          ///< simulated to sim.duration, or until every vehicle rested at its goal
  numerical_failure,  ///< a non-finite body state appeared; the run stopped then (see message)
  plan_failed,    ///< the planner returned no usable plan (invalid_input, failed); nothing executed
  invalid_input,  ///< the scenario or plan cannot be executed (see message); nothing executed
};

/// Counters of numerical trouble seen during a run (STYLE.md 9). All zero in a clean run.
struct RunWarnings {
  int non_finite_state = 0;    ///< a body's position, angle or velocity became non-finite
  int non_finite_command = 0;  ///< the tracker produced a non-finite command (replaced by a stop)

  int total() const { return non_finite_state + non_finite_command; }
};

/// Wall-clock time spent in each phase of the run, seconds (STYLE.md 5). Varies from run
/// to run; everything else in a RunResult is deterministic.
struct RunProfile {
  double plan_s = 0.0;   ///< planning (run_scenario only)
  double setup_s = 0.0;  ///< building the world and the tracked paths
  // The phases of Simulation::step(), in their order, summed over the steps:
  double sense_s = 0.0;     ///< reading every car's pose, speed and steering
  double track_s = 0.0;     ///< every car's pure-pursuit decision
  double record_s = 0.0;    ///< trace samples
  double measure_s = 0.0;   ///< tracking errors, separations, clearances, finiteness checks
  double actuate_s = 0.0;   ///< steering actuators and the bicycle's velocity
  double step_s = 0.0;      ///< b2World::Step
  double contacts_s = 0.0;  ///< turning recorded contacts into collision events
  double total_s = 0.0;     ///< the whole of execute_plan() (plus plan_s for run_scenario)
  long steps = 0;           ///< physics steps taken
};

/// Why a vehicle did not succeed (VehicleOutcome::failures, report.json "failures").
enum class VehicleFailure {
  run_failed,  ///< the run did not complete (numerical_failure): nothing it did counts
  collision,   ///< it took part in a collision event
  timeout,     ///< it never reached its goal (the run ended first)
  off_goal,    ///< it reached its goal but ended outside tracker.goal_tolerance of it
  moving,      ///< it ended at its goal but not at rest (|v| >= 0.01 m/s)
  heading,     ///< it rests at its goal, more than tracker.heading_tolerance off its heading
};

/// How a vehicle ended the run (docs/execution.md, "What is measured"). It succeeds when it
/// rests at its goal within tracker.goal_tolerance and tracker.heading_tolerance, without
/// any contact, in a run that completed.
struct VehicleOutcome {
  double goal_distance = 0.0;            ///< m from its centre to the goal at the end of the run
  double heading_error = 0.0;            ///< rad, |goal heading - heading| at the end, in [0, pi]
  double final_speed = 0.0;              ///< m/s, |v| at the end
  bool at_rest = false;                  ///< |v| < 0.01 m/s at the end
  int collisions = 0;                    ///< collision events it took part in
  std::vector<VehicleFailure> failures;  ///< in the enum's order; empty: success

  bool succeeded() const { return failures.empty(); }
};

/// What one vehicle did. Distances in metres, times in seconds of simulated time.
struct VehicleMetrics {
  std::string name;
  bool reached_goal = false;     ///< its centre came within tracker.goal_tolerance of the goal
  double time_to_goal = -1.0;    ///< s at which it first did; -1 when it never did
  double path_length = 0.0;      ///< m driven by the body centre
  double cross_track_rms = 0.0;  ///< m, distance of the centre to the planned path, RMS over steps
  double cross_track_max = 0.0;  ///< m, its largest value
  double schedule_error_max = 0.0;  ///< m, largest |s_plan(t) - s_vehicle| (start-up included)
  int plan_violations = 0;          ///< planned waypoints whose curvature exceeds kappa_max
  double plan_curvature_ratio_max = 0.0;  ///< largest |kappa| * R_min over the planned waypoints
  double steer_saturation_s = 0.0;      ///< s during which the tracker demanded more than the lock
  double demanded_curvature_max = 0.0;  ///< largest demanded |kappa| * R_min while tracking
  VehicleOutcome outcome;               ///< how it ended: at rest at its goal, or why not
};

/// Everything a run produced. Vehicles are in the scenario's order.
struct RunResult {
  RunStatus status = RunStatus::invalid_input;
  std::string message;                           ///< why, for every status but completed
  PlannerChoice planner = PlannerChoice::chomp;  ///< meaningful for run_scenario() results
  PlanResult plan;                               ///< the plan that was executed
  Trace trace;                             ///< sampled every sim.trace_dt (and at the last step)
  std::vector<CollisionEvent> collisions;  ///< in time order
  std::vector<VehicleMetrics> vehicles;
  double simulated_time = 0.0;  ///< s simulated
  /// Smallest distance between two vehicles' footprints over the run (m, negative when
  /// overlapping); empty with fewer than two vehicles.
  std::optional<double> min_vehicle_separation;
  /// Smallest distance between a footprint and an obstacle over the run (m, negative when
  /// overlapping; walls not included); empty without obstacles.
  std::optional<double> min_obstacle_clearance;
  bool success = false;  ///< completed and every vehicle's outcome a success
  /// The plan checker's verdict (fleetbed/plan/plan_check.h) of the executed plan, as
  /// report.json's "plan_check"; empty when nothing was executed.
  std::optional<PlanVerdict> plan_check;
  RunWarnings warnings;
  RunProfile profile;

  /// Number of collision events of one kind.
  int collision_count(CollisionKind kind) const;
};

/// Why the scenario cannot be executed by car-like bodies, or nullopt if it can. A point
/// model (VehicleModel::point) has no body to drive: the message suggests
/// `--vehicle-model agv`.
std::optional<std::string> execution_problem(const Scenario& scenario);

/// Executes `plan` (one trajectory per vehicle, in the scenario's order) in a fresh Box2D
/// world and measures the run. Deterministic: the same inputs give the same result, except
/// `profile`. Never throws for bad numbers; they come back as a status.
RunResult execute_plan(const Scenario& scenario, const PlanResult& plan);

/// Plans the scenario with `planner` (plan_scenario()), or with the scenario's own
/// `planner.algorithm` when it is nullopt, then executes the plan (execute_plan()).
/// PlannerChoice::external has no planner to call: status invalid_input (use
/// run_plan_file()).
RunResult run_scenario(const Scenario& scenario,
                       std::optional<PlannerChoice> planner = std::nullopt);

/// Executes a plan made elsewhere (status PlannerStatus::external, read by
/// read_external_plan_file()) and measures it exactly as a planned run; planner external.
RunResult run_external_plan(const Scenario& scenario, const PlanResult& plan);

/// Reads the plan file at `path` (read_external_plan_file()) and runs it
/// (run_external_plan()); RunProfile::plan_s is the time spent reading. A file that cannot
/// be read gives status plan_failed, the reader's error as message and a plan with status
/// invalid_input; nothing is executed.
RunResult run_plan_file(const Scenario& scenario, const std::string& path,
                        const ExternalPlanOptions& options = {});

}  // namespace fleetbed::sim

namespace fleetbed {

template <>
struct EnumTable<sim::VehicleFailure> {
  static constexpr std::array<std::pair<sim::VehicleFailure, const char*>, 6> entries{
      {{sim::VehicleFailure::run_failed, "run_failed"},
       {sim::VehicleFailure::collision, "collision"},
       {sim::VehicleFailure::timeout, "timeout"},
       {sim::VehicleFailure::off_goal, "off_goal"},
       {sim::VehicleFailure::moving, "moving"},
       {sim::VehicleFailure::heading, "heading"}}};
};

template <>
struct EnumTable<sim::RunStatus> {
  static constexpr std::array<std::pair<sim::RunStatus, const char*>, 4> entries{
      {{sim::RunStatus::completed, "completed"},
       {sim::RunStatus::numerical_failure, "numerical_failure"},
       {sim::RunStatus::plan_failed, "plan_failed"},
       {sim::RunStatus::invalid_input, "invalid_input"}}};
};

}  // namespace fleetbed
