#include "png_queue.h"

#include "fleetbed/renders/image_io.h"

#include <algorithm>
#include <exception>

namespace fleetbed::renders::detail {

PngQueue::PngQueue(int width, int height, unsigned workers)
    : width_(width), height_(height), capacity_(2 * std::max(1u, workers)) {
  for (unsigned i = 0; i < std::max(1u, workers); ++i) threads_.emplace_back([this] { work(); });
}

PngQueue::~PngQueue() {
  finish();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void PngQueue::push(std::string path, std::vector<std::uint8_t> rgb) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return queue_.size() < capacity_; });
  queue_.emplace_back(std::move(path), std::move(rgb));
  changed_.notify_all();
}

std::string PngQueue::finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return queue_.empty() && busy_ == 0; });
  return error_;
}

void PngQueue::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping, nothing left
    auto job = std::move(queue_.front());
    queue_.pop_front();
    ++busy_;
    changed_.notify_all();
    lock.unlock();
    std::string error;
    try {
      write_png(job.first, width_, height_, job.second);
    } catch (const std::exception& e) {
      error = e.what();
    }
    lock.lock();
    --busy_;
    if (!error.empty() && error_.empty()) error_ = error;
    changed_.notify_all();
  }
}

}  // namespace fleetbed::renders::detail
