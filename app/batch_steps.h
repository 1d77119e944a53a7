#pragma once
// The steps of `fleetbed batch` around sim::run_batch() that the Python module's
// fleetbed.batch() takes too (docs/python.md): finding and reading the external plans of
// scenario files before any run, the runs of scenario files, and what the command writes
// after the runs.

#include "fleetbed/record/external_plan.h"
#include "fleetbed/scenario/overrides.h"
#include "fleetbed/scenario/scenario.h"
#include "fleetbed/sim/batch.h"

#include <string>
#include <vector>

namespace fleetbed::app {

/// The plan file of the scenario file `scenario_path` in the folder `plans` (`--plans`):
/// PLANS/NAME.yaml (a CL-CBS solution) or PLANS/NAME.csv (plan.csv) for NAME.yaml; "" when
/// there is none (the run's row: plan_missing). Read once with `options` for `scenario`, so
/// that a bad plan stops the batch before any run: `error` is set when there are both files
/// ("" returned) or when the plan cannot be read for any reason but an empty file (what
/// CL-CBS writes when it finds no solution: a planner failure, kept as the run's row; the
/// plan's path returned, `error` the reader's message).
std::string find_plan_file(const std::string& plans, const std::string& scenario_path,
                           const Scenario& scenario, const ExternalPlanOptions& options,
                           std::string& error);

/// Makes `spec` the batch over `scenarios`, loaded from the files `paths` (which name the
/// runs in results.csv), overrides applied: sets its count, its runs and its manifest
/// (sim::files_batch_manifest() of `overrides`, `paths`, `plans` and spec.plan_options).
/// With a folder `plans`, the planner is external and run i executes `plan_files[i]` (found
/// by find_plan_file(); "" makes the run's row plan_missing).
void set_scenario_file_runs(sim::BatchSpec& spec, std::vector<Scenario> scenarios,
                            const std::vector<std::string>& paths, const std::string& plans,
                            std::vector<std::string> plan_files,
                            const ScenarioOverrides& overrides);

/// Writes OUT/summary.png of the batch (write_batch_summary_figure()) and, when `failures`
/// > 0, reruns the first `failures` failed runs of `outcome.rows` (index order; invalid
/// instances and runs without a plan file skipped) with `spec`, writing each as a run
/// folder OUT/failures/run-INDEX/ (five digits) rendered as video.mp4 there (report.json
/// gains its "render" object). Runs are deterministic, so the rerun is the run. `gl` is the
/// GL context as --gl gives it ("" = $FLEETBED_GL, else the default), checked before with
/// gl_backend_problem(), and a failure video's frame size with render_request_problem().
/// Prints what it wrote on stdout, problems on stderr. Returns the exit status: a failure
/// render's first non-zero one (kExitNoVideo without ffmpeg, kExitFailure), else
/// summary.png's (kExitOk, or kExitFailure when it could not be drawn or written).
int write_batch_outputs(const sim::BatchSpec& spec, const sim::BatchOutcome& outcome,
                        const std::string& out_dir, int failures, const std::string& gl);

}  // namespace fleetbed::app
