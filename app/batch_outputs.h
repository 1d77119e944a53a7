#pragma once
// What `fleetbed batch` writes after its runs, beside the files of sim::run_batch(): one
// function for the command and the Python module's fleetbed.batch() (docs/python.md).

#include "fleetbed/sim/batch.h"

#include <string>

namespace fleetbed::app {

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
