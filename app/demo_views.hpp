#pragma once
// What the demo shows besides the plain frame: the split view (the same frame in two or three
// shading modes side by side, a divider between them) and the current frame's FLIP error map,
// whose ray-cast reference is computed on a thread of its own while the demo goes on drawing.
#include "image/image.hpp"
#include "scene/scene.hpp"

#include <atomic>
#include <future>
#include <memory>
#include <vector>

namespace motorka::app {

constexpr uint32_t kSplitDivider = 2;  // pixels between two parts

// Parts of equal width from the left, kSplitDivider apart; what is left over at the right edge
// (less than one pixel per part) is divider too.
struct SplitLayout {
  uint32_t partWidth = 0;
  std::vector<uint32_t> x;  // each part's left edge
};
SplitLayout splitLayout(uint32_t width, size_t parts);
// The parts (each partWidth x height) placed on a divider-coloured picture of width x height.
Image8 composeSplit(const std::vector<Image8>& parts, const SplitLayout& layout, uint32_t width, uint32_t height);

struct ErrorMapResult {
  Image8 map;
  double mean = 0.0;
};

class ErrorMapJob {
 public:
  // Ray-casts `scene` (posed as `frame` was drawn) and compares: on another thread.
  void start(Scene scene, Image8 frame);
  bool running() const { return future_.valid(); }
  double progress() const;  // 0..1 while running
  // The result once the job has finished (then the job is idle again); nothing before.
  std::optional<ErrorMapResult> poll();
  ~ErrorMapJob();

 private:
  std::future<ErrorMapResult> future_;
  std::shared_ptr<std::atomic<uint32_t>> rows_;
  uint32_t height_ = 1;
};

}  // namespace motorka::app
