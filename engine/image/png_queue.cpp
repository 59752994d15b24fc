#include "image/png_queue.hpp"

#include <chrono>
#include <system_error>

#if defined(__linux__)
#include <pthread.h>
#include <sched.h>
#endif

namespace motorka {

constexpr std::chrono::milliseconds kCatchUp{25};  // several frames' encoding

PngQueue::PngQueue(size_t depth) : depth_(depth < 1 ? 1 : depth) {
  try {
    worker_ = std::thread([this] { run(); });
  } catch (const std::system_error&) {
    // No thread to be had (its stack does not fit under a low address-space limit): each file is
    // then written as it is pushed.
  }
}

PngQueue::~PngQueue() {
  try {
    finish();
  } catch (...) {
  }
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void PngQueue::push(std::string path, Image8 image) {
  if (!worker_.joinable()) return writePng(path, image);
  std::unique_lock lock(mutex_);
  // A worker that is behind gets a while to catch up (the renderer then leaves it the cores); one
  // that does not (other work fills the machine) leaves the file to this thread and its priority.
  const bool room = changed_.wait_for(lock, kCatchUp, [&] { return pending_.size() < depth_ || error_; });
  if (error_) std::rethrow_exception(error_);
  if (!room) {
    lock.unlock();
    return writePng(path, image);
  }
  pending_.emplace_back(std::move(path), std::move(image));
  changed_.notify_all();
}

void PngQueue::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return (pending_.empty() && !busy_) || error_; });
  if (error_) {
    std::exception_ptr e = error_;
    error_ = nullptr;
    pending_.clear();
    std::rethrow_exception(e);
  }
}

void PngQueue::run() {
#if defined(__linux__)
  // The worker takes only what the renderer leaves idle: on a machine whose cores the renderer
  // fills, encoding at its priority took a quarter of the frame rate (docs/performance.md). When
  // it falls behind (a busy machine), push() writes the file itself.
  sched_param idle{};
  pthread_setschedparam(pthread_self(), SCHED_IDLE, &idle);
#endif
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || !pending_.empty(); });
    if (pending_.empty()) return;  // stopping, nothing left
    auto [path, image] = std::move(pending_.front());
    pending_.pop_front();
    busy_ = true;
    lock.unlock();
    std::exception_ptr failure;
    try {
      writePng(path, image);
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    if (failure && !error_) error_ = failure;
    changed_.notify_all();
  }
}

}  // namespace motorka
