#include "demo_views.hpp"

#include "image/error_map.hpp"
#include "image/flip.hpp"
#include "reference/reference_renderer.hpp"

#include <chrono>
#include <cstring>
#include <stdexcept>

namespace motorka::app {

SplitLayout splitLayout(uint32_t width, size_t parts) {
  if (parts < 2 || width < parts * (kSplitDivider + 1)) throw std::invalid_argument("the window is too narrow to split");
  SplitLayout layout;
  const uint32_t n = uint32_t(parts);
  layout.partWidth = (width - (n - 1) * kSplitDivider) / n;
  for (uint32_t i = 0; i < n; ++i) layout.x.push_back(i * (layout.partWidth + kSplitDivider));
  return layout;
}

void ErrorMapJob::start(Scene scene, Image8 frame) {
  if (running()) return;
  rows_ = std::make_shared<std::atomic<uint32_t>>(0);
  height_ = std::max(frame.height, 1u);
  auto rows = rows_;
  auto posed = std::make_shared<Scene>(std::move(scene));
  future_ = std::async(std::launch::async, [posed, rows, frame = std::move(frame)]() {
    const Image8 truth = reference::toImage(reference::render(*posed, frame.width, frame.height, rows.get()));
    const FlipResult error = flip(truth, frame);
    return ErrorMapResult{errorMap(error, frame.width, frame.height), error.mean};
  });
}

double ErrorMapJob::progress() const { return rows_ ? double(rows_->load(std::memory_order_relaxed)) / double(height_) : 0.0; }

std::optional<ErrorMapResult> ErrorMapJob::poll() {
  if (!running() || future_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return std::nullopt;
  return future_.get();  // rethrows what the job threw
}

ErrorMapJob::~ErrorMapJob() {
  if (future_.valid()) future_.wait();
}

}  // namespace motorka::app
