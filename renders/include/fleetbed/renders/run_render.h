#pragma once
/// \file run_render.h
/// Renders a finished run's outputs into a folder: PNG frames, the MP4 video and the
/// figures (plan.png, convergence.png, curvature.png). One GL context per call, reused
/// for every frame and figure. Used by `fleetbed run` and `fleetbed render`.

#include "fleetbed/core/trajectory.h"
#include "fleetbed/plan/plan_result.h"
#include "fleetbed/record/trace.h"
#include "fleetbed/renders/gl_context.h"
#include "fleetbed/scenario/run_params.h"
#include "fleetbed/scenario/scenario.h"

#include <string>
#include <vector>

namespace fleetbed::renders {

/// What to render and where.
struct RenderRequest {
  bool video = false;                   ///< out_dir/video.mp4
  bool frames = false;                  ///< out_dir/frames/frame_00000.png ...
  bool figures = false;                 ///< out_dir/plan.png, convergence.png, curvature.png
  RenderParams params;                  ///< size (px), fps, margin
  std::string out_dir = ".";            ///< must exist
  std::string ffmpeg = "ffmpeg";        ///< video encoder program, looked up on PATH
  GlBackend gl = default_gl_backend();  ///< the GL context's library
};

/// The plain data of a run. References: the caller keeps them alive during the call.
struct RunData {
  const Scenario& scenario;
  const std::vector<Trajectory>& plan;
  const std::vector<IterationRecord>& history;
  const Trace& trace;
  const std::vector<CollisionEvent>& collisions;
};

/// How rendering ended.
enum class RenderStatus {
  ok,
  no_ffmpeg,  ///< video asked for but ffmpeg missing: the frames were written as PNG instead
  failed,     ///< GL, encoder or file error (see message); outputs may be incomplete
};

/// The outcome: status, a message for the user (empty when ok), what was written.
struct RenderOutcome {
  RenderStatus status = RenderStatus::ok;
  std::string message;
  int frames = 0;                  ///< frames drawn
  std::vector<std::string> files;  ///< paths written (frames counted, not listed)
  std::string context;  ///< GlContext::description() of the context used; "" if none was made
  std::string font;     ///< text_font_description(): the font of every text
};

/// Renders the requested outputs of `run`. Frame i shows t = i / fps over the trace's
/// time span. Never throws for expected failures: they come back in the outcome.
RenderOutcome render_run(const RenderRequest& request, const RunData& run);

/// Path of frame `index` in `frames_dir`: frames_dir/frame_00042.png.
std::string frame_file_name(const std::string& frames_dir, int index);

}  // namespace fleetbed::renders
