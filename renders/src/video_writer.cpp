#include "fleetbed/renders/video_writer.h"

#include "fleetbed/record/files.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace fleetbed::renders {
namespace {

std::string format_fps(double fps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", fps);
  return buf;
}

// Writes all of `size` bytes, retrying on EINTR and short writes.
bool write_all(int fd, const std::uint8_t* data, size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

}  // namespace

std::vector<std::string> VideoWriter::ffmpeg_arguments(const VideoSettings& s, const std::string& output) {
  const std::string size = std::to_string(s.width) + "x" + std::to_string(s.height);
  return {s.ffmpeg, "-hide_banner", "-loglevel", "error", "-y",
          "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", size, "-r", format_fps(s.fps), "-i", "-",
          "-an", "-c:v", "libx264", "-preset", s.preset, "-crf", std::to_string(s.crf), "-pix_fmt", "yuv420p",
          "-f", "mp4", output};
}

VideoOpenStatus VideoWriter::open(const std::string& path, const VideoSettings& settings, std::string& error) {
  abandon();
  if (settings.width <= 0 || settings.height <= 0 || settings.width % 2 != 0 || settings.height % 2 != 0) {
    error = "video size must be positive and even, got " + std::to_string(settings.width) + "x" +
            std::to_string(settings.height);
    return VideoOpenStatus::failed;
  }
  if (!(settings.fps > 0.0)) {
    error = "video frame rate must be positive";
    return VideoOpenStatus::failed;
  }
  settings_ = settings;
  path_ = path;
  temp_path_ = temporary_path(path);
  frames_ = 0;

  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    error = std::string("cannot create a pipe for ffmpeg: ") + std::strerror(errno);
    return VideoOpenStatus::failed;
  }
  // ffmpeg reads the pipe as its stdin; our end stays close-on-exec.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  const std::vector<std::string> args = ffmpeg_arguments(settings, temp_path_);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int rc = ::posix_spawnp(&pid_, settings.ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    pid_ = -1;
    if (rc == ENOENT || rc == EACCES || rc == ENOTDIR) {
      error = "'" + settings.ffmpeg + "' was not found on PATH (" + std::strerror(rc) + ")";
      return VideoOpenStatus::ffmpeg_missing;
    }
    error = "cannot start " + settings.ffmpeg + ": " + std::strerror(rc);
    return VideoOpenStatus::failed;
  }
  pipe_fd_ = fds[1];
  return VideoOpenStatus::ok;
}

bool VideoWriter::write_frame(const std::vector<std::uint8_t>& rgb, std::string& error) {
  if (pipe_fd_ < 0) {
    error = "video is not open";
    return false;
  }
  const size_t expected = static_cast<size_t>(settings_.width) * static_cast<size_t>(settings_.height) * 3;
  if (rgb.size() != expected) {
    error = "frame of " + std::to_string(rgb.size()) + " bytes, expected " + std::to_string(expected);
    return false;
  }
  // A dead ffmpeg must give EPIPE here, not kill this process with SIGPIPE.
  struct sigaction ignore {}, previous {};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);
  const bool ok = write_all(pipe_fd_, rgb.data(), rgb.size());
  const int saved = errno;
  ::sigaction(SIGPIPE, &previous, nullptr);
  if (!ok) {
    error = std::string("ffmpeg stopped reading frames: ") + std::strerror(saved);
    return false;
  }
  ++frames_;
  return true;
}

bool VideoWriter::finish(std::string& error) {
  if (pid_ < 0) {
    error = "video is not open";
    return false;
  }
  ::close(pipe_fd_);
  pipe_fd_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    error = settings_.ffmpeg + " failed (" +
            (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                               : "killed by signal " + std::to_string(WTERMSIG(status))) +
            ") writing " + path_;
    std::remove(temp_path_.c_str());
    return false;
  }
  // Like every other output file: ffmpeg's data and then the rename reach the disk before
  // the video counts as written (a failure before the rename removes the temporary file).
  try {
    commit_file_atomic(temp_path_, path_);
  } catch (const std::runtime_error& e) {
    error = e.what();
    return false;
  }
  return true;
}

void VideoWriter::abandon() {
  if (pipe_fd_ >= 0) ::close(pipe_fd_);
  pipe_fd_ = -1;
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    std::remove(temp_path_.c_str());
  }
  pid_ = -1;
}

VideoWriter::~VideoWriter() { abandon(); }

}  // namespace fleetbed::renders
