#pragma once
// The rendering flags shared by `fleetbed run` and `fleetbed render` (--video, --frames,
// --figures, --fps, --size, --gl), and the one call that renders a run's outputs with them.

#include "fleetbed/record/run_folder.h"
#include "fleetbed/scenario/scenario.h"
#include "fleetbed/sim/batch.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace fleetbed::app {

/// What to render. fps and size left unset fall back to the scenario's render settings
/// (whose defaults are 30 fps and 1280x720).
struct RenderOptions {
  bool video = false;             ///< --video: video.mp4
  bool frames = false;            ///< --frames: frames/frame_00000.png ...
  bool figures = false;           ///< --figures: plan.png, convergence.png, curvature.png
  double fps = 0.0;               ///< --fps; 0 = the scenario's render.fps
  std::string size;               ///< --size WxH; empty = the scenario's render.width x height
  std::string gl;                 ///< --gl egl|osmesa; empty = $FLEETBED_GL, else osmesa
  std::string ffmpeg = "ffmpeg";  ///< encoder program (not a flag; tests inject a missing one)
  /// Not a flag: a run folder's report.json that gains a "render" object (the GL backend,
  /// the context's description, the font) after a successful render; empty = none.
  std::string report_json;

  /// True if any output was asked for.
  bool any() const { return video || frames || figures; }
};

/// Adds --video, --frames, --figures, --fps (a finite number in the range of render.fps),
/// --size and --gl to a subcommand.
void add_render_flags(CLI::App* sub, RenderOptions& options);

/// Adds only --gl egl|osmesa (for a command that renders without the other flags).
void add_gl_flag(CLI::App* sub, std::string& gl);

/// The GL backend to render with: `option` (--gl) if given, else $FLEETBED_GL if set and
/// not empty, else the default (OSMesa when built in). Returns why it cannot be used, or
/// nullopt: a value other than egl/osmesa, or a backend this build does not have (the
/// message names the option or the variable). `name` receives "egl" or "osmesa".
std::optional<std::string> gl_backend_problem(const std::string& option, std::string& name);

/// Parses "WIDTHxHEIGHT" (positive, even, at most 8192). Returns false on bad text.
bool parse_frame_size(const std::string& text, int& width, int& height);

/// Why the outputs asked for cannot be made with `scenario`'s render settings, or nullopt:
/// an unreadable --size, a video of odd frame size, or gl_backend_problem(). A command calls it
/// before it writes anything (a bad input must be caught before the CSVs and report.json are
/// written).
std::optional<std::string> render_request_problem(const RenderOptions& options,
                                                  const Scenario& scenario);

/// Renders the outputs asked for in `options` from a run's record (its scenario, plan,
/// history, trace and collisions) into `out_dir` (created if missing, stale temporaries of
/// a killed render removed), printing what was written. Returns the exit status: kExitOk;
/// kExitNoVideo when --video was asked but ffmpeg is missing (the frames were then written
/// as PNG, and a message says so on stderr); kExitBadInput for a bad --size; kExitFailure
/// on a rendering or file error. Nothing asked for: returns kExitOk at once. It checks
/// render_request_problem() first, but a command that writes files before calling it must
/// check that itself.
int render_run_outputs(const RenderOptions& options, const RunRecord& run,
                       const std::string& out_dir);

/// The runs of one bar group of summary.png.
struct BatchGroup {
  std::string label;
  std::vector<sim::RunRow> rows;
};

/// The bar groups of a batch's summary.png: a generator batch is one group named after its
/// generator (summary["batch"]["source"]["generator"]); a batch of scenario files has one
/// group per folder holding them (an instance set, named by the folder's last component),
/// preceded by "all runs" when there are several.
std::vector<BatchGroup> batch_groups(const std::vector<sim::RunRow>& rows,
                                     const nlohmann::json& summary);

/// Writes OUT/summary.png (1280x720): per batch_groups() group the success and collision
/// rates of sim::batch_summary() with their Wilson intervals, and a histogram of the
/// planning times summary.json's timing.planning_s is computed from. `gl` is the --gl
/// value (checked before with gl_backend_problem()). Prints what was written. Returns the
/// exit status: kExitOk, or kExitFailure when it could not be drawn or written (the
/// batch's other files stay); kExitOk with a note when this build has no renderer.
int write_batch_summary_figure(const std::vector<sim::RunRow>& rows, const nlohmann::json& summary,
                               const std::string& out_dir, const std::string& gl);

}  // namespace fleetbed::app
