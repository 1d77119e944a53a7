#pragma once
/// \file batch.h
/// Headless batches of runs (docs/batch.md): many scenarios planned and executed in
/// parallel, one row per run in results.csv written as the runs finish, a summary with
/// Wilson intervals, resumption after a kill, shards and their merge.
///
/// Files of a batch folder: batch.json (what the batch is: its manifest), results.csv
/// (one row per run, appended and fsync'ed as runs finish, rewritten in index order once
/// the batch or shard is complete) and summary.json (written atomically at the end).

#include "fleetbed/scenario/generators.h"
#include "fleetbed/scenario/overrides.h"
#include "fleetbed/scenario/scenario.h"
#include "fleetbed/sim/runner.h"
#include "fleetbed/sim/statistics.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace fleetbed::sim {

/// A batch cannot start or be merged as asked (results already there without --resume,
/// a manifest that differs, a duplicate or foreign row). Its message says why.
struct BatchInputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// --- results.csv ---------------------------------------------------------------------

/// One row of results.csv: what one run produced. Everything but the two wall times is
/// deterministic. Distances in m, times in s. An invalid instance (starts or goals that
/// conflict with exact footprints) is neither planned nor executed and counts in no rate.
struct RunRow {
  long index = 0;                     ///< run index in the batch, 0-based
  std::string scenario;               ///< scenario id: its name (generators) or file path
  std::optional<std::uint64_t> seed;  ///< generator seed; empty for scenario files
  int vehicles = 0;
  bool success = false;  ///< run completed and every vehicle succeeded (VehicleOutcome)
  std::string status;    ///< RunStatus name, "generator_failed" or "invalid_instance"
  int collisions = 0;    ///< collision events of every kind
  int vehicle_vehicle = 0;
  int vehicle_obstacle = 0;
  int vehicle_wall = 0;
  int goals_reached = 0;  ///< vehicles that reached their goal (the tracker stopped there)
  int vehicles_succeeded =
      0;                      ///< vehicles at rest at their goal within both tolerances, no contact
  int vehicles_collided = 0;  ///< vehicles in at least one collision event
  int vehicles_timed_out = 0;    ///< vehicles that never reached their goal
  int vehicles_heading_off = 0;  ///< vehicles at their goal but beyond tracker.heading_tolerance
  /// s, the latest time to goal; empty unless every vehicle reached its goal.
  std::optional<double> makespan;
  /// s, the sum of the times to goal; empty unless every vehicle reached its goal.
  std::optional<double> flowtime;
  std::optional<double> min_vehicle_separation;  ///< m; empty with one vehicle or no execution
  std::optional<double> min_obstacle_clearance;  ///< m; empty without obstacles or no execution
  /// The plan checker's verdict of the executed plan; empty when nothing was executed.
  std::optional<bool> plan_valid;
  int plan_violations = 0;            ///< the checker's violations, every kind
  int plan_curvature_violations = 0;  ///< the checker's curvature violations (tighter than R_min)
  double steer_saturation_s = 0.0;    ///< s with the tracker demanding more than the lock, summed
  std::string planner_status;         ///< PlannerStatus name ("" when nothing was planned)
  int planner_iterations = 0;
  double plan_wall_s = 0.0;  ///< wall time of planning (varies)
  double sim_wall_s = 0.0;   ///< wall time of the execution (varies)

  /// True if the row has at least one collision event.
  bool collided() const { return collisions > 0; }
  /// True if a vehicle never reached its goal in an executed run.
  bool timed_out() const { return vehicles_timed_out > 0; }
  /// True if the run was executed in the world (status completed or numerical_failure).
  bool executed() const { return status == "completed" || status == "numerical_failure"; }
  /// True if the instance was refused before planning (status "invalid_instance").
  bool invalid_instance() const { return status == "invalid_instance"; }
  /// True if the planner gave no usable plan (diverged, invalid_input, failed, or run
  /// plan_failed).
  bool planner_failed() const;
};

/// The header line of results.csv (without the newline).
std::string results_csv_header();

/// One row as a CSV line ending in '\n'; doubles written to read back bit-identically.
/// The last column is a checksum of the row's text before it (docs/batch.md).
std::string format_row(const RunRow& row);

/// Parses one CSV line (without its newline). Returns an error message on failure,
/// among them a checksum that does not match the row's other columns.
std::optional<std::string> parse_row(const std::string& line, RunRow& row);

/// The row of a finished run.
RunRow make_row(long index, const std::string& scenario_id, std::optional<std::uint64_t> seed,
                const RunResult& run);

/// The row of a run whose scenario could not be generated (status "generator_failed").
RunRow generator_failed_row(long index, const std::string& scenario_id, std::uint64_t seed,
                            int vehicles);

/// The row of a run whose starts or goals conflict with exact footprints
/// (footprint_conflicts() of fleetbed/scenario/import_clcbs.h): status "invalid_instance",
/// nothing planned or executed.
RunRow invalid_instance_row(long index, const std::string& scenario_id,
                            std::optional<std::uint64_t> seed, int vehicles);

/// The row without its wall-time columns, for comparing runs.
RunRow without_wall_times(RunRow row);

/// Equality of every column.
bool operator==(const RunRow& a, const RunRow& b);

/// What read_results_csv() found.
struct ResultsFile {
  std::vector<RunRow> rows;           ///< in file order
  std::size_t complete_bytes = 0;     ///< length of the file up to its last complete line
  bool dropped_partial_line = false;  ///< the file ended in a line without '\n' (a kill mid-write)
};

/// Reads results.csv. A last line without its newline is dropped (reported in the
/// result); any other malformed line, or a wrong header, throws BatchInputError naming
/// the file and line (a file of the columns before the run outcome and the plan checker's
/// verdict is refused as such: rerun that batch). A missing file gives no rows.
ResultsFile read_results_csv(const std::string& path);

/// The whole results.csv text: header and the rows in the order given.
std::string results_csv_text(const std::vector<RunRow>& rows);

// --- summary.json --------------------------------------------------------------------

/// summary.json of a set of rows (sorted by index inside, so the finishing order does not
/// matter): {"runs", "expected_runs", "complete", "executed_runs", "collision",
/// "vehicle_vehicle_collision", "vehicle_obstacle_collision", "vehicle_wall_collision",
/// "success", "plan_turning_radius_violation", "steer_saturation" (each {"count", "runs",
/// "rate", "wilson95": [lower, upper]}), "planner_failures", "generator_failures",
/// "planner_status": {name: n}, "run_status": {name: n}, "min_vehicle_separation":
/// {"min", "p10", "p50"}, "batch": the manifest, and "timing": {"planning_s",
/// "simulation_s": {"p50", "p90", "p99", "max", "mean"}}}. Only "timing" varies between
/// two runs of the same batch. Rates of collisions and turning-radius violations are over
/// the executed runs; the success rate is over all runs.
nlohmann::json batch_summary(std::vector<RunRow> rows, const nlohmann::json& manifest,
                             long expected_runs);

/// A Proportion as {"count", "runs", "rate", "wilson95": [lower, upper]}.
nlohmann::json proportion_json(const Proportion& p);

// --- running a batch -----------------------------------------------------------------

/// Which runs of a batch a process runs: those with index % count == index_0based.
struct Shard {
  int index = 0;  ///< 0-based here; written 1-based ("K/N") on the command line and in files
  int count = 1;

  bool contains(long run) const { return run % count == index; }
  /// "K/N" with K 1-based.
  std::string to_string() const;
};

/// Parses "K/N" (1 <= K <= N). Returns nullopt and sets `error` on bad text.
std::optional<Shard> parse_shard(const std::string& text, std::string& error);

/// The scenario of one run, made on demand by a worker thread.
struct RunInput {
  std::optional<Scenario> scenario;  ///< empty when it could not be made (see error)
  std::string scenario_id;
  std::optional<std::uint64_t> seed;  ///< the generator seed, if generated
  std::string error;                  ///< why there is no scenario
  /// An external plan to execute instead of planning (`fleetbed batch --plans`): read with
  /// BatchSpec::plan_options by run_plan_file(); empty: plan (BatchSpec::planner).
  std::string plan_file;
  /// The batch executes external plans and this scenario has none: its row has status
  /// "plan_missing" and nothing else (not planned, not executed, no planner failure).
  bool plan_missing = false;
};

/// The most runs of one batch (BatchSpec::count, `fleetbed batch --count`). A million runs
/// pin a success rate to +-0.001 (95 % Wilson half-width) and take 11 days at one second
/// per run on one core, while the batch keeps every row in memory (a few hundred MB); a
/// larger study is several batches with seeds apart.
inline constexpr long kMaxBatchRuns = 1000000;

/// What a batch is. `make_run` is called concurrently from the worker threads and must be
/// deterministic (the same index gives the same scenario) and thread-safe.
struct BatchSpec {
  long count = 0;  ///< runs in the whole batch, indices 0 ... count - 1, <= kMaxBatchRuns
  std::function<RunInput(long index)> make_run;
  /// The planner of every run; nullopt: each scenario's own `planner.algorithm`.
  std::optional<PlannerChoice> planner;
  ExternalPlanOptions plan_options;  ///< how RunInput::plan_file is read
  /// Describes the batch for batch.json (generator, seed, files, planner settings...);
  /// run_batch() adds "runs", "planner" and "shard". Two processes may resume or merge
  /// each other's results only when their manifests agree (merge ignores "shard").
  nlohmann::json manifest = nlohmann::json::object();
};

/// The runs of a generator batch, for BatchSpec::make_run: run i is `base` with seed
/// `seed` + i (so a run's scenario depends on neither jobs nor shard), `overrides` applied.
/// A generator error reads `error_prefix` + the generator's message.
std::function<RunInput(long index)> generated_runs(const GeneratorRequest& base,
                                                   const ScenarioOverrides& overrides,
                                                   std::uint64_t seed,
                                                   const std::string& error_prefix);

/// batch.json's description of a generator batch, for BatchSpec::manifest: the planner
/// overrides {"preset", "algorithm" (--planner), "interference", "max_iterations", "sets"}
/// and "source":
/// {"generator", "settings": [[key, value], ...], "vehicles", "seed", "count"}. `fleetbed
/// batch` and fleetbed.batch() both write it, so that either resumes the other's folder.
nlohmann::json generator_batch_manifest(const ScenarioOverrides& overrides,
                                        const GeneratorRequest& base, std::uint64_t seed,
                                        long count);

/// batch.json's description of a batch of scenario files (`files`, their ids in
/// results.csv), for BatchSpec::manifest: the planner overrides as above, "source":
/// {"files"} and, when `plans` (the folder of external plans) is not empty, "plans":
/// {"folder", "step_time", "retime"} as `plan_options` reads them.
nlohmann::json files_batch_manifest(const ScenarioOverrides& overrides,
                                    const std::vector<std::string>& files, const std::string& plans,
                                    const ExternalPlanOptions& plan_options);

/// How to run it.
struct BatchOptions {
  int jobs = 0;  ///< worker threads; 0 = std::thread::hardware_concurrency()
  std::string out_dir = "batch";
  Shard shard;
  bool resume = false;  ///< skip the runs already in results.csv
  bool progress =
      true;  ///< progress on stderr (one overwritten line on a TTY, else at most ~10 lines)
};

/// What run_batch() did.
struct BatchOutcome {
  std::vector<RunRow> rows;  ///< every row of this shard, sorted by index (resumed ones included)
  long shard_runs = 0;       ///< runs that belong to this shard
  long resumed = 0;          ///< rows found in results.csv and skipped
  long executed = 0;         ///< runs executed by this call
  int workers = 0;           ///< worker threads that ran (fewer than asked if some could not start)
  std::string warning;       ///< non-fatal trouble, e.g. threads that could not start; "" if none
  double wall_s = 0.0;
  nlohmann::json summary;  ///< as written to summary.json
};

/// Runs the runs of `options.shard` with `options.jobs` threads pulling run indices from a
/// shared counter; each run has its own world. Writes batch.json, appends each finished
/// row to results.csv in one write() and fsync()s it, then writes summary.json. Holds
/// OUT/batch.lock (flock) throughout. Threads that cannot start leave the work to those
/// that did (BatchOutcome::warning says so). Throws BatchInputError for a count above
/// kMaxBatchRuns (before touching the folder), for a folder it may not use as asked (rows without
/// --resume, another batch's manifest, an edited row, a folder locked by another batch),
/// std::runtime_error for I/O errors, for no worker thread at all, or an exception escaping a run
/// (rows written so far stay; --resume continues).
BatchOutcome run_batch(const BatchSpec& spec, const BatchOptions& options);

/// The manifest with "shard" removed: what two shards of one batch have in common.
nlohmann::json manifest_without_shard(nlohmann::json manifest);

/// What merge_batches() did.
struct MergeOutcome {
  std::vector<RunRow> rows;  ///< sorted by index
  long expected_runs = 0;
  long missing = 0;  ///< runs of the batch found in no folder
  nlohmann::json summary;
};

/// Combines the results of several folders of one batch (its shards) into `out_dir`:
/// results.csv sorted by index, batch.json and summary.json. Throws BatchInputError if
/// `out_dir` is one of `dirs`, the manifests disagree, a row's checksum does not match, a
/// run index appears twice, or another batch or merge holds `out_dir`'s lock.
MergeOutcome merge_batches(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace fleetbed::sim
