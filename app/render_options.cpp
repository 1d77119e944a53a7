#include "render_options.h"

#include "cli_checks.h"
#include "commands.h"
#include "common.h"
#include "fleetbed/record/files.h"
// The renderer is optional (FLEETBED_BUILD_RENDERS): without it the flags still parse
// and asking for output is an error.
#if __has_include("fleetbed/renders/run_render.h")
#include "fleetbed/renders/run_render.h"
#define FLEETBED_HAVE_RENDERS 1
#endif

#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace fleetbed::app {

bool parse_frame_size(const std::string& text, int& width, int& height) {
  const size_t x = text.find('x');
  if (x == std::string::npos || x == 0 || x + 1 >= text.size()) return false;
  for (size_t i = 0; i < text.size(); ++i)
    if (i != x && (text[i] < '0' || text[i] > '9')) return false;
  if (x > 5 || text.size() - x - 1 > 5) return false;
  const int w = std::atoi(text.substr(0, x).c_str()), h = std::atoi(text.substr(x + 1).c_str());
  if (w <= 0 || h <= 0 || w > 8192 || h > 8192 || w % 2 != 0 || h % 2 != 0) return false;
  width = w;
  height = h;
  return true;
}

void add_render_flags(CLI::App* sub, RenderOptions& o) {
  sub->add_flag("--video", o.video,
                "write video.mp4 (H.264 through ffmpeg; without ffmpeg: PNG frames, exit 3)");
  sub->add_flag("--frames", o.frames, "write frames/frame_00000.png ...");
  sub->add_flag("--figures", o.figures, "write plan.png, convergence.png and curvature.png");
  sub->add_option("--fps", o.fps,
                  "frames per simulated second (default: the scenario's render.fps, 30)")
      ->check(number_between(limits::kMinRenderFps, limits::kMaxRenderFps));
  sub->add_option("--size", o.size,
                  "frame size WIDTHxHEIGHT, even numbers (default: the scenario's, 1280x720)")
      ->check(CLI::Validator(
          [](std::string& text) {
            int w = 0, h = 0;
            return parse_frame_size(text, w, h)
                       ? std::string()
                       : "expected WIDTHxHEIGHT with even sizes, e.g. 1280x720";
          },
          "WxH"));
}

std::optional<std::string> render_request_problem(const RenderOptions& options,
                                                  const Scenario& scenario) {
  if (!options.any()) return std::nullopt;
  int width = scenario.render.width, height = scenario.render.height;
  if (!options.size.empty() && !parse_frame_size(options.size, width, height))
    return "--size: expected WIDTHxHEIGHT with even sizes, got '" + options.size + "'";
  if (options.video && (width % 2 != 0 || height % 2 != 0))
    return std::string(width % 2 != 0 ? "render.width" : "render.height") +
           ": a video needs even frame sizes, got " + std::to_string(width) + "x" +
           std::to_string(height) + " (set --size WxH)";
  return std::nullopt;
}

int render_run_outputs(const RenderOptions& options, const RunRecord& run,
                       const std::string& out_dir) {
  if (!options.any()) return kExitOk;
#ifndef FLEETBED_HAVE_RENDERS
  (void)run, (void)out_dir;
  std::cerr
      << "fleetbed: this build has no renderer (configured with FLEETBED_BUILD_RENDERS=OFF)\n";
  return kExitFailure;
#else
  const Scenario& scenario = run.scenario;
  renders::RenderRequest request;
  request.video = options.video;
  request.frames = options.frames;
  request.figures = options.figures;
  request.params = scenario.render;
  request.ffmpeg = options.ffmpeg;
  request.out_dir = out_dir;
  if (options.fps > 0.0) request.params.fps = options.fps;
  if (const auto problem = render_request_problem(options, scenario)) {
    std::cerr << "command line: " << *problem << '\n';
    return kExitBadInput;
  }
  if (!options.size.empty())
    parse_frame_size(options.size, request.params.width, request.params.height);
  create_folders(out_dir);
  remove_stale_run_temporaries(out_dir);
  static const std::vector<CollisionEvent> no_collisions;
  const std::vector<CollisionEvent>& collisions =
      run.execution ? run.execution->collisions : no_collisions;
  const renders::RenderOutcome outcome = renders::render_run(
      request, {scenario, run.plan.trajectories, run.plan.history, run.trace, collisions});
  for (const std::string& file : outcome.files) std::printf("wrote %s\n", file.c_str());
  if (outcome.frames > 0)
    std::printf("rendered %d frames at %g fps\n", outcome.frames, request.params.fps);
  switch (outcome.status) {
    case renders::RenderStatus::ok:
      return kExitOk;
    case renders::RenderStatus::no_ffmpeg:
      std::cerr << "fleetbed: " << outcome.message << '\n';
      return kExitNoVideo;
    case renders::RenderStatus::failed:
      break;
  }
  std::cerr << "fleetbed: render failed: " << outcome.message << '\n';
  return kExitFailure;
#endif
}

}  // namespace fleetbed::app
