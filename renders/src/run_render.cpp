#include "fleetbed/renders/run_render.h"

#include "fleetbed/record/files.h"
#include "fleetbed/scenario/run_params.h"

#include "fleetbed/renders/gl_context.h"
#include "fleetbed/renders/gl_painter.h"
#include "fleetbed/renders/image_io.h"
#include "fleetbed/renders/plots.h"
#include "fleetbed/renders/scene_data.h"
#include "fleetbed/renders/scene_pictures.h"
#include "fleetbed/renders/video_writer.h"
#include "png_queue.h"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <thread>

namespace fleetbed::renders {
namespace {

// Paints a picture and reads it back; false with `error` on a GL failure.
bool draw(GlContext& context, const Picture& picture, std::vector<std::uint8_t>& rgb,
          std::string& error) {
  return paint_picture(context, picture, error) && context.read_rgb(rgb, error);
}

// True if `name` is a frame_file_name(): `frame_DIGITS.png`, five digits or more.
bool is_frame_name(const std::string& name) {
  const std::string head = "frame_";
  const std::string png = ".png";
  if (name.size() < head.size() + 5 + png.size() || name.rfind(head, 0) != 0) return false;
  const std::size_t digits = name.size() - head.size() - png.size();
  return name.compare(head.size() + digits, png.size(), png) == 0 &&
         name.find_first_not_of("0123456789", head.size()) == head.size() + digits;
}

// Frames of an earlier, longer render would otherwise stay behind the new ones, and the
// temporaries of a render that was killed while writing a frame would stay forever (those
// of a live process, another render into the same folder, are kept).
void remove_old_frames(const std::string& frames_dir) {
  std::vector<std::string> with_temporaries;
  for (const auto& entry : std::filesystem::directory_iterator(frames_dir)) {
    const std::string name = entry.path().filename().string();
    if (is_frame_name(name)) std::filesystem::remove(entry.path());
    const std::size_t tmp = name.find(".png.tmp.");
    if (tmp != std::string::npos && is_frame_name(name.substr(0, tmp + 4)))
      with_temporaries.push_back(name.substr(0, tmp + 4));
  }
  std::sort(with_temporaries.begin(), with_temporaries.end());
  with_temporaries.erase(std::unique(with_temporaries.begin(), with_temporaries.end()),
                         with_temporaries.end());
  remove_stale_temporaries(frames_dir, with_temporaries);
}

RenderOutcome failure(RenderOutcome outcome, const std::string& message) {
  outcome.status = RenderStatus::failed;
  outcome.message = message;
  return outcome;
}

}  // namespace

std::string frame_file_name(const std::string& frames_dir, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", index);
  return join_path(frames_dir, name);
}

RenderOutcome render_run(const RenderRequest& request, const RunData& run) {
  RenderOutcome outcome;
  if (!request.video && !request.frames && !request.figures) return outcome;
  const RenderParams& p = request.params;
  if (!(p.fps > 0.0) || p.fps > 1000.0)
    return failure(outcome, "frame rate must be in (0, 1000], got " + std::to_string(p.fps));

  // Phase 1: the scene's data, once. A run lasts at most limits::kMaxSimDuration; a trace
  // that claims more (an edited file) is refused rather than rendered for ever.
  const SceneData scene = make_scene_data(run.scenario, run.plan, run.trace, run.collisions);
  if (!(scene.end_time <= limits::kMaxSimDuration))
    return failure(outcome, "the run lasts " + std::to_string(scene.end_time) +
                                " s, longer than any run can (" +
                                std::to_string(limits::kMaxSimDuration) + " s): nothing drawn");
  std::string error;
  std::unique_ptr<GlContext> context =
      create_offscreen_context(request.gl, p.width, p.height, error);
  if (!context) return failure(outcome, "cannot render: " + error);
  outcome.context = context->description();
  outcome.font = text_font_description();
  std::vector<std::uint8_t> rgb;

  try {
    // Phase 2: the figures.
    if (request.figures) {
      const View figure_view = scene_view(scene, p.width, p.height, p.margin, true);
      const std::vector<std::pair<std::string, Picture>> figures = {
          {"plan.png", build_plan_figure(scene, figure_view)},
          {"convergence.png",
           build_plot_picture(convergence_plot(run.history, run.scenario.planner.grad_tolerance),
                              p.width, p.height)},
          {"curvature.png", build_plot_picture(curvature_plot(scene), p.width, p.height)}};
      for (const auto& [name, picture] : figures) {
        if (!draw(*context, picture, rgb, error)) return failure(outcome, name + ": " + error);
        write_png(join_path(request.out_dir, name), p.width, p.height, rgb);
        outcome.files.push_back(join_path(request.out_dir, name));
      }
    }
    if (!request.video && !request.frames) return outcome;

    // Phase 3: the video encoder, if asked for; without ffmpeg the frames go to PNG.
    VideoWriter video;
    bool write_frames = request.frames;
    const std::string video_path = join_path(request.out_dir, "video.mp4");
    if (request.video) {
      VideoSettings settings;
      settings.width = p.width;
      settings.height = p.height;
      settings.fps = p.fps;
      settings.ffmpeg = request.ffmpeg;
      const VideoOpenStatus status = video.open(video_path, settings, error);
      if (status == VideoOpenStatus::ffmpeg_missing) {
        outcome.status = RenderStatus::no_ffmpeg;
        write_frames = true;
      } else if (status != VideoOpenStatus::ok) {
        return failure(outcome, "cannot write " + video_path + ": " + error);
      }
    }
    const std::string frames_dir = join_path(request.out_dir, "frames");
    if (write_frames) {
      create_folders(frames_dir);
      remove_old_frames(frames_dir);
    }

    // Phase 4: the frames, at the video rate.
    const View view = scene_view(scene, p.width, p.height, p.margin);
    const int count = frame_count(scene, p.fps);
    std::unique_ptr<detail::PngQueue> pngs;
    if (write_frames)
      pngs = std::make_unique<detail::PngQueue>(p.width, p.height,
                                                std::max(1u, std::thread::hardware_concurrency()));
    for (int i = 0; i < count; ++i) {
      const double t = static_cast<double>(i) / p.fps;
      if (!draw(*context, build_frame_picture(scene, view, t), rgb, error))
        return failure(outcome, "frame " + std::to_string(i) + ": " + error);
      if (outcome.status == RenderStatus::ok && request.video && !video.write_frame(rgb, error))
        return failure(outcome, error);
      if (pngs) pngs->push(frame_file_name(frames_dir, i), rgb);
      outcome.frames = i + 1;
    }
    if (pngs) {
      error = pngs->finish();
      if (!error.empty()) return failure(outcome, error);
    }
    if (request.video && outcome.status == RenderStatus::ok) {
      if (!video.finish(error)) return failure(outcome, error);
      outcome.files.push_back(video_path);
    }
    if (write_frames) outcome.files.push_back(frames_dir);
    if (outcome.status == RenderStatus::no_ffmpeg)
      outcome.message = "cannot write " + video_path + ": " + request.ffmpeg +
                        " not found on PATH (install ffmpeg); wrote the " +
                        std::to_string(outcome.frames) + " frames as PNG to " + frames_dir +
                        " instead";
  } catch (const std::exception& e) {
    return failure(outcome, e.what());
  }
  return outcome;
}

}  // namespace fleetbed::renders
