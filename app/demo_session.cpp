#include "demo_session.hpp"

#include "context_options.hpp"
#include "demo_input.hpp"
#include "gpu/glfw_surface.hpp"
#include "image/image.hpp"
#include "scene/adaptive_tessellation.hpp"

#include <GLFW/glfw3.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <stdexcept>

namespace motorka::app {
namespace {

constexpr double kScriptStep = 1.0 / 30.0;  // --frames and --script advance time by fixed steps

std::string glfwError() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown GLFW error";
}

const char* shadingName(ShadingMode m) {
  return m == ShadingMode::Gouraud ? "Gouraud" : m == ShadingMode::Npr ? "NPR" : m == ShadingMode::Pbr ? "PBR" : "Phong";
}
const char* shadowName(ShadowTechnique t) {
  return t == ShadowTechnique::None ? "no shadows" : t == ShadowTechnique::Planar ? "planar shadows" : "shadow maps";
}

// What the demo's keys and options ask of the scene it rebuilds.
SceneChoices choices(const DemoState& s) {
  return {s.tessellationChosen ? std::optional(s.tessellation) : std::nullopt, s.tessellation, s.shadows, s.lampShadow, s.glass,
          s.targetError};
}

// The scene at time t seen through the user's orbit changes.
void pose(Scene& scene, const std::optional<CameraOrbit>& base, const DemoState& s, bool file, double t) {
  if (base) {
    CameraOrbit orbit = *base;
    orbit.phase += float(s.yaw);
    orbit.radius *= float(s.zoom);
    orbit.height = base->height * float(s.zoom) + orbit.radius * std::sin(float(s.pitch));
    scene.orbit = orbit;
  }
  scene.animate(0.0, t);
  if (!file || s.shadingChosen) scene.setShading(s.shading);
  scene.camera.depth = s.reversedDepth ? DepthMode::Reversed : DepthMode::Standard;
}

std::string timestampedName() {
  std::time_t now = std::time(nullptr);
  char name[64];
  std::strftime(name, sizeof name, "motorka_%Y%m%d_%H%M%S.png", std::localtime(&now));
  return name;
}

gpu::Context windowedContext(const GlobalOptions& global, GLFWwindow* window) {
  gpu::ContextOptions options = contextOptions(global);
  options.surface = gpu::glfwSurfaceSource(window);
  return gpu::Context(options);
}

int framebufferSide(GLFWwindow* window, bool width) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window, &w, &h);
  return width ? w : h;
}

}  // namespace

Glfw::Glfw() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!x11 || !*x11) && (!wayland || !*wayland)) {
    throw std::runtime_error("no display (DISPLAY and WAYLAND_DISPLAY are unset); 'motorka render' draws frames headless");
  }
  if (!glfwInit()) throw std::runtime_error("cannot open a window (" + glfwError() + "); 'motorka render' draws frames headless");
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    throw std::runtime_error("GLFW finds no Vulkan loader for windows; 'motorka render' draws frames headless");
  }
}

Glfw::~Glfw() { glfwTerminate(); }

Window::Window(uint32_t width, uint32_t height) {
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  handle = glfwCreateWindow(int(width), int(height), "motorka", nullptr, nullptr);
  if (!handle) throw std::runtime_error("cannot create a window (" + glfwError() + ")");
}

Window::~Window() { glfwDestroyWindow(handle); }

DemoSession::DemoSession(const GlobalOptions& global, const DemoOptions& options, const DemoState& state, WatchedScene source)
    : global_(global),
      options_(options),
      state_(state),
      source_(std::move(source)),
      errorMapScenario_(options.scenario == "error-map"),
      budgetScenario_(options.scenario == "budget"),
      scenario_(errorMapScenario_ || budgetScenario_ ? std::string() : options.scenario),
      frameLimit_(options.frames > 0 ? options.frames : options.script ? 32 : budgetScenario_ ? kBudgetScenarioFrames : 0),
      window_(parseSize(options.size).width, parseSize(options.size).height),
      ctx_(windowedContext(global, window_.handle)),
      renderer_(ctx_, pipelineCachePath(ctx_)),
      width_(framebufferSide(window_.handle, true)),
      height_(framebufferSide(window_.handle, false)),
      presenter_(ctx_, renderer_, uint32_t(std::max(width_, 1)), uint32_t(std::max(height_, 1)), options.vsync == "on") {
  attachInput(window_.handle, state_);
  last_ = lastTitle_ = std::chrono::steady_clock::now();
}

bool DemoSession::step() {
  if (glfwWindowShouldClose(window_.handle)) return false;
  if (options_.script) scriptStep(window_.handle, state_, drawn_);
  if (budgetScenario_) budgetScriptStep(state_, drawn_);
  if (scenario_.active() && !scenario_.beforeFrame(window_.handle, drawn_, presenter_.recreations())) return false;
  glfwPollEvents();
  glfwGetFramebufferSize(window_.handle, &width_, &height_);
  if (minimized()) return true;
  updateScene();
  presenter_.setVsync(state_.vsync);
  if (errorMapScenario_ && drawn_ == 1 && !errorJob_.running() && !shownMap_) state_.errorMapWanted = true;
  const bool lastFrame = (frameLimit_ > 0 && drawn_ + 1 >= frameLimit_) || (errorMapScenario_ && shownMap_);
  const bool capture = state_.screenshot || (lastFrame && !options_.screenshot.empty());
  const bool split = state_.split.size() >= 2 && uint32_t(width_) >= state_.split.size() * (kSplitDivider + 1);
  if (!headless_ && state_.errorMapWanted) headless_ = std::make_unique<render::Renderer>(ctx_);
  updateErrorMap();
  if (shownMap_ && (shownMap_->map.width != uint32_t(width_) || shownMap_->map.height != uint32_t(height_))) shownMap_.reset();
  labels_.clear();
  render::RenderOptions renderOptions;
  renderOptions.measureGpuTime = state_.hud;
  if (split && !shownMap_) renderOptions = splitOptions();
  buildOverlay();
  const bool painted = state_.budgetView && budget_.active() && !shownMap_;
  if (painted) budget_.paint(scene_);
  const bool presented = shownMap_ ? presenter_.drawImage(shownMap_->map, capture)
                                   : presenter_.drawFrame(scene_, uint32_t(width_), uint32_t(height_), renderOptions, capture);
  if (painted) budget_.restore();
  if (!presented) return true;
  if (global_.verbose && presenter_.describe() != swapchain_) {
    swapchain_ = presenter_.describe();
    std::fprintf(stderr, "motorka: swapchain %s (vsync %s)\n", swapchain_.c_str(), presenter_.vsync() ? "on" : "off");
  }
  afterPresent();
  return !lastFrame;
}

bool DemoSession::minimized() {
  if (width_ != 0 && height_ != 0 && !glfwGetWindowAttrib(window_.handle, GLFW_ICONIFIED)) return false;
  // Wait for events without spinning (a script restores the window itself).
  ++minimizedWaits_;
  if (options_.script && minimizedWaits_ % 3 == 0) glfwRestoreWindow(window_.handle);
  scenario_.whileMinimized(window_.handle);
  glfwWaitEventsTimeout(0.1);
  return true;
}

void DemoSession::updateScene() {
  if (state_.rebuild) {
    scene_ = source_.build(choices(state_));
    baseOrbit_ = scene_.orbit;
    renderer_.releaseUnused();
    budget_.reset();  // its plans were of the objects just replaced
    state_.rebuild = false;
    if (global_.verbose) std::fprintf(stderr, "motorka: scene %s built\n", source_.name.c_str());
  } else if (source_.reloadIfChanged(choices(state_), scene_)) {
    baseOrbit_ = scene_.orbit;
    renderer_.releaseUnused();
    budget_.reset();
  }
  pose(scene_, baseOrbit_, state_, source_.file, t_);
  scene_.camera.setAspect(float(width_) / float(height_));
  if (state_.targetError) applyTargetErrors(scene_, uint32_t(height_));
  if (state_.maxFlip) {
    if (!headless_) headless_ = std::make_unique<render::Renderer>(ctx_);
    budget_.update(*headless_, scene_, uint32_t(width_), uint32_t(height_), *state_.maxFlip, state_.budgetMeasure, t_);
    state_.budgetMeasure = false;
  } else if (budget_.active()) {
    budget_.reset();
    state_.rebuild = true;  // back to the scene's own modes and tessellation
  }
}

void DemoSession::updateErrorMap() {
  if (budgetMapWanted_ && budget_.measuredMap()) {  // measured by this frame's plan
    shownMap_ = budget_.measuredMap();
    errorStatus_ = "mean FLIP " + std::to_string(shownMap_->mean).substr(0, 7) + " against the ray-cast reference (the budget's frame)";
    budgetMapWanted_ = false;
  }
  if (state_.errorMapWanted) {
    state_.errorMapWanted = false;
    if (shownMap_) {
      shownMap_.reset();  // E again: back to the frame
    } else if (state_.maxFlip) {
      state_.budgetMeasure = budgetMapWanted_ = true;  // the budget's frame is measured by its planner
    } else if (!errorJob_.running()) {
      // The frame as the window shows it, drawn headless, and the same scene posed anew for the
      // reference's thread (the demo goes on animating its own).
      Scene posed = source_.build(choices(state_));
      pose(posed, posed.orbit, state_, source_.file, t_);
      posed.camera.setAspect(scene_.camera.aspect);
      if (state_.targetError) applyTargetErrors(posed, uint32_t(height_));
      Image8 frame = headless_->render(posed, uint32_t(width_), uint32_t(height_));
      errorJob_.start(std::move(posed), std::move(frame));
      errorMapTime_ = t_;
    }
  }
  if (!errorJob_.running()) return;
  try {
    if (auto result = errorJob_.poll()) {
      char line[160];
      std::snprintf(line, sizeof line, "mean FLIP %.5f against the ray-cast reference", result->mean);
      errorStatus_ = line;
      std::printf("error map: %s, frame at t = %.17g s\n", line, errorMapTime_);
      std::fflush(stdout);
      shownMap_ = std::move(result);
    }
  } catch (const std::exception& e) {
    errorStatus_ = std::string("no error map: ") + e.what();
    std::fprintf(stderr, "motorka: %s\n", errorStatus_.c_str());
  }
}

render::RenderOptions DemoSession::splitOptions() {
  // The parts are drawn by the window's own renderer into one frame (one shadow pass, a colour
  // pass per part), so they run with the frames in flight the demo has; their times come from the
  // same timestamps, a frame or two late.
  const SplitLayout layout = splitLayout(uint32_t(width_), state_.split.size());
  render::RenderOptions options;
  options.measureGpuTime = true;
  options.splitWidth = layout.partWidth;
  for (size_t i = 0; i < state_.split.size(); ++i) options.split.push_back({layout.x[i], state_.split[i]});
  scene_.camera.setAspect(float(layout.partWidth) / float(height_));
  const std::vector<double>& ms = presenter_.lastSplitMilliseconds();
  for (size_t i = 0; i < state_.split.size(); ++i) {
    char text[96];
    if (ms.size() == state_.split.size()) std::snprintf(text, sizeof text, "%s  %.2f ms", shadingName(state_.split[i]), ms[i]);
    else std::snprintf(text, sizeof text, "%s", shadingName(state_.split[i]));
    labels_.push_back({int(layout.x[i]), text});
  }
  return options;
}

void DemoSession::buildOverlay() {
  const bool overlaid = state_.hud || !labels_.empty() || errorJob_.running() || shownMap_;
  if (!hud_ && overlaid) {
    hud_ = std::make_unique<DemoHud>(window_.handle, ctx_);
    presenter_.setOverlay(&hud_->overlay());
  }
  if (!hud_) return;
  HudFrame frame;
  frame.stats = renderer_.lastFrame();
  frame.stats.gpuMilliseconds = presenter_.lastGpuMilliseconds();
  frame.stats.cpuMilliseconds = presenter_.lastCpuMilliseconds();
  frame.frameMs = averageMs_;
  frame.luxo = source_.name == "luxo";
  frame.labels = labels_;
  frame.errorStatus = shownMap_ ? errorStatus_ + " (E: back)" : errorStatus_;
  frame.errorProgress = errorJob_.running() ? errorJob_.progress() : -1.0;
  const double span = scene_.animationSpan();
  frame.timeSpan = span > 0 ? span : kDefaultTimeSpan;
  frame.budget = budget_.status();
  hud_->build(state_, frame, t_);
  state_.overlayHasMouse = hud_->wantsMouse();
}

void DemoSession::afterPresent() {
  lastT_ = t_;
  ++drawn_;
  if (state_.screenshot) {
    std::string path = timestampedName();
    writePng(path, presenter_.capture());
    std::printf("screenshot %s\n", std::filesystem::absolute(path).c_str());
    state_.screenshot = false;
  }
  const auto now = std::chrono::steady_clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
  last_ = now;
  averageMs_ = averageMs_ == 0.0 ? ms : 0.9 * averageMs_ + 0.1 * ms;
  if (!state_.paused) t_ += frameLimit_ > 0 ? kScriptStep : ms / 1000.0;
  if (now - lastTitle_ > std::chrono::milliseconds(500)) updateTitle(now);
}

void DemoSession::updateTitle(std::chrono::steady_clock::time_point now) {
  char title[512];
  if (!source_.error.empty()) {
    std::snprintf(title, sizeof title, "motorka: scene error (showing the last good scene): %s", source_.error.c_str());
  } else {
    std::snprintf(title, sizeof title, "motorka: %.1f ms, %.0f fps, %s, N = %d, %zu triangles, %s%s | %s", averageMs_,
                  1000.0 / averageMs_, state_.shadingChosen || !source_.file ? shadingName(state_.shading) : "the file's shading",
                  state_.tessellation, renderer_.lastFrame().triangles,
                  state_.shadows ? shadowName(*state_.shadows) : source_.file ? "the file's shadows" : shadowName(ShadowTechnique::Map),
                  state_.paused ? ", paused" : "", kDemoControls);
  }
  glfwSetWindowTitle(window_.handle, title);
  lastTitle_ = now;
}

int DemoSession::finish() {
  presenter_.waitIdle();
  const std::string& screenshot = options_.screenshot;
  // Where the overlay drew in the last frame, for whoever compares screenshots (the tests).
  if (hud_ && !screenshot.empty() && screenshot != "-") std::printf("overlay: %s\n", hud_->rectangles().c_str());
  const Image8& last = presenter_.capture();
  if (!screenshot.empty()) {
    if (last.width == 0) throw std::runtime_error("no frame was drawn, so there is no screenshot");
    writePng(screenshot, last);
  }
  // With the screenshot on stdout ('-'), what the demo says goes to stderr.
  std::fprintf(screenshot == "-" ? stderr : stdout, "demo: %lld frames, last at t = %.17g s, %ux%u, %s, %u swapchain recreations%s%s\n",
               static_cast<long long>(drawn_), lastT_, last.width ? last.width : uint32_t(width_),
               last.height ? last.height : uint32_t(height_), shadingName(state_.shading), presenter_.recreations(),
               screenshot.empty() ? "" : ", screenshot ", screenshot.empty() ? "" : std::filesystem::absolute(screenshot).c_str());
  if (budget_.active()) std::fprintf(screenshot == "-" ? stderr : stdout, "%s\n", budget_.summary().c_str());
  if (ctx_.validationMessageCount() > 0) {
    std::fprintf(stderr, "motorka: error: %zu validation message(s)\n", ctx_.validationMessageCount());
    return 3;
  }
  return 0;
}

}  // namespace motorka::app
