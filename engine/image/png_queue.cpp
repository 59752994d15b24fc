#include "image/png_queue.hpp"

#include "image/output_file.hpp"
#include "image/png_encode.hpp"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <system_error>

#if defined(__linux__)
#include <pthread.h>
#include <sched.h>
#endif

namespace motorka {
namespace {

constexpr std::chrono::milliseconds kCatchUp{25};  // several frames' encoding

void writeBytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  writeOutput(path, [&](std::FILE* file) -> std::string {
    if (std::fwrite(bytes.data(), 1, bytes.size(), file) != bytes.size()) return std::strerror(errno ? errno : EIO);
    return {};
  });
}

}  // namespace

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
    pending_.clear();
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void PngQueue::push(std::string path, Image8 image) {
  if (!worker_.joinable()) return writePng(path, image);
  std::unique_lock lock(mutex_);
  drain(lock, depth_ - 1);
  auto entry = std::make_shared<Entry>();
  entry->path = std::move(path);
  entry->image = std::move(image);
  pending_.push_back(std::move(entry));
  changed_.notify_all();
}

void PngQueue::finish() {
  std::unique_lock lock(mutex_);
  drain(lock, 0);
}

void PngQueue::drain(std::unique_lock<std::mutex>& lock, size_t keep) {
  for (;;) {
    while (!pending_.empty() && pending_.front()->encoded) {  // written in order, outside the lock
      std::shared_ptr<Entry> head = pending_.front();
      pending_.pop_front();
      lock.unlock();
      try {
        if (head->error) std::rethrow_exception(head->error);
        writeBytes(head->path, head->bytes);
      } catch (...) {
        lock.lock();
        pending_.clear();  // the first error ends the queue: nothing after it is written
        throw;
      }
      lock.lock();
    }
    if (pending_.size() <= keep) return;
    // A worker that is behind gets a while to catch up (the renderer then leaves it the cores);
    // one that does not (other work fills the machine) leaves the oldest to this thread, at this
    // thread's priority, whether or not it has begun it (its copy is then dropped).
    std::shared_ptr<Entry> head = pending_.front();
    if (!changed_.wait_for(lock, kCatchUp, [&] { return head->encoded; })) encode(lock, *head);
  }
}

void PngQueue::encode(std::unique_lock<std::mutex>& lock, Entry& entry) {
  lock.unlock();
  std::vector<uint8_t> bytes;
  std::exception_ptr error;
  try {
    bytes = encodePng(entry.image);
  } catch (...) {
    error = std::current_exception();
  }
  lock.lock();
  if (entry.encoded) return;  // the other thread was first
  entry.bytes = std::move(bytes);
  entry.error = error;
  entry.encoded = true;
}

void PngQueue::run() {
#if defined(__linux__)
  // The worker takes only what the renderer leaves idle: on a machine whose cores the renderer
  // fills, encoding at its priority took a quarter of the frame rate (docs/performance.md).
  sched_param idle{};
  pthread_setschedparam(pthread_self(), SCHED_IDLE, &idle);
#endif
  std::unique_lock lock(mutex_);
  for (;;) {
    std::shared_ptr<Entry> entry;
    changed_.wait(lock, [&] {
      for (const auto& e : pending_) {
        if (!e->taken && !e->encoded) return (entry = e), true;
      }
      return stopping_;
    });
    if (!entry) return;  // stopping
    entry->taken = true;
    encode(lock, *entry);
    changed_.notify_all();
  }
}

}  // namespace motorka
