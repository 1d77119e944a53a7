#include "render_options.h"

#include "cli_checks.h"
#include "commands.h"
#include "common.h"
#include "fleetbed/record/files.h"
// The renderer is optional (FLEETBED_BUILD_RENDERS): without it the flags still parse
// and asking for output is an error.
#if __has_include("fleetbed/renders/run_render.h")
#include "fleetbed/renders/batch_figures.h"
#include "fleetbed/renders/run_render.h"
#define FLEETBED_HAVE_RENDERS 1
#endif

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>

namespace fleetbed::app {
namespace {

#ifdef FLEETBED_HAVE_RENDERS
// Adds {"render": {"gl", "context", "font"}} to a run's report.json (sorted keys, as its
// writer leaves them; the reader ignores the object). Returns the exit status.
int record_render_in_report(const std::string& path, renders::GlBackend gl,
                            const renders::RenderOutcome& outcome) {
  if (path.empty()) return kExitOk;
  try {
    const std::optional<std::string> text = read_file_if_exists(path);
    if (!text) return kExitOk;  // not a run folder's report: nothing to add to
    nlohmann::json report = nlohmann::json::parse(*text);
    report["render"] = {
        {"gl", renders::gl_backend_name(gl)}, {"context", outcome.context}, {"font", outcome.font}};
    write_file_atomic(path, report.dump(2) + "\n");
  } catch (const std::exception& e) {
    std::cerr << "fleetbed: cannot add the render section to " << path << ": " << e.what() << '\n';
    return kExitFailure;
  }
  return kExitOk;
}
#endif

}  // namespace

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
  add_gl_flag(sub, o.gl);
}

void add_gl_flag(CLI::App* sub, std::string& gl) {
  sub->add_option("--gl", gl,
                  "GL context: osmesa or egl (default: $FLEETBED_GL, else osmesa; "
                  "docs/rendering.md)")
      ->check(CLI::IsMember({"osmesa", "egl"}));
}

std::optional<std::string> gl_backend_problem(const std::string& option, std::string& name) {
  const char* env = std::getenv("FLEETBED_GL");
  const bool from_option = !option.empty();
  const std::string where = from_option ? "--gl" : "FLEETBED_GL";
  name = from_option ? option : (env != nullptr ? env : "");
#ifdef FLEETBED_HAVE_RENDERS
  renders::GlBackend backend = renders::default_gl_backend();
  if (name.empty()) {
    name = renders::gl_backend_name(backend);
    return std::nullopt;
  }
  if (!renders::parse_gl_backend(name, backend))
    return where + ": expected osmesa or egl, got '" + name + "'";
  if (!renders::gl_backend_available(backend))
    return where + " " + name + ": this build has no " + name +
           " GL context (its development package was not found when fleetbed was configured; "
           "docs/rendering.md); it has " +
           renders::gl_backend_name(renders::default_gl_backend());
#else
  if (!name.empty() && name != "osmesa" && name != "egl")
    return where + ": expected osmesa or egl, got '" + name + "'";
#endif
  return std::nullopt;
}

std::optional<std::string> render_request_problem(const RenderOptions& options,
                                                  const Scenario& scenario) {
  if (!options.any()) return std::nullopt;
  std::string gl;
  if (auto problem = gl_backend_problem(options.gl, gl)) return problem;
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
  std::string gl;
  gl_backend_problem(options.gl, gl);  // checked by render_request_problem()
  renders::parse_gl_backend(gl, request.gl);
  create_folders(out_dir);
  remove_stale_run_temporaries(out_dir);
  static const std::vector<CollisionEvent> no_collisions;
  const std::vector<CollisionEvent>& collisions =
      run.execution ? run.execution->collisions : no_collisions;
  const renders::RenderOutcome outcome = renders::render_run(
      request, {scenario, run.plan.trajectories, run.plan.history, run.trace, collisions});
  if (!outcome.context.empty())
    std::printf("render: GL context %s (--gl %s); text: %s\n", outcome.context.c_str(),
                renders::gl_backend_name(request.gl), outcome.font.c_str());
  for (const std::string& file : outcome.files) std::printf("wrote %s\n", file.c_str());
  if (outcome.frames > 0)
    std::printf("rendered %d frames at %g fps\n", outcome.frames, request.params.fps);
  switch (outcome.status) {
    case renders::RenderStatus::ok:
      return record_render_in_report(options.report_json, request.gl, outcome);
    case renders::RenderStatus::no_ffmpeg:
      std::cerr << "fleetbed: " << outcome.message << '\n';
      record_render_in_report(options.report_json, request.gl, outcome);
      return kExitNoVideo;
    case renders::RenderStatus::failed:
      break;
  }
  std::cerr << "fleetbed: render failed: " << outcome.message << '\n';
  return kExitFailure;
#endif
}

std::vector<BatchGroup> batch_groups(const std::vector<sim::RunRow>& rows,
                                     const nlohmann::json& summary) {
  const nlohmann::json* source = nullptr;
  if (summary.contains("batch") && summary["batch"].contains("source"))
    source = &summary["batch"]["source"];
  if (source != nullptr && source->contains("generator") && (*source)["generator"].is_string())
    return {{(*source)["generator"].get<std::string>(), rows}};
  std::map<std::string, std::vector<sim::RunRow>> by_folder;
  for (const sim::RunRow& row : rows) {
    std::string folder = std::filesystem::path(row.scenario).parent_path().filename().string();
    by_folder[folder.empty() ? "." : folder].push_back(row);
  }
  std::vector<BatchGroup> groups;
  if (by_folder.size() != 1) groups.push_back({"all runs", rows});
  for (auto& [folder, members] : by_folder) groups.push_back({folder, std::move(members)});
  return groups;
}

int write_batch_summary_figure(const std::vector<sim::RunRow>& rows, const nlohmann::json& summary,
                               const std::string& out_dir, const std::string& gl) {
  const std::string path = join_path(out_dir, "summary.png");
#ifndef FLEETBED_HAVE_RENDERS
  (void)rows, (void)summary, (void)gl;
  std::printf("no renderer in this build (FLEETBED_BUILD_RENDERS=OFF): %s not drawn\n",
              path.c_str());
  return kExitOk;
#else
  renders::BatchFigureData data;
  data.title = out_dir + ": " + std::to_string(rows.size()) + " runs";
  auto bar = [](const nlohmann::json& p) {
    return renders::RateBar{p["count"].get<long>(), p["runs"].get<long>(), p["rate"].get<double>(),
                            p["wilson95"][0].get<double>(), p["wilson95"][1].get<double>()};
  };
  for (const BatchGroup& group : batch_groups(rows, summary)) {
    const nlohmann::json s = sim::batch_summary(group.rows, nlohmann::json::object(),
                                                static_cast<long>(group.rows.size()));
    data.groups.push_back({group.label, bar(s["success"]), bar(s["collision"])});
  }
  // The runs summary.json's timing.planning_s counts: all but failed generations and
  // invalid instances.
  for (const sim::RunRow& r : rows)
    if (r.status != "generator_failed" && !r.invalid_instance())
      data.planning_s.push_back(r.plan_wall_s);
  std::string name, context;
  renders::GlBackend backend = renders::default_gl_backend();
  gl_backend_problem(gl, name);
  renders::parse_gl_backend(name, backend);
  const std::string error =
      renders::write_batch_summary_png(data, path, 1280, 720, backend, context);
  if (!error.empty()) {
    std::cerr << "fleetbed: " << error << " (the batch's other files are written)\n";
    return kExitFailure;
  }
  std::printf("wrote %s (GL context %s)\n", path.c_str(), context.c_str());
  return kExitOk;
#endif
}

}  // namespace fleetbed::app
