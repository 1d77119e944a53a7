#pragma once
/// \file video_writer.h
/// MP4 video (H.264, yuv420p) by piping raw RGB frames into an ffmpeg process started
/// with an argument vector (fork and execve of the program found on PATH, no shell). The
/// file appears under its final name only when ffmpeg finished successfully.
///
/// An encoder is never waited for without bound: one that accepts no frame data for
/// `stall_timeout_s`, or does not exit `exit_timeout_s` after the last frame, is ended
/// (SIGTERM, then SIGKILL) and reaped, and the error carries its exit status and the last
/// lines it wrote. ffmpeg's stdout and stderr go to a pipe of the writer, never to this
/// process's stdout; ffmpeg gets SIGKILL if the thread that opened the video dies
/// (PR_SET_PDEATHSIG), so a killed fleetbed leaves no encoder behind.

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace fleetbed::renders {

/// Settings of a video file.
struct VideoSettings {
  int width = 1280;                 ///< px; even (yuv420p needs even sizes)
  int height = 720;                 ///< px; even
  double fps = 30.0;                ///< frames per second of video
  std::string ffmpeg = "ffmpeg";    ///< program, looked up on PATH
  std::string preset = "veryfast";  ///< libx264 speed/size trade-off
  int crf = 23;                     ///< libx264 quality (lower: better, larger)
  double stall_timeout_s = 20.0;    ///< s without ffmpeg accepting a byte of a frame: a stall
  double exit_timeout_s = 60.0;     ///< s for ffmpeg to exit once the frames are all sent
};

/// How opening a video went.
enum class VideoOpenStatus {
  ok,
  ffmpeg_missing,  ///< the program was not found on PATH (or is not executable)
  failed,          ///< anything else (bad size, pipe or spawn failure)
};

/// One video being written. Not copyable; the destructor abandons an unfinished video
/// (kills ffmpeg, removes the temporary file).
class VideoWriter {
 public:
  VideoWriter() = default;
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Starts ffmpeg writing to a temporary name beside `path`. On failure returns the
  /// status and fills `error`.
  VideoOpenStatus open(const std::string& path, const VideoSettings& settings, std::string& error);

  /// Sends one frame: width * height * 3 bytes of RGB, top row first. Returns false
  /// (and fills `error`) if ffmpeg exited or stopped reading for `stall_timeout_s`; ffmpeg
  /// is then ended and reaped, the temporary file removed, and the video is closed.
  bool write_frame(const std::vector<std::uint8_t>& rgb, std::string& error);

  /// Closes the pipe, waits at most `exit_timeout_s` for ffmpeg and moves the file into
  /// place durably (commit_file_atomic: the video's data, the rename and the folder are
  /// synced). Returns false (and fills `error`, with ffmpeg's exit status or signal and its
  /// last output lines) on failure; a failure before the rename leaves no new file at
  /// `path` and no temporary file.
  bool finish(std::string& error);

  /// The ffmpeg argument vector used for `output` (for tests and messages).
  static std::vector<std::string> ffmpeg_arguments(const VideoSettings& settings,
                                                   const std::string& output);

  int frames_written() const { return frames_; }

  /// The encoder's process id while a video is open, else -1 (for tests).
  pid_t encoder_pid() const { return pid_; }

 private:
  void abandon();
  void read_output();
  void wait_for_output(int milliseconds);
  int end_encoder(double grace_s);
  std::string failure(const std::string& what, int status) const;

  VideoSettings settings_;
  std::string path_;
  std::string temp_path_;
  pid_t pid_ = -1;
  int pipe_fd_ = -1;    ///< frames to ffmpeg's stdin (non-blocking)
  int output_fd_ = -1;  ///< ffmpeg's stdout and stderr (non-blocking)
  std::string output_;  ///< the end of what ffmpeg wrote
  int frames_ = 0;
};

}  // namespace fleetbed::renders
