#pragma once
// Encodes and writes PNG frames on worker threads while the next frames are drawn: PNG
// encoding costs several times more than drawing a frame (see bench/README.md).

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace fleetbed::renders::detail {

class PngQueue {
 public:
  /// Starts `workers` threads (at least one); at most 2 x workers frames wait in the queue.
  PngQueue(int width, int height, unsigned workers);
  /// Waits for the queued frames (as finish()).
  ~PngQueue();
  PngQueue(const PngQueue&) = delete;
  PngQueue& operator=(const PngQueue&) = delete;

  /// Queues one frame (RGB, top row first) for `path`; blocks while the queue is full.
  void push(std::string path, std::vector<std::uint8_t> rgb);
  /// Waits until every queued frame is written; returns the first error ("" if none).
  std::string finish();

 private:
  void work();

  int width_, height_;
  size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<std::string, std::vector<std::uint8_t>>> queue_;
  size_t busy_ = 0;
  bool stopping_ = false;
  std::string error_;
  std::vector<std::thread> threads_;
};

}  // namespace fleetbed::renders::detail
