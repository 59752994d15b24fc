#pragma once
// PNG files written on a worker thread, so that encoding frame k overlaps rendering frame k + 1.
// The worker runs at idle priority; at most `depth` images wait, and push() waits for room a
// while, then writes the file itself: memory stays bounded and a busy machine cannot starve it.
#include "image/image.hpp"

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

namespace motorka {

class PngQueue {
 public:
  explicit PngQueue(size_t depth = 2);
  ~PngQueue();  // finishes the queue (errors are dropped: call finish() to see them)
  PngQueue(const PngQueue&) = delete;
  PngQueue& operator=(const PngQueue&) = delete;

  void push(std::string path, Image8 image);
  // Waits for every queued file; throws the first error a write raised.
  void finish();

 private:
  void run();

  size_t depth_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<std::string, Image8>> pending_;
  bool stopping_ = false, busy_ = false;
  std::exception_ptr error_;
  std::thread worker_;
};

}  // namespace motorka
