#pragma once
// One run of `motorka demo`: the window, the device, the renderer and the presenter, and the loop's
// parts. step() is one pass of the loop (events, the scene's update, the frame presented); finish()
// writes the screenshot and the summary line.
#include "demo_command.hpp"
#include "demo_budget.hpp"
#include "demo_hud.hpp"
#include "demo_scenario.hpp"
#include "demo_state.hpp"
#include "demo_views.hpp"
#include "scene_source.hpp"

#include "gpu/context.hpp"
#include "render/presenter.hpp"
#include "render/renderer.hpp"

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct GLFWwindow;

namespace motorka::app {

// GLFW, initialized once per run and terminated on the way out.
struct Glfw {
  Glfw();
  ~Glfw();
};

struct Window {
  GLFWwindow* handle;
  Window(uint32_t width, uint32_t height);
  ~Window();
};

class DemoSession {
 public:
  // `state` (the options already applied) and `source` (read once: a bad file is an error here)
  // become the session's.
  DemoSession(const GlobalOptions& global, const DemoOptions& options, const DemoState& state, WatchedScene source);
  // One pass of the loop; false once the demo is to end (the window closed, the frame limit, the
  // scenario done).
  bool step();
  // Waits for the GPU, writes --screenshot and prints the summary; the exit status.
  int finish();

 private:
  bool minimized();
  void updateScene();
  void updateErrorMap();
  // The split view's options (its parts, the camera's aspect set to a part's) and its labels.
  render::RenderOptions splitOptions();
  void buildOverlay();
  void afterPresent();
  void updateTitle(std::chrono::steady_clock::time_point now);

  const GlobalOptions& global_;
  const DemoOptions& options_;
  DemoState state_;
  WatchedScene source_;
  const bool errorMapScenario_;  // the error-map scenario drives the demo's own keys
  const bool budgetScenario_;    // the budget scenario too (demo_input.hpp, budgetScriptStep)
  DemoScenario scenario_;
  const int64_t frameLimit_;  // 0: none; a limit steps time by fixed 1/30 s

  Glfw glfw_;
  Window window_;
  gpu::Context ctx_;
  render::Renderer renderer_;
  int width_ = 0, height_ = 0;  // the framebuffer's
  render::Presenter presenter_;
  // The overlay, the split view and the error map are made when first used: a plain demo has none.
  std::unique_ptr<DemoHud> hud_;
  std::unique_ptr<render::Renderer> headless_;  // the error map's frame
  ErrorMapJob errorJob_;
  DemoBudget budget_;            // the error budget's plans (B), on headless_
  bool budgetMapWanted_ = false;  // E with a budget: the measured frame's map, once measured
  std::optional<ErrorMapResult> shownMap_;
  std::string errorStatus_;
  std::vector<SplitLabel> labels_;
  double errorMapTime_ = 0.0;

  Scene scene_;
  std::optional<CameraOrbit> baseOrbit_;
  int64_t drawn_ = 0, minimizedWaits_ = 0;
  double t_ = 0.0, averageMs_ = 0.0, lastT_ = 0.0;
  std::chrono::steady_clock::time_point last_, lastTitle_;
  std::string swapchain_;  // as last reported (-v): a new present mode or image count is printed
};

}  // namespace motorka::app
