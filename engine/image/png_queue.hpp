#pragma once
// PNG files encoded on a worker thread, so that encoding frame k overlaps rendering frame k + 1.
// The worker runs at idle priority (it takes only what the renderer leaves of the cores) and only
// encodes; files are written by the pushing thread, in the order pushed (a sequence to standard
// output stays one stream). At most `depth` images wait: beyond that push() gives the worker a
// while, then encodes the oldest itself, so memory stays bounded and a machine busy with other
// work cannot stall a sequence behind an idle-priority thread.
#include "image/image.hpp"

#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace motorka {

class PngQueue {
 public:
  explicit PngQueue(size_t depth = 2);
  ~PngQueue();  // finishes the queue (errors are dropped: call finish() to see them)
  PngQueue(const PngQueue&) = delete;
  PngQueue& operator=(const PngQueue&) = delete;

  // push() and finish() belong to one thread (the one that renders): it writes the files.
  void push(std::string path, Image8 image);
  // Writes every queued file; throws the first error an encoding or a write raised.
  void finish();

 private:
  struct Entry {
    std::string path;
    Image8 image;
    bool taken = false;    // the worker is encoding it
    bool encoded = false;  // bytes (or error) are here
    std::vector<uint8_t> bytes;
    std::exception_ptr error;
  };
  void run();
  // Encodes the entry with `lock` released; the result is kept unless the other thread was first.
  static void encode(std::unique_lock<std::mutex>& lock, Entry& entry);
  // Writes the encoded entries at the head, in order; with `room`, until fewer than depth_ wait
  // (encoding the oldest here when the worker has not done it within kCatchUp).
  void drain(std::unique_lock<std::mutex>& lock, size_t keep);

  size_t depth_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::shared_ptr<Entry>> pending_;  // shared: the worker may still hold one written here
  bool stopping_ = false;
  std::thread worker_;
};

}  // namespace motorka
