// Rendering throughput for a 10-vehicle scene: frames drawn per second (build the
// picture, paint it with llvmpipe, read it back) at 720p and 1080p with each GL context
// (OSMesa, EGL), PNG encoding time per frame, and end-to-end video frames per second
// including ffmpeg (libx264), again with each context.
#include "fleetbed/renders/gl_context.h"
#include "fleetbed/renders/gl_painter.h"
#include "fleetbed/renders/image_io.h"
#include "fleetbed/renders/run_render.h"
#include "fleetbed/renders/scene_data.h"
#include "fleetbed/renders/scene_pictures.h"

#include <benchmark/benchmark.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>

namespace {

using namespace fleetbed;
using namespace fleetbed::renders;

// Ten vehicles on a circle of radius 15 m driving to the opposite side, around four
// obstacles, with 60-waypoint plans, a 0.05 s trace over 30 s and a few collisions.
struct BenchRun {
  Scenario scenario;
  std::vector<Trajectory> plan;
  std::vector<IterationRecord> history;
  Trace trace;
  std::vector<CollisionEvent> collisions;
};

const BenchRun& bench_run() {
  static const BenchRun run = [] {
    BenchRun r;
    r.scenario.name = "bench-10";
    r.scenario.world.bounds = Bounds{Vec2(-20, -20), Vec2(20, 20)};
    for (const Vec2& c : {Vec2(6, 6), Vec2(-6, 6), Vec2(6, -6), Vec2(-6, -6)})
      r.scenario.world.obstacles.push_back(Obstacle::circle(c, 2.0));
    r.scenario.world.obstacles.push_back(Obstacle::box(Vec2(0, 0), Vec2(3, 1.5), 0.4));
    const double duration = 30.0;
    for (int i = 0; i < 10; ++i) {
      const double a = 2.0 * kPi * i / 10.0;
      VehicleSpec v;
      v.name = "agv" + std::to_string(i + 1);
      v.start = {15 * std::cos(a), 15 * std::sin(a), a + kPi};
      v.goal = {-15 * std::cos(a), -15 * std::sin(a), a + kPi};
      r.scenario.vehicles.push_back(v);
      Trajectory tr;
      tr.vehicle = v.name;
      tr.dt = duration / 59.0;
      for (int k = 0; k < 60; ++k) {
        const double f = k / 59.0, bend = 3.0 * std::sin(kPi * f);
        const Vec2 along = (1 - f) * v.start.position() + f * v.goal.position();
        tr.points.push_back(along + bend * Vec2(-std::sin(a), std::cos(a)));
      }
      r.plan.push_back(tr);
    }
    for (int step = 0; step <= 600; ++step) {
      const double t = 0.05 * step;
      for (int i = 0; i < 10; ++i) {
        const Vec2 p = position_at_time(r.plan[static_cast<size_t>(i)], t);
        const Vec2 q = position_at_time(r.plan[static_cast<size_t>(i)], t + 0.1);
        TraceSample s;
        s.t = t;
        s.vehicle = i;
        s.x = p.x();
        s.y = p.y();
        s.heading = std::atan2(q.y() - p.y(), q.x() - p.x());
        s.steer = 0.2 * std::sin(t + i);
        r.trace.push_back(s);
      }
    }
    for (int k = 0; k < 300; ++k)
      r.history.push_back({k, 100.0 * std::exp(-0.03 * k), 0, 0, 0, 0, 0});
    for (int k = 0; k < 5; ++k)
      r.collisions.push_back(
          {3.0 + 5 * k, CollisionKind::vehicle_vehicle, "agv1", "agv2", k - 2.0, 1.0, 0.4});
    return r;
  }();
  return run;
}

// The GL backend of a benchmark's third argument (0 OSMesa, 1 EGL), named in its label.
GlBackend backend_of(benchmark::State& state) {
  const GlBackend backend = state.range(2) == 1 ? GlBackend::egl : GlBackend::osmesa;
  state.SetLabel(gl_backend_name(backend));
  return backend;
}

// Build + paint + read back one frame per iteration, walking through the run's time.
void BM_DrawFrame(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  const BenchRun& run = bench_run();
  const SceneData scene = make_scene_data(run.scenario, run.plan, run.trace, run.collisions);
  std::string error;
  auto context = create_offscreen_context(backend_of(state), width, height, error);
  if (!context) {
    state.SkipWithError(error.c_str());
    return;
  }
  const View view = scene_view(scene, width, height, 0.05);
  std::vector<std::uint8_t> rgb;
  int i = 0;
  for (auto _ : state) {
    const Picture picture = build_frame_picture(scene, view, std::fmod(i++ / 30.0, 30.0));
    if (!paint_picture(*context, picture, error) || !context->read_rgb(rgb, error)) {
      state.SkipWithError(error.c_str());
      break;
    }
    benchmark::DoNotOptimize(rgb.data());
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DrawFrame)
    ->Args({1280, 720, 0})
    ->Args({1280, 720, 1})
    ->Args({1920, 1080, 0})
    ->Args({1920, 1080, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Building the picture alone (no GL): the share of the CPU spent before painting.
void BM_BuildFramePicture(benchmark::State& state) {
  const BenchRun& run = bench_run();
  const SceneData scene = make_scene_data(run.scenario, run.plan, run.trace, run.collisions);
  const View view = scene_view(scene, 1280, 720, 0.05);
  int i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(build_frame_picture(scene, view, std::fmod(i++ / 30.0, 30.0)));
}
BENCHMARK(BM_BuildFramePicture)->Unit(benchmark::kMicrosecond);

// PNG encoding (stb_image_write at kPngCompressionLevel) of one rendered 720p frame.
void BM_EncodePng(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  const BenchRun& run = bench_run();
  const SceneData scene = make_scene_data(run.scenario, run.plan, run.trace, run.collisions);
  std::string error;
  auto context = create_offscreen_context(width, height, error);
  std::vector<std::uint8_t> rgb;
  paint_picture(*context, build_frame_picture(scene, scene_view(scene, width, height, 0.05), 12.0),
                error);
  context->read_rgb(rgb, error);
  size_t bytes = 0;
  for (auto _ : state) {
    const auto png = encode_png(width, height, rgb);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["png_kB"] = static_cast<double>(bytes) / 1024.0;
}
BENCHMARK(BM_EncodePng)
    ->Args({1280, 720})
    ->Args({1920, 1080})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The whole video path: render_run with --video for 10 s of the run at 30 fps (301
// frames) at 720p, ffmpeg encoding in parallel in its own process.
void BM_VideoEndToEnd(benchmark::State& state) {
  const BenchRun& run = bench_run();
  Trace first_ten_seconds;
  for (const TraceSample& s : run.trace)
    if (s.t <= 10.0) first_ten_seconds.push_back(s);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("fleetbed_bench_video_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  RenderRequest request;
  request.video = true;
  request.params.width = static_cast<int>(state.range(0));
  request.params.height = static_cast<int>(state.range(1));
  request.out_dir = dir.string();
  request.gl = backend_of(state);
  int frames = 0;
  for (auto _ : state) {
    const RenderOutcome outcome = render_run(
        request, {run.scenario, run.plan, run.history, first_ten_seconds, run.collisions});
    if (outcome.status != RenderStatus::ok) {
      state.SkipWithError(outcome.message.c_str());
      break;
    }
    frames += outcome.frames;
  }
  std::filesystem::remove_all(dir);
  state.counters["video_frames_per_s"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VideoEndToEnd)
    ->Args({1280, 720, 0})
    ->Args({1280, 720, 1})
    ->Args({1920, 1080, 0})
    ->Args({1920, 1080, 1})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
