#pragma once
// The demo's overlay (Dear ImGui): frame times as rolling graphs with p50 and p95, the frame's
// triangles, draws and shadow views, and controls for everything the keys change and more
// (shading, split view, tessellation N or a target error, shadows, the lamp's shadow, the glass,
// depth mode, pause and time, vsync, the error map). H toggles it, --hud starts with it. The split
// view's labels and the error map's progress are drawn by it too, also with the panel hidden.
#include "demo_state.hpp"
#include "render/overlay.hpp"
#include "render/renderer.hpp"

#include <deque>
#include <memory>
#include <string>
#include <vector>

struct GLFWwindow;

namespace motorka::gpu {
class Context;
}

namespace motorka::app {

struct SplitLabel {
  int x = 0;  // the part's left edge, pixels
  std::string text;
};

struct HudFrame {
  render::FrameStats stats;
  double frameMs = 0.0;           // wall time between presented frames
  bool luxo = false;              // the lamp's shadow and the glass apply
  std::vector<SplitLabel> labels;  // one per part in a split view
  std::string errorStatus;        // the error map: its mean FLIP, or empty
  double errorProgress = -1.0;    // >= 0: the error map is being computed, this far
  double timeSpan = 60.0;         // the time slider's end: the scene's animation span (kDefaultTimeSpan if none)
  std::vector<std::string> budget;  // the error budget: its predicted and measured FLIP, then each object's choice
};

// The time slider's end for a scene whose animation never repeats or ends.
constexpr double kDefaultTimeSpan = 60.0;

class DemoHud {
 public:
  DemoHud(GLFWwindow* window, gpu::Context& ctx);  // after the demo's own GLFW callbacks are set
  ~DemoHud();
  DemoHud(const DemoHud&) = delete;
  DemoHud& operator=(const DemoHud&) = delete;

  render::Overlay& overlay() { return *overlay_; }
  // This frame's overlay; `time` is the scene time, which the slider scrubs.
  void build(DemoState& state, const HudFrame& frame, double& time);
  bool wantsMouse() const;  // a click on the panel is not an orbit drag
  // Where the overlay drew in its last frame: "x,y,w,h" per window, ';'-separated (for tests).
  std::string rectangles() const { return rectangles_; }

 private:
  void remember();  // the current ImGui window's rectangle into rectangles_
  void drawLabels(const HudFrame& frame);       // the split view's part names and times
  void drawErrorStatus(const HudFrame& frame);  // the error map's progress or result
  void drawPanel(DemoState& state, const HudFrame& frame, double& time);

  std::unique_ptr<render::Overlay> overlay_;
  std::deque<float> gpuMs_, frameMs_;
  std::string rectangles_;
};

}  // namespace motorka::app
