// render_run(): video through ffmpeg (checked with ffprobe), the PNG fallback without
// ffmpeg, the figures, and re-rendering a saved run from its files; VideoWriter's file
// handling with a stand-in encoder.
#include "fleetbed/renders/run_render.h"
#include "fleetbed/record/files.h"
#include "fleetbed/record/run_folder.h"
#include "fleetbed/renders/video_writer.h"
#include "record/test_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

namespace fleetbed::renders {
namespace {

namespace fs = std::filesystem;

// Small and short: 160x120 px at 10 fps over the 4 s trace = 41 frames.
RenderRequest small_request(const std::string& out_dir) {
  RenderRequest r;
  r.params.width = 160;
  r.params.height = 120;
  r.params.fps = 10.0;
  r.out_dir = out_dir;
  return r;
}

bool have_program(const char* name) {
  const std::string cmd = std::string("command -v ") + name + " > /dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

std::string run_and_capture(const std::string& command) {
  std::string out;
  FILE* p = ::popen(command.c_str(), "r");
  if (p == nullptr) return out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  ::pclose(p);
  return out;
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

size_t count_pngs(const fs::path& dir) {
  size_t n = 0;
  if (!fs::exists(dir)) return 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".png" ? 1 : 0;
  return n;
}

TEST(RunRender, VideoHasTheExpectedFramesAndSize) {
  if (!have_program("ffmpeg") || !have_program("ffprobe"))
    GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  const test::TestRun run = test::make_test_run();
  test::TempDir dir("render_video");
  RenderRequest request = small_request(dir.path.string());
  request.video = true;
  const RenderOutcome outcome =
      render_run(request, {run.scenario, run.plan, run.history, run.trace, run.collisions});
  ASSERT_EQ(outcome.status, RenderStatus::ok) << outcome.message;
  EXPECT_EQ(outcome.frames, 41);
  const std::string video = dir.file("video.mp4");
  ASSERT_TRUE(fs::exists(video));
  EXPECT_FALSE(fs::exists(dir.path / "frames"));          // frames only when asked for
  for (const auto& e : fs::directory_iterator(dir.path))  // no temporary left behind
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  const std::string probe = run_and_capture(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,pix_fmt,nb_read_frames -of default=noprint_wrappers=1 '" +
      video + "'");
  EXPECT_NE(probe.find("codec_name=h264"), std::string::npos) << probe;
  EXPECT_NE(probe.find("width=160"), std::string::npos) << probe;
  EXPECT_NE(probe.find("height=120"), std::string::npos) << probe;
  EXPECT_NE(probe.find("pix_fmt=yuv420p"), std::string::npos) << probe;
  EXPECT_NE(probe.find("nb_read_frames=41"), std::string::npos) << probe;
}

TEST(RunRender, MissingFfmpegWritesThePngFramesInstead) {
  const test::TestRun run = test::make_test_run(10, 0.1);  // 1 s: 11 frames
  test::TempDir dir("render_no_ffmpeg");
  RenderRequest request = small_request(dir.path.string());
  request.video = true;
  request.ffmpeg = "fleetbed-test-no-such-ffmpeg";
  const RenderOutcome outcome =
      render_run(request, {run.scenario, run.plan, run.history, run.trace, run.collisions});
  EXPECT_EQ(outcome.status, RenderStatus::no_ffmpeg);
  EXPECT_NE(outcome.message.find("fleetbed-test-no-such-ffmpeg not found on PATH"),
            std::string::npos)
      << outcome.message;
  EXPECT_NE(outcome.message.find("as PNG"), std::string::npos) << outcome.message;
  EXPECT_FALSE(fs::exists(dir.path / "video.mp4"));
  EXPECT_EQ(count_pngs(dir.path / "frames"), 11u);
  EXPECT_TRUE(fs::exists(dir.path / "frames" / "frame_00000.png"));
  EXPECT_TRUE(fs::exists(dir.path / "frames" / "frame_00010.png"));
  // A shorter render into the same folder leaves no frames of the longer one behind.
  const test::TestRun shorter = test::make_test_run(5, 0.1);
  render_run(request,
             {shorter.scenario, shorter.plan, shorter.history, shorter.trace, shorter.collisions});
  EXPECT_EQ(count_pngs(dir.path / "frames"), 6u);
}

// A render killed while writing a frame leaves its temporary (frame_NNNNN.png.tmp.PID.N); the
// next render into the folder removes it, and keeps a live process's temporary and other
// files. A frame numbered past five digits is a frame too.
TEST(RunRender, StaleFrameTemporariesAndLongFrameNamesAreCleanedUp) {
  const test::TestRun run = test::make_test_run(5, 0.1);
  test::TempDir dir("render_stale_frames");
  const fs::path frames = dir.path / "frames";
  fs::create_directories(frames);
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_EQ(::waitpid(child, nullptr, 0), child);
  const std::string dead = std::to_string(child), alive = std::to_string(::getpid());
  const std::vector<std::string> stale = {"frame_00003.png.tmp." + dead + ".0", "frame_123456.png"};
  const std::vector<std::string> kept = {"frame_00003.png.tmp." + alive + ".7", "notes.txt",
                                         "frame_12.png"};
  for (const auto& name : stale) std::ofstream(frames / name) << "old";
  for (const auto& name : kept) std::ofstream(frames / name) << "keep";
  RenderRequest request = small_request(dir.path.string());
  request.frames = true;
  render_run(request, {run.scenario, run.plan, run.history, run.trace, run.collisions});
  for (const auto& name : stale) EXPECT_FALSE(fs::exists(frames / name)) << name;
  for (const auto& name : kept) EXPECT_TRUE(fs::exists(frames / name)) << name;
  EXPECT_EQ(count_pngs(frames), 6u + 1u);  // the new frames and frame_12.png
}

// No run lasts longer than limits::kMaxSimDuration: a trace that claims to (an edited
// trace.csv) is refused with a message instead of being rendered for days.
TEST(RunRender, ATraceLongerThanAnyRunIsRefused) {
  test::TestRun run = test::make_test_run(5, 0.1);
  run.trace.back().t = 1e300;
  test::TempDir dir("render_long_trace");
  RenderRequest request = small_request(dir.path.string());
  request.frames = true;
  const RenderOutcome outcome =
      render_run(request, {run.scenario, run.plan, run.history, run.trace, run.collisions});
  EXPECT_EQ(outcome.status, RenderStatus::failed);
  EXPECT_NE(outcome.message.find("longer than any run"), std::string::npos) << outcome.message;
  EXPECT_EQ(outcome.frames, 0);
}

TEST(RunRender, FailingFfmpegIsAnErrorNotAHang) {
  const test::TestRun run = test::make_test_run(10, 0.1);
  test::TempDir dir("render_bad_ffmpeg");
  RenderRequest request = small_request(dir.path.string());
  request.video = true;
  request.ffmpeg = "false";  // starts, reads nothing, exits 1
  const RenderOutcome outcome =
      render_run(request, {run.scenario, run.plan, run.history, run.trace, run.collisions});
  EXPECT_EQ(outcome.status, RenderStatus::failed);
  EXPECT_FALSE(outcome.message.empty());
  EXPECT_FALSE(fs::exists(dir.path / "video.mp4"));
}

TEST(RunRender, FiguresAreWritten) {
  const test::TestRun run = test::make_test_run();
  test::TempDir dir("render_figures");
  RenderRequest request = small_request(dir.path.string());
  request.figures = true;
  const RenderOutcome outcome =
      render_run(request, {run.scenario, run.plan, run.history, run.trace, run.collisions});
  ASSERT_EQ(outcome.status, RenderStatus::ok) << outcome.message;
  for (const char* name : {"plan.png", "convergence.png", "curvature.png"}) {
    ASSERT_TRUE(fs::exists(dir.path / name)) << name;
    EXPECT_EQ(read_all(dir.path / name).substr(1, 3), "PNG") << name;
  }
  EXPECT_EQ(outcome.frames, 0);
}

TEST(RunRender, SavedRunGivesTheSameFrames) {
  const test::TestRun run = test::make_test_run(20, 0.1);
  test::TempDir live("render_live"), saved("render_saved");

  // During the run: from memory.
  RenderRequest request = small_request(live.path.string());
  request.frames = true;
  const RenderOutcome a =
      render_run(request, {run.scenario, run.plan, run.history, run.trace, run.collisions});
  ASSERT_EQ(a.status, RenderStatus::ok) << a.message;

  // After the run: write the run folder as the run does, read it back, render again.
  write_run_folder(saved.path.string(), test::make_test_record(run));
  const RunFolderRead back = read_run_folder(saved.path.string());
  ASSERT_TRUE(back.ok()) << back.error;
  const RunRecord& r = back.record;
  ASSERT_TRUE(r.execution.has_value());

  request.out_dir = saved.path.string();
  const RenderOutcome b = render_run(request, {run.scenario, r.plan.trajectories, r.plan.history,
                                               r.trace, r.execution->collisions});
  ASSERT_EQ(b.status, RenderStatus::ok) << b.message;
  ASSERT_EQ(a.frames, b.frames);
  ASSERT_EQ(a.frames, 21);
  for (int i = 0; i < a.frames; ++i) {
    const std::string fa = frame_file_name((live.path / "frames").string(), i);
    const std::string fb = frame_file_name((saved.path / "frames").string(), i);
    EXPECT_EQ(read_all(fa), read_all(fb)) << "frame " << i;
  }
}

TEST(VideoWriter, ArgumentsAreTheDocumentedOnes) {
  VideoSettings s;
  s.width = 640;
  s.height = 360;
  s.fps = 25;
  const auto args = VideoWriter::ffmpeg_arguments(s, "out.mp4");
  std::string joined;
  for (const auto& a : args) joined += a + " ";
  EXPECT_NE(joined.find("-f rawvideo -pix_fmt rgb24 -s 640x360 -r 25 -i - "), std::string::npos)
      << joined;
  EXPECT_NE(joined.find("-c:v libx264"), std::string::npos) << joined;
  EXPECT_NE(joined.find("-pix_fmt yuv420p"), std::string::npos) << joined;
  EXPECT_EQ(args.back(), "out.mp4");
}

// A stand-in for ffmpeg: a shell script that copies the raw frames from its stdin to its last
// argument (the output file) and then exits with `status`. Lets the file handling be tested
// byte for byte, without an encoder.
std::string fake_ffmpeg(const test::TempDir& dir, int status) {
  const std::string path = dir.file("fake-ffmpeg-" + std::to_string(status));
  {
    std::ofstream script(path);
    script << "#!/bin/sh\nfor last; do :; done\ncat > \"$last\"\nexit " << status << "\n";
  }
  fs::permissions(path, fs::perms::owner_all);
  return path;
}

std::vector<std::string> names_in(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Three 2x2 frames, each a different byte.
std::string write_three_frames(VideoWriter& w) {
  std::string all;
  std::string error;
  for (int i = 0; i < 3; ++i) {
    const std::vector<std::uint8_t> frame(2 * 2 * 3, static_cast<std::uint8_t>('a' + i));
    EXPECT_TRUE(w.write_frame(frame, error)) << error;
    all += std::string(frame.begin(), frame.end());
  }
  return all;
}

TEST(VideoWriter, FinishedVideoIsCompleteAndNoTemporaryFileRemains) {
  test::TempDir tools("video_tools"), out("video_out");
  VideoSettings s;
  s.width = 2;
  s.height = 2;
  s.ffmpeg = fake_ffmpeg(tools, 0);
  VideoWriter w;
  std::string error;
  ASSERT_EQ(w.open(out.file("video.mp4"), s, error), VideoOpenStatus::ok) << error;
  const std::string frames = write_three_frames(w);
  ASSERT_TRUE(w.finish(error)) << error;
  EXPECT_EQ(read_all(out.path / "video.mp4"), frames);
  EXPECT_EQ(names_in(out.path), std::vector<std::string>{"video.mp4"});
}

TEST(VideoWriter, FailingEncoderLeavesNoFileBehind) {
  // The encoder wrote everything to the temporary file, then failed: neither that file nor
  // a video may remain, and an older video stays as it was.
  test::TempDir tools("video_tools_fail"), out("video_out_fail");
  write_file_atomic(out.file("video.mp4"), "older video");
  VideoSettings s;
  s.width = 2;
  s.height = 2;
  s.ffmpeg = fake_ffmpeg(tools, 3);
  VideoWriter w;
  std::string error;
  ASSERT_EQ(w.open(out.file("video.mp4"), s, error), VideoOpenStatus::ok) << error;
  write_three_frames(w);
  EXPECT_FALSE(w.finish(error));
  EXPECT_NE(error.find("exit status 3"), std::string::npos) << error;
  EXPECT_EQ(read_all(out.path / "video.mp4"), "older video");
  EXPECT_EQ(names_in(out.path), std::vector<std::string>{"video.mp4"});
}

TEST(VideoWriter, FailedRenameLeavesNoTemporaryFile) {
  test::TempDir tools("video_tools_rename"), out("video_out_rename");
  fs::create_directories(out.path / "video.mp4" / "inside");  // a folder in the way
  VideoSettings s;
  s.width = 2;
  s.height = 2;
  s.ffmpeg = fake_ffmpeg(tools, 0);
  VideoWriter w;
  std::string error;
  ASSERT_EQ(w.open(out.file("video.mp4"), s, error), VideoOpenStatus::ok) << error;
  write_three_frames(w);
  EXPECT_FALSE(w.finish(error));
  EXPECT_NE(error.find("renaming"), std::string::npos) << error;
  EXPECT_EQ(names_in(out.path), std::vector<std::string>{"video.mp4"});
  EXPECT_TRUE(fs::is_directory(out.path / "video.mp4" / "inside"));
}

TEST(VideoWriter, OddSizesAreRefused) {
  VideoWriter w;
  VideoSettings s;
  s.width = 161;
  s.height = 120;
  std::string error;
  EXPECT_EQ(w.open("/tmp/never.mp4", s, error), VideoOpenStatus::failed);
  EXPECT_NE(error.find("even"), std::string::npos);
}

}  // namespace
}  // namespace fleetbed::renders
