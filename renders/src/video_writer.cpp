#include "fleetbed/renders/video_writer.h"

#include "fleetbed/record/files.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace fleetbed::renders {
namespace {

using Clock = std::chrono::steady_clock;

// How long a SIGTERM'ed encoder has to exit before SIGKILL.
constexpr double kTerminateGraceS = 2.0;
// How much of ffmpeg's output is kept for the error message.
constexpr std::size_t kOutputTail = 4096;
constexpr int kOutputLines = 5;

std::string format_fps(double fps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", fps);
  return buf;
}

int milliseconds_until(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  return static_cast<int>(std::max<long long>(0, std::min<long long>(left.count(), 1000)));
}

Clock::time_point after(double seconds) {
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

// The executable that execvp() would run for `name` (searched on PATH unless it holds a
// '/'); empty with `error` set to an errno value when there is none.
std::string find_program(const std::string& name, int& error) {
  auto executable = [](const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
           ::access(path.c_str(), X_OK) == 0;
  };
  error = ENOENT;
  if (name.empty()) return "";
  if (name.find('/') != std::string::npos) {
    if (executable(name)) return name;
    error = ::access(name.c_str(), F_OK) == 0 ? EACCES : ENOENT;
    return "";
  }
  const char* path = std::getenv("PATH");
  const std::string dirs = path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
    const std::string candidate = dir + "/" + name;
    if (executable(candidate)) return candidate;
    start = end + 1;
  }
  return "";
}

// Forks and execs `program` with stdin from `stdin_fd` and stdout and stderr into
// `output_fd`; the child gets SIGKILL when this thread dies. Returns 0 and sets `pid`, or
// an errno value (of fork, or of execve, reported back through a close-on-exec pipe).
int spawn(const std::string& program, const std::vector<std::string>& args, int stdin_fd,
          int output_fd, pid_t& pid) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0) return errno;
  const pid_t parent = ::getpid();
  pid = ::fork();
  if (pid < 0) {
    const int error = errno;
    ::close(report[0]);
    ::close(report[1]);
    return error;
  }
  if (pid == 0) {
    // In the child only async-signal-safe calls until execve.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the parent died before prctl took effect
    ::signal(SIGPIPE, SIG_DFL);
    int error = 0;
    if (::dup2(stdin_fd, STDIN_FILENO) < 0 || ::dup2(output_fd, STDOUT_FILENO) < 0 ||
        ::dup2(output_fd, STDERR_FILENO) < 0)
      error = errno;
    if (error == 0) {
      ::execve(program.c_str(), argv.data(), environ);
      error = errno;
    }
    ssize_t ignored = ::write(report[1], &error, sizeof error);
    (void)ignored;
    ::_exit(127);
  }
  ::close(report[1]);
  int error = 0;
  ssize_t n = 0;
  while ((n = ::read(report[0], &error, sizeof error)) < 0 && errno == EINTR) {
  }
  ::close(report[0]);
  if (n == static_cast<ssize_t>(sizeof error)) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    pid = -1;
    return error;
  }
  return 0;
}

// "exit status N" or "killed by signal N (NAME)".
std::string describe_status(int status) {
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    const char* name = ::strsignal(WTERMSIG(status));
    return "killed by signal " + std::to_string(WTERMSIG(status)) +
           (name ? std::string(" (") + name + ")" : "");
  }
  return "status " + std::to_string(status);
}

// The last `lines` non-empty lines of `text`, joined by " | ".
std::string last_lines(const std::string& text, int lines) {
  std::vector<std::string> kept;
  std::size_t end = text.size();
  while (end > 0 && static_cast<int>(kept.size()) < lines) {
    const std::size_t newline = text.rfind('\n', end - 1);
    const std::size_t begin = newline == std::string::npos ? 0 : newline + 1;
    std::string line = text.substr(begin, end - begin);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) kept.insert(kept.begin(), line);
    if (newline == std::string::npos) break;
    end = newline;
  }
  std::string out;
  for (const std::string& line : kept) out += (out.empty() ? "" : " | ") + line;
  return out;
}

}  // namespace

std::vector<std::string> VideoWriter::ffmpeg_arguments(const VideoSettings& s,
                                                       const std::string& output) {
  const std::string size = std::to_string(s.width) + "x" + std::to_string(s.height);
  return {s.ffmpeg,
          "-hide_banner",
          "-loglevel",
          "error",
          "-y",
          "-f",
          "rawvideo",
          "-pix_fmt",
          "rgb24",
          "-s",
          size,
          "-r",
          format_fps(s.fps),
          "-i",
          "-",
          "-an",
          "-c:v",
          "libx264",
          "-preset",
          s.preset,
          "-crf",
          std::to_string(s.crf),
          "-pix_fmt",
          "yuv420p",
          "-f",
          "mp4",
          output};
}

VideoOpenStatus VideoWriter::open(const std::string& path, const VideoSettings& settings,
                                  std::string& error) {
  abandon();
  if (settings.width <= 0 || settings.height <= 0 || settings.width % 2 != 0 ||
      settings.height % 2 != 0) {
    error = "video size must be positive and even, got " + std::to_string(settings.width) + "x" +
            std::to_string(settings.height);
    return VideoOpenStatus::failed;
  }
  if (!(settings.fps > 0.0)) {
    error = "video frame rate must be positive";
    return VideoOpenStatus::failed;
  }
  if (!(settings.stall_timeout_s > 0.0) || !(settings.exit_timeout_s > 0.0)) {
    error = "video encoder timeouts must be positive";
    return VideoOpenStatus::failed;
  }
  settings_ = settings;
  path_ = path;
  temp_path_ = temporary_path(path);
  frames_ = 0;
  output_.clear();

  int found = 0;
  const std::string program = find_program(settings.ffmpeg, found);
  if (program.empty()) {
    error = "'" + settings.ffmpeg + "' was not found on PATH (" + std::strerror(found) + ")";
    return VideoOpenStatus::ffmpeg_missing;
  }
  int frames[2], output[2];
  if (::pipe2(frames, O_CLOEXEC) != 0) {
    error = std::string("cannot create a pipe for ffmpeg: ") + std::strerror(errno);
    return VideoOpenStatus::failed;
  }
  if (::pipe2(output, O_CLOEXEC) != 0) {
    error = std::string("cannot create a pipe for ffmpeg: ") + std::strerror(errno);
    ::close(frames[0]);
    ::close(frames[1]);
    return VideoOpenStatus::failed;
  }
  // ffmpeg reads frames[0] as its stdin and writes into output[1]; our ends stay
  // close-on-exec and non-blocking, so that no read or write of ours can hang.
  const int rc = spawn(program, ffmpeg_arguments(settings, temp_path_), frames[0], output[1], pid_);
  ::close(frames[0]);
  ::close(output[1]);
  if (rc != 0) {
    ::close(frames[1]);
    ::close(output[0]);
    pid_ = -1;
    if (rc == ENOENT || rc == EACCES || rc == ENOTDIR) {
      error = "'" + settings.ffmpeg + "' was not found on PATH (" + std::strerror(rc) + ")";
      return VideoOpenStatus::ffmpeg_missing;
    }
    error = "cannot start " + settings.ffmpeg + ": " + std::strerror(rc);
    return VideoOpenStatus::failed;
  }
  pipe_fd_ = frames[1];
  output_fd_ = output[0];
  ::fcntl(pipe_fd_, F_SETFL, ::fcntl(pipe_fd_, F_GETFL) | O_NONBLOCK);
  ::fcntl(output_fd_, F_SETFL, ::fcntl(output_fd_, F_GETFL) | O_NONBLOCK);
  return VideoOpenStatus::ok;
}

void VideoWriter::read_output() {
  if (output_fd_ < 0) return;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(output_fd_, buf, sizeof buf);
    if (n > 0) {
      output_.append(buf, static_cast<std::size_t>(n));
      if (output_.size() > 2 * kOutputTail) output_.erase(0, output_.size() - kOutputTail);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n == 0) {  // ffmpeg closed its end (it exited)
      ::close(output_fd_);
      output_fd_ = -1;
    }
    return;  // EAGAIN: nothing more for now
  }
}

void VideoWriter::wait_for_output(int milliseconds) {
  if (output_fd_ < 0) {
    ::usleep(static_cast<useconds_t>(1000 * milliseconds));
    return;
  }
  pollfd fd = {output_fd_, POLLIN, 0};
  if (::poll(&fd, 1, milliseconds) > 0) read_output();
}

bool VideoWriter::write_frame(const std::vector<std::uint8_t>& rgb, std::string& error) {
  if (pipe_fd_ < 0) {
    error = "video is not open";
    return false;
  }
  const size_t expected =
      static_cast<size_t>(settings_.width) * static_cast<size_t>(settings_.height) * 3;
  if (rgb.size() != expected) {
    error =
        "frame of " + std::to_string(rgb.size()) + " bytes, expected " + std::to_string(expected);
    return false;
  }
  // A dead ffmpeg must give EPIPE here, not kill this process with SIGPIPE.
  struct sigaction ignore {
  }, previous{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);
  const std::uint8_t* data = rgb.data();
  size_t left = rgb.size();
  std::string problem;
  auto deadline = after(settings_.stall_timeout_s);
  while (left > 0 && problem.empty()) {
    pollfd fds[2] = {{pipe_fd_, POLLOUT, 0}, {output_fd_, POLLIN, 0}};
    const int ready = ::poll(fds, output_fd_ >= 0 ? 2 : 1, milliseconds_until(deadline));
    if (ready < 0 && errno != EINTR) problem = std::string("poll failed: ") + std::strerror(errno);
    if (ready > 0 && (fds[1].revents & (POLLIN | POLLHUP))) read_output();
    if (ready > 0 && (fds[0].revents & (POLLOUT | POLLERR | POLLHUP))) {
      const ssize_t n = ::write(pipe_fd_, data, left);
      if (n > 0) {
        data += n;
        left -= static_cast<size_t>(n);
        deadline = after(settings_.stall_timeout_s);
      } else if (n < 0 && errno != EAGAIN && errno != EINTR) {
        problem = std::string("ffmpeg stopped reading frames (") + std::strerror(errno) + ")";
      }
    }
    if (problem.empty() && left > 0 && Clock::now() >= deadline)
      problem = "ffmpeg accepted no frame data for " + format_fps(settings_.stall_timeout_s) +
                " s (stalled)";
  }
  ::sigaction(SIGPIPE, &previous, nullptr);
  if (!problem.empty()) {
    const int status = end_encoder(kTerminateGraceS);
    error = failure(problem + " at frame " + std::to_string(frames_), status);
    std::remove(temp_path_.c_str());
    return false;
  }
  ++frames_;
  return true;
}

int VideoWriter::end_encoder(double grace_s) {
  if (pipe_fd_ >= 0) ::close(pipe_fd_);
  pipe_fd_ = -1;
  int status = 0;
  if (pid_ > 0) {
    // SIGTERM, a grace period (draining its output so that it is not stuck writing it),
    // then SIGKILL, which cannot be refused.
    ::kill(pid_, SIGTERM);
    const auto deadline = after(grace_s);
    pid_t done = 0;
    while ((done = ::waitpid(pid_, &status, WNOHANG)) == 0 && Clock::now() < deadline)
      wait_for_output(20);
    if (done == 0) {
      ::kill(pid_, SIGKILL);
      while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
    }
    read_output();
  }
  pid_ = -1;
  if (output_fd_ >= 0) ::close(output_fd_);
  output_fd_ = -1;
  return status;
}

std::string VideoWriter::failure(const std::string& what, int status) const {
  std::string message = settings_.ffmpeg + " failed writing " + path_ + ": " + what +
                        "; ffmpeg's " + describe_status(status);
  const std::string tail = last_lines(output_, kOutputLines);
  return tail.empty() ? message + " (it wrote nothing)" : message + "; its last output: " + tail;
}

bool VideoWriter::finish(std::string& error) {
  if (pid_ < 0) {
    error = "video is not open";
    return false;
  }
  ::close(pipe_fd_);
  pipe_fd_ = -1;
  // Wait for the exit while reading ffmpeg's output (it could block writing it otherwise).
  int status = 0;
  pid_t done = 0;
  const auto deadline = after(settings_.exit_timeout_s);
  for (;;) {
    done = ::waitpid(pid_, &status, WNOHANG);
    if (done < 0 && errno == EINTR) continue;
    if (done != 0 || Clock::now() >= deadline) break;
    wait_for_output(std::min(50, milliseconds_until(deadline)));
  }
  if (done < 0) {
    error = settings_.ffmpeg + ": cannot wait for it: " + std::strerror(errno);
    pid_ = -1;
    end_encoder(0.0);
    std::remove(temp_path_.c_str());
    return false;
  }
  if (done == 0) {
    status = end_encoder(kTerminateGraceS);
    error = failure("it did not exit within " + format_fps(settings_.exit_timeout_s) +
                        " s of the last frame (ended)",
                    status);
    std::remove(temp_path_.c_str());
    return false;
  }
  pid_ = -1;
  read_output();
  if (output_fd_ >= 0) ::close(output_fd_);
  output_fd_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    error = failure("the encoder failed", status);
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
  const bool running = pid_ > 0;
  end_encoder(kTerminateGraceS);
  if (running) std::remove(temp_path_.c_str());
}

VideoWriter::~VideoWriter() { abandon(); }

}  // namespace fleetbed::renders
