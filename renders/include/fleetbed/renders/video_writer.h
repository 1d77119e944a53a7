#pragma once
/// \file video_writer.h
/// MP4 video (H.264, yuv420p) by piping raw RGB frames into an ffmpeg process started
/// with an argument vector (posix_spawnp, no shell). The file appears under its final
/// name only when ffmpeg finished successfully.

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace fleetbed::renders {

/// Settings of a video file.
struct VideoSettings {
  int width = 1280;                ///< px; even (yuv420p needs even sizes)
  int height = 720;                ///< px; even
  double fps = 30.0;               ///< frames per second of video
  std::string ffmpeg = "ffmpeg";   ///< program, looked up on PATH
  std::string preset = "veryfast"; ///< libx264 speed/size trade-off
  int crf = 23;                    ///< libx264 quality (lower: better, larger)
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
  /// (and fills `error`) if ffmpeg stopped reading.
  bool write_frame(const std::vector<std::uint8_t>& rgb, std::string& error);

  /// Closes the pipe, waits for ffmpeg and moves the file into place durably
  /// (commit_file_atomic: the video's data, the rename and the folder are synced). Returns
  /// false (and fills `error`, with ffmpeg's exit status) on failure; a failure before the
  /// rename leaves no new file at `path` and no temporary file.
  bool finish(std::string& error);

  /// The ffmpeg argument vector used for `output` (for tests and messages).
  static std::vector<std::string> ffmpeg_arguments(const VideoSettings& settings, const std::string& output);

  int frames_written() const { return frames_; }

 private:
  void abandon();

  VideoSettings settings_;
  std::string path_;
  std::string temp_path_;
  pid_t pid_ = -1;
  int pipe_fd_ = -1;
  int frames_ = 0;
};

}  // namespace fleetbed::renders
