#pragma once
// Scripted demo sessions that tests run under Xvfb (`motorka demo --scenario NAME`):
//   minimize      draw, iconify the window for 2 s (the demo must wait, not spin), restore, draw
//   resize-storm  50 window resizes in 2 seconds while drawing
//   soak          10,000 frames, a resize every 500; resident memory and live Vulkan objects
//                 printed every 500 frames
// Each prints what it measured, one "scenario:" line per fact, and ends the demo itself.
#include <GLFW/glfw3.h>
#include <chrono>
#include <cstdint>
#include <string>

namespace motorka::app {

class DemoScenario {
 public:
  explicit DemoScenario(std::string name);  // throws std::invalid_argument for an unknown name
  bool active() const { return !name_.empty(); }

  // Before frame `drawn` is drawn; false: the scenario is over, end the demo.
  bool beforeFrame(GLFWwindow* window, int64_t drawn, uint32_t recreations);
  // While the window is minimized (the demo is waiting for events).
  void whileMinimized(GLFWwindow* window);

 private:
  std::string name_;
  using Clock = std::chrono::steady_clock;
  // minimize
  int64_t iconifiedAt_ = -1, restoredAt_ = -1;
  Clock::time_point minimizedSince_{};
  double cpuAtMinimize_ = 0.0;
  bool minimizing_ = false, measuring_ = false, restoreRequested_ = false;
  // resize storm
  int resizes_ = 0;
  Clock::time_point stormStart_{}, lastResize_{};
};

}  // namespace motorka::app
