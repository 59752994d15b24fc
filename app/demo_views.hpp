#pragma once
// What the demo shows besides the plain frame: the split view's layout (the same frame in two or
// three shading modes side by side, a divider between them; the renderer draws the parts) and the
// current frame's FLIP error map, whose reference is computed on a thread of its own while the
// demo goes on drawing.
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
