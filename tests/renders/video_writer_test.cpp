// VideoWriter (renders/src/video_writer.cpp) against encoders that misbehave: stand-in
// ffmpeg scripts that stop reading, never exit, ignore SIGTERM, die mid-stream, or outlive
// the process that started them. Each must end in bounded time with the child reaped and
// ffmpeg's exit status and last lines in the error.
#include "fleetbed/renders/video_writer.h"
#include "record/test_scene.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace fleetbed::renders {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// Writes an executable shell script `name` into `dir` and returns its path.
std::string fake_ffmpeg(const test::TempDir& dir, const std::string& name,
                        const std::string& body) {
  const std::string path = dir.file(name);
  std::ofstream(path) << "#!/bin/sh\n" << body << "\n";
  ::chmod(path.c_str(), 0755);
  return path;
}

VideoSettings small_video(const std::string& ffmpeg) {
  VideoSettings s;
  s.width = 160;  // 57600 bytes a frame: the 64 KiB pipe holds about one
  s.height = 120;
  s.fps = 10.0;
  s.ffmpeg = ffmpeg;
  s.stall_timeout_s = 0.5;
  s.exit_timeout_s = 0.5;
  return s;
}

const std::vector<std::uint8_t> kFrame(160 * 120 * 3, 77);

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// True once `pid` is no process at all or only a zombie (not reaped by its new parent).
bool gone(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  if (!stat) return true;
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const std::size_t paren = text.rfind(')');
  return paren != std::string::npos && paren + 2 < text.size() && text[paren + 2] == 'Z';
}

/// Writes frames until one fails (at most 100); returns the error.
std::string write_until_failure(VideoWriter& video) {
  std::string error;
  for (int i = 0; i < 100; ++i)
    if (!video.write_frame(kFrame, error)) return error;
  return "";
}

TEST(VideoWriter, AnEncoderThatStopsReadingIsEndedWithinTheStallTimeout) {
  test::TempDir dir("video_stall");
  const std::string ffmpeg = fake_ffmpeg(dir, "ffmpeg", "echo 'fake: stuck' >&2\nexec sleep 1000");
  VideoWriter video;
  std::string error;
  ASSERT_EQ(video.open(dir.file("video.mp4"), small_video(ffmpeg), error), VideoOpenStatus::ok)
      << error;
  const pid_t pid = video.encoder_pid();
  ASSERT_GT(pid, 0);
  const auto start = Clock::now();
  error = write_until_failure(video);
  EXPECT_LT(seconds_since(start), 5.0);  // the 0.5 s stall and SIGTERM, nowhere near a hang
  EXPECT_NE(error.find("stalled"), std::string::npos) << error;
  EXPECT_NE(error.find("killed by signal 15"), std::string::npos) << error;
  EXPECT_NE(error.find("fake: stuck"), std::string::npos) << error;
  EXPECT_EQ(video.encoder_pid(), -1);
  EXPECT_EQ(::kill(pid, 0), -1);  // reaped: no zombie left behind either
  EXPECT_FALSE(video.finish(error));
  EXPECT_FALSE(fs::exists(dir.path / "video.mp4"));
}

TEST(VideoWriter, AnEncoderThatNeverExitsIsEndedAfterTheExitTimeout) {
  test::TempDir dir("video_no_exit");
  const std::string ffmpeg = fake_ffmpeg(
      dir, "ffmpeg", "cat > /dev/null\necho 'fake: flushing forever' >&2\nexec sleep 1000");
  VideoWriter video;
  std::string error;
  ASSERT_EQ(video.open(dir.file("video.mp4"), small_video(ffmpeg), error), VideoOpenStatus::ok)
      << error;
  const pid_t pid = video.encoder_pid();
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(video.write_frame(kFrame, error)) << error;
  const auto start = Clock::now();
  EXPECT_FALSE(video.finish(error));
  EXPECT_LT(seconds_since(start), 5.0);
  EXPECT_NE(error.find("did not exit within 0.5 s"), std::string::npos) << error;
  EXPECT_NE(error.find("fake: flushing forever"), std::string::npos) << error;
  EXPECT_EQ(::kill(pid, 0), -1);
  EXPECT_FALSE(fs::exists(dir.path / "video.mp4"));
  for (const auto& entry : fs::directory_iterator(dir.path))
    EXPECT_EQ(entry.path().filename().string().find("video.mp4"), std::string::npos)
        << entry.path();
}

TEST(VideoWriter, AnEncoderThatIgnoresSigtermIsKilled) {
  test::TempDir dir("video_sigterm");
  const std::string ffmpeg = fake_ffmpeg(dir, "ffmpeg", "trap '' TERM\nexec sleep 1000");
  VideoWriter video;
  std::string error;
  ASSERT_EQ(video.open(dir.file("video.mp4"), small_video(ffmpeg), error), VideoOpenStatus::ok)
      << error;
  const pid_t pid = video.encoder_pid();
  const auto start = Clock::now();
  error = write_until_failure(video);
  EXPECT_LT(seconds_since(start), 10.0);  // stall, the grace period, SIGKILL
  EXPECT_NE(error.find("killed by signal 9"), std::string::npos) << error;
  EXPECT_NE(error.find("it wrote nothing"), std::string::npos) << error;
  EXPECT_EQ(::kill(pid, 0), -1);
}

TEST(VideoWriter, AnEncoderThatDiesGivesItsExitStatusAndLastLines) {
  test::TempDir dir("video_dies");
  const std::string ffmpeg =
      fake_ffmpeg(dir, "ffmpeg",
                  "head -c 1000 > /dev/null\necho 'fake: line 1' >&2\n"
                  "echo 'fake: on stdout'\necho 'fake: out of cheese' >&2\nexit 3");
  VideoWriter video;
  std::string error;
  ASSERT_EQ(video.open(dir.file("video.mp4"), small_video(ffmpeg), error), VideoOpenStatus::ok)
      << error;
  error = write_until_failure(video);
  EXPECT_NE(error.find("exit status 3"), std::string::npos) << error;
  // stdout and stderr in the order written: both went to the writer, not to our stdout.
  EXPECT_NE(error.find("fake: line 1 | fake: on stdout | fake: out of cheese"), std::string::npos)
      << error;
  EXPECT_FALSE(fs::exists(dir.path / "video.mp4"));
}

TEST(VideoWriter, AnEncoderDiesWithTheProcessThatStartedIt) {
  test::TempDir dir("video_orphan");
  const std::string ffmpeg = fake_ffmpeg(dir, "ffmpeg", "exec sleep 1000");
  int report[2];
  ASSERT_EQ(::pipe(report), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // Stands for fleetbed: opens a video, says who its encoder is, and waits to be killed.
    VideoWriter video;
    std::string error;
    pid_t encoder = -1;
    if (video.open(dir.file("video.mp4"), small_video(ffmpeg), error) == VideoOpenStatus::ok)
      encoder = video.encoder_pid();
    if (::write(report[1], &encoder, sizeof encoder) != sizeof encoder) ::_exit(1);
    for (;;) ::pause();
  }
  ::close(report[1]);
  pid_t encoder = -1;
  ASSERT_EQ(::read(report[0], &encoder, sizeof encoder), static_cast<ssize_t>(sizeof encoder));
  ::close(report[0]);
  ASSERT_GT(encoder, 0);
  EXPECT_FALSE(gone(encoder));
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  const auto start = Clock::now();
  while (!gone(encoder) && seconds_since(start) < 5.0)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_TRUE(gone(encoder)) << "the encoder " << encoder << " outlived the killed process";
  if (!gone(encoder)) ::kill(encoder, SIGKILL);
}

#ifdef FLEETBED_TEST_HAVE_CLI
TEST(VideoWriter, FleetbedRunWithADyingEncoderExits1WithItsFilesIntact) {
  test::TempDir dir("video_cli");
  fake_ffmpeg(
      dir, "ffmpeg",
      "head -c 1000 > /dev/null\necho 'fake: on stdout'\necho 'fake: out of cheese' >&2\nexit 3");
  const std::string out = dir.file("run");
  const std::string command =
      "PATH='" + dir.path.string() + "':\"$PATH\" '" FLEETBED_BINARY_DIR "/app/fleetbed' run '" +
      FLEETBED_SOURCE_DIR
      "/scenarios/thesis-case-1.yaml' --vehicle-model agv --video --size 160x120 --out '" +
      out + "' > '" + dir.file("stdout") + "' 2> '" + dir.file("stderr") + "'";
  const char* argv[] = {"/bin/sh", "-c", command.c_str(), nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ), 0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  auto read = [](const std::string& path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const std::string stdout_text = read(dir.file("stdout")), stderr_text = read(dir.file("stderr"));
  ASSERT_TRUE(WIFEXITED(status)) << stderr_text;
  EXPECT_EQ(WEXITSTATUS(status), 1) << stderr_text;
  EXPECT_NE(stderr_text.find("exit status 3"), std::string::npos) << stderr_text;
  EXPECT_NE(stderr_text.find("fake: out of cheese"), std::string::npos) << stderr_text;
  EXPECT_EQ(stdout_text.find("fake:"), std::string::npos) << stdout_text;
  for (const char* file :
       {"plan.csv", "trace.csv", "convergence.csv", "report.json", "scenario.yaml"})
    EXPECT_GT(fs::file_size(fs::path(out) / file), 0u) << file;
  EXPECT_FALSE(fs::exists(fs::path(out) / "video.mp4"));
}
#endif

}  // namespace
}  // namespace fleetbed::renders
