// `fleetbed render RUN_DIR` end to end (the built program on a saved run folder), and
// render_run_outputs(), the call `fleetbed run` makes: exit statuses and the PNG
// fallback when ffmpeg is not on the PATH.
#include "commands.h"
#include "fleetbed/record/run_folder.h"
#include "fleetbed/renders/run_render.h"
#include "fleetbed/scenario/scenario_loader.h"
#include "record/test_scene.h"
#include "render_options.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fleetbed::app {
namespace {

namespace fs = std::filesystem;

const std::string kProgram = std::string(FLEETBED_BINARY_DIR) + "/app/fleetbed";

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a command line through the shell (test only) and returns its exit status.
int exit_status(const std::string& command) {
  const int rc = std::system(command.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// Writes the run folder `fleetbed run` leaves behind for the test run.
void write_test_run_folder(const test::TestRun& run, const std::string& dir) {
  write_run_folder(dir, test::make_test_record(run));
}

// The small frames-only render both saved-run tests compare with `--frames --size 160x120
// --fps 10`.
renders::RenderRequest small_frames(const std::string& out_dir) {
  renders::RenderRequest request;
  request.frames = true;
  request.params.width = 160;
  request.params.height = 120;
  request.params.fps = 10;
  request.out_dir = out_dir;
  return request;
}

// Renders `run_dir` with the built program into run_dir/out and expects its `frames` frames
// to equal those in live_frames, byte for byte.
void expect_render_command_matches(const test::TempDir& run_dir, const std::string& live_frames,
                                   int frames) {
  const std::string out = run_dir.file("out");
  ASSERT_EQ(exit_status(kProgram + " render " + run_dir.path.string() +
                        " --frames --size 160x120 --fps 10 --out " + out + " > /dev/null"),
            0);
  for (int i = 0; i < frames; ++i)
    EXPECT_EQ(read_all(renders::frame_file_name(out + "/frames", i)),
              read_all(renders::frame_file_name(live_frames, i)))
        << "frame " << i;
}

TEST(RenderCommand, SavedRunGivesTheFramesOfTheLiveRun) {
  const test::TestRun made = test::make_test_run(20, 0.1);
  test::TempDir run_dir("render_cmd_run"), live_dir("render_cmd_live");
  write_test_run_folder(made, run_dir.path.string());
  // The live render uses the scenario as the run saved it (YAML round trip), as
  // `fleetbed run` renders the scenario it loaded.
  const ScenarioLoad load = load_scenario_file(run_dir.file("scenario.yaml"));
  ASSERT_TRUE(load.ok()) << load.error->to_string();

  renders::RenderRequest request = small_frames(live_dir.path.string());
  const auto live = renders::render_run(
      request, {*load.scenario, made.plan, made.history, made.trace, made.collisions});
  ASSERT_EQ(live.status, renders::RenderStatus::ok) << live.message;
  ASSERT_EQ(live.frames, 21);
  expect_render_command_matches(run_dir, live_dir.file("frames"), live.frames);
}

// A plan made with its end headings marks a start that leaves sideways as a violation (the
// tangent arc is tighter than R_min). plan.csv loses that mark; `fleetbed render` takes it
// back from report.json, so a saved run still draws what the live run drew.
TEST(RenderCommand, SavedRunKeepsTheEndHeadingsOfItsPlans) {
  test::TestRun made = test::make_test_run(20, 0.1);
  made.scenario.vehicles[0].start.heading = 1.2;  // alpha's plan leaves along +x: 69 deg off
  made.plan[0].end_headings = EndHeadings{1.2, 0.0};
  test::TempDir run_dir("render_cmd_ends"), live_dir("render_cmd_ends_live"),
      unmarked_dir("render_cmd_unmarked");
  write_test_run_folder(made, run_dir.path.string());  // report.json marks alpha's plan
  const ScenarioLoad load = load_scenario_file(run_dir.file("scenario.yaml"));
  ASSERT_TRUE(load.ok()) << load.error->to_string();

  renders::RenderRequest request = small_frames(live_dir.path.string());
  const auto live = renders::render_run(
      request, {*load.scenario, made.plan, made.history, made.trace, made.collisions});
  ASSERT_EQ(live.status, renders::RenderStatus::ok) << live.message;
  // The mark shows: without it the first frame differs (no ring at alpha's start).
  std::vector<Trajectory> unmarked = made.plan;
  unmarked[0].end_headings.reset();
  request.out_dir = unmarked_dir.path.string();
  ASSERT_EQ(renders::render_run(
                request, {*load.scenario, unmarked, made.history, made.trace, made.collisions})
                .status,
            renders::RenderStatus::ok);
  ASSERT_NE(read_all(renders::frame_file_name(unmarked_dir.file("frames"), 0)),
            read_all(renders::frame_file_name(live_dir.file("frames"), 0)));

  expect_render_command_matches(run_dir, live_dir.file("frames"), live.frames);
}

TEST(RenderCommand, MissingFfmpegExitsWithThreeAndKeepsTheFrames) {
  const test::TestRun made = test::make_test_run(10, 0.1);
  test::TempDir run_dir("render_cmd_noffmpeg");
  write_test_run_folder(made, run_dir.path.string());
  fs::create_directories(run_dir.path / "empty-path");
  const std::string command =
      "PATH=" + run_dir.file("empty-path") + " " + kProgram + " render " + run_dir.path.string() +
      " --video --size 160x120 --fps 10 > /dev/null 2> " + run_dir.file("stderr.txt");
  EXPECT_EQ(exit_status(command), 3);
  const std::string message = read_all(run_dir.path / "stderr.txt");
  EXPECT_NE(message.find("ffmpeg not found on PATH"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(run_dir.path / "video.mp4"));
  EXPECT_TRUE(fs::exists(run_dir.path / "frames" / "frame_00010.png"));
}

TEST(RenderCommand, NotARunFolderIsBadInput) {
  test::TempDir dir("render_cmd_empty");
  EXPECT_EQ(exit_status(kProgram + " render " + dir.path.string() + " --frames 2> /dev/null"), 2);
  EXPECT_EQ(exit_status(kProgram + " render " + dir.path.string() + " --size 161x120 2> /dev/null"),
            2);
}

// A run whose writing failed half way (the marker is still there) is not rendered as if whole.
TEST(RenderCommand, IncompleteRunFolderIsBadInput) {
  test::TempDir dir("render_cmd_incomplete");
  write_test_run_folder(test::make_test_run(10, 0.1), dir.path.string());
  std::ofstream(dir.file(kIncompleteMarker)) << "interrupted\n";
  EXPECT_EQ(exit_status(kProgram + " render " + dir.path.string() + " --frames 2> " +
                        dir.file("err.txt")),
            2);
  EXPECT_NE(read_all(dir.path / "err.txt").find("incomplete"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir.path / "frames"));
}

// --gl and FLEETBED_GL choose the context, the option over the variable; the render log
// names the context and the font.
TEST(RenderCommand, GlOptionAndEnvironmentChooseTheContext) {
  test::TempDir dir("render_cmd_gl");
  write_test_run_folder(test::make_test_run(10, 0.1), dir.path.string());
  const struct {
    const char* env;
    const char* option;
    renders::GlBackend want;
  } cases[] = {{"", "", renders::default_gl_backend()},
               {"FLEETBED_GL=egl ", "", renders::GlBackend::egl},
               {"FLEETBED_GL=osmesa ", "", renders::GlBackend::osmesa},
               {"FLEETBED_GL=osmesa ", "--gl egl", renders::GlBackend::egl},
               {"FLEETBED_GL=egl ", "--gl osmesa", renders::GlBackend::osmesa}};
  for (const auto& c : cases) {
    if (!renders::gl_backend_available(c.want)) continue;
    const std::string command = std::string(c.env) + kProgram + " render " + dir.path.string() +
                                " --figures --size 160x120 " + c.option + " > " +
                                dir.file("log.txt");
    ASSERT_EQ(exit_status(command), 0) << command;
    const std::string log = read_all(dir.path / "log.txt");
    EXPECT_NE(log.find(std::string("(--gl ") + renders::gl_backend_name(c.want) + ")"),
              std::string::npos)
        << command << "\n"
        << log;
    EXPECT_NE(log.find(c.want == renders::GlBackend::egl ? "GL context EGL surfaceless"
                                                         : "GL context OSMesa"),
              std::string::npos)
        << log;
    EXPECT_NE(log.find("text: "), std::string::npos) << log;
  }
}

TEST(RenderCommand, UnknownOrMissingGlBackendIsBadInputAndWritesNothing) {
  test::TempDir dir("render_cmd_bad_gl");
  write_test_run_folder(test::make_test_run(10, 0.1), dir.path.string());
  const std::string render = kProgram + " render " + dir.path.string() + " --figures ";
  EXPECT_EQ(exit_status("FLEETBED_GL=vulkan " + render + "2> " + dir.file("err.txt")), 2);
  EXPECT_NE(read_all(dir.path / "err.txt")
                .find("FLEETBED_GL: expected osmesa or egl, got "
                      "'vulkan'"),
            std::string::npos)
      << read_all(dir.path / "err.txt");
  EXPECT_EQ(exit_status(render + "--gl vulkan 2> /dev/null"), 2);
  for (renders::GlBackend b : {renders::GlBackend::osmesa, renders::GlBackend::egl}) {
    if (renders::gl_backend_available(b)) continue;
    const std::string name = renders::gl_backend_name(b);
    EXPECT_EQ(exit_status(render + "--gl " + name + " 2> " + dir.file("err.txt")), 2);
    EXPECT_NE(read_all(dir.path / "err.txt").find("this build has no " + name), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(dir.path / "plan.png"));
}

// Without a readable TrueType font the text falls back to the bitmap font, and the log
// says so; the figures are still written, with different text pixels.
TEST(RenderCommand, WithoutTrueTypeFontTextFallsBackToTheBitmapFont) {
  test::TempDir dir("render_cmd_font");
  write_test_run_folder(test::make_test_run(10, 0.1), dir.path.string());
  const std::string render =
      kProgram + " render " + dir.path.string() + " --figures --size " + "320x240 --out ";
  ASSERT_EQ(exit_status("FLEETBED_FONT=/nonexistent/font.ttf " + render + dir.file("bitmap") +
                        " > " + dir.file("log.txt")),
            0);
  const std::string log = read_all(dir.path / "log.txt");
  EXPECT_NE(log.find("text: bitmap font (stb_easy_font): FLEETBED_FONT=/nonexistent/font.ttf "
                     "cannot be read"),
            std::string::npos)
      << log;
  ASSERT_EQ(exit_status(render + dir.file("truetype") + " > " + dir.file("log.txt")), 0);
  EXPECT_NE(read_all(dir.path / "log.txt").find("text: TrueType "), std::string::npos)
      << "fonts-dejavu-core is a dependency (tools/install-deps.sh)";
  const std::string bitmap = read_all(dir.path / "bitmap" / "convergence.png");
  EXPECT_FALSE(bitmap.empty());
  EXPECT_NE(bitmap, read_all(dir.path / "truetype" / "convergence.png"));
}

// report.json of a run that renders names the context; one that does not render has no
// "render" object (the golden report.json files are unchanged).
TEST(RunCommand, ReportNamesTheGlContextOnlyWhenTheRunRenders) {
  test::TempDir dir("run_cmd_gl");
  const std::string run = kProgram + " run " + std::string(FLEETBED_SOURCE_DIR) +
                          "/scenarios/thesis-case-1.yaml --vehicle-model agv --duration 2 ";
  ASSERT_EQ(exit_status(run + "--out " + dir.file("plain") + " > /dev/null"), 0);
  const auto plain = nlohmann::json::parse(read_all(dir.path / "plain" / "report.json"));
  EXPECT_FALSE(plain.contains("render"));
  ASSERT_EQ(
      exit_status(run + "--figures --size 160x120 --out " + dir.file("drawn") + " > /dev/null"), 0);
  auto drawn = nlohmann::json::parse(read_all(dir.path / "drawn" / "report.json"));
  ASSERT_TRUE(drawn.contains("render")) << drawn.dump(2);
  EXPECT_EQ(drawn["render"]["gl"], renders::gl_backend_name(renders::default_gl_backend()));
  EXPECT_NE(drawn["render"]["context"].get<std::string>().find("llvmpipe"), std::string::npos);
  EXPECT_FALSE(drawn["render"]["font"].get<std::string>().empty());
  drawn.erase("render");  // the rest has the keys of the same run's report (times vary)
  for (const auto& [key, value] : plain.items()) EXPECT_TRUE(drawn.contains(key)) << key;
  EXPECT_EQ(drawn.size(), plain.size());
  EXPECT_EQ(drawn["collisions"], plain["collisions"]);
}

TEST(RenderRunOutputs, EmptyPathGivesStatusThreeAndPngs) {
  const test::TestRun run = test::make_test_run(10, 0.1);
  test::TempDir dir("render_outputs_path");
  fs::create_directories(dir.path / "empty-path");
  RenderOptions options;
  options.video = true;
  options.size = "160x120";
  options.fps = 10;
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", dir.file("empty-path").c_str(), 1);
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  const int status = render_run_outputs(options, test::make_test_record(run), dir.file("out"));
  ::testing::internal::GetCapturedStdout();
  const std::string message = ::testing::internal::GetCapturedStderr();
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(status, kExitNoVideo);
  EXPECT_NE(message.find("not found on PATH"), std::string::npos) << message;
  EXPECT_TRUE(fs::exists(dir.path / "out" / "frames" / "frame_00000.png"));
}

TEST(RenderRunOutputs, NothingAskedWritesNothing) {
  const test::TestRun run = test::make_test_run(10, 0.1);
  test::TempDir dir("render_outputs_none");
  EXPECT_EQ(render_run_outputs(RenderOptions{}, test::make_test_record(run), dir.file("out")),
            kExitOk);
  EXPECT_FALSE(fs::exists(dir.path / "out"));
}

TEST(RenderOptions, FrameSizes) {
  int w = 0, h = 0;
  EXPECT_TRUE(parse_frame_size("1280x720", w, h));
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 720);
  for (const char* bad :
       {"", "x", "1280", "1280x", "x720", "1281x720", "-2x4", "12.5x4", "0x0", "100000x2"})
    EXPECT_FALSE(parse_frame_size(bad, w, h)) << bad;
}

}  // namespace
}  // namespace fleetbed::app
