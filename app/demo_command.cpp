#include "demo_command.hpp"

#include "demo_scenario.hpp"
#include "demo_state.hpp"
#include "demo_hud.hpp"
#include "demo_views.hpp"

#include "context_options.hpp"
#include "gpu/context.hpp"
#include "gpu/glfw_surface.hpp"
#include "render/presenter.hpp"
#include "scene/adaptive_tessellation.hpp"
#include "render/renderer.hpp"
#include "scene_file/gallery_scene.hpp"
#include "scene_file/luxo_scene.hpp"
#include "scene_file/scene_reader.hpp"
#include "scene_source.hpp"

#include <GLFW/glfw3.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <optional>
#include <filesystem>
#include <stdexcept>

namespace motorka::app {

const char* const kDemoControls =
    "drag: orbit, scroll: zoom, 1/2/3: Gouraud/Phong/NPR, +/-: tessellation, S: shadows, P: pause, "
    "H: overlay, E: error map, F12: screenshot, Esc: quit";

namespace {

constexpr double kScriptStep = 1.0 / 30.0;  // --frames and --script advance time by fixed steps

std::string glfwError() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown GLFW error";
}

// GLFW is initialized once per run and terminated on the way out.
struct Glfw {
  Glfw() {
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
  ~Glfw() { glfwTerminate(); }
};

struct Window {
  GLFWwindow* handle;
  Window(uint32_t w, uint32_t h) {
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    handle = glfwCreateWindow(int(w), int(h), "motorka", nullptr, nullptr);
    if (!handle) throw std::runtime_error("cannot create a window (" + glfwError() + ")");
  }
  ~Window() { glfwDestroyWindow(handle); }
};

const char* shadingName(ShadingMode m) {
  return m == ShadingMode::Gouraud ? "Gouraud" : m == ShadingMode::Npr ? "NPR" : "Phong";
}
const char* shadowName(ShadowTechnique t) {
  return t == ShadowTechnique::None ? "no shadows" : t == ShadowTechnique::Planar ? "planar shadows" : "shadow maps";
}

void onKey(GLFWwindow* window, int key, int, int action, int) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  auto& s = *static_cast<DemoState*>(glfwGetWindowUserPointer(window));
  switch (key) {
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(window, GLFW_TRUE); break;
    case GLFW_KEY_1: s.shading = ShadingMode::Gouraud, s.shadingChosen = true; break;
    case GLFW_KEY_2: s.shading = ShadingMode::Phong, s.shadingChosen = true; break;
    case GLFW_KEY_3: s.shading = ShadingMode::Npr, s.shadingChosen = true; break;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD:
      s.tessellation = std::min(512, s.tessellation * 2);
      s.tessellationChosen = s.rebuild = true;
      break;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT:
      s.tessellation = std::max(2, s.tessellation / 2);
      s.tessellationChosen = s.rebuild = true;
      break;
    case GLFW_KEY_S: {
      ShadowTechnique now = s.shadows.value_or(ShadowTechnique::Map);
      s.shadows = now == ShadowTechnique::None     ? ShadowTechnique::Planar
                  : now == ShadowTechnique::Planar ? ShadowTechnique::Map
                                                   : ShadowTechnique::None;
      s.rebuild = true;
      break;
    }
    case GLFW_KEY_P: s.paused = !s.paused; break;
    case GLFW_KEY_H: s.hud = !s.hud; break;
    case GLFW_KEY_E: s.errorMapWanted = true; break;
    case GLFW_KEY_F12: s.screenshot = true; break;
    default: break;
  }
}

void onMouseButton(GLFWwindow* window, int button, int action, int) {
  auto& s = *static_cast<DemoState*>(glfwGetWindowUserPointer(window));
  if (button != GLFW_MOUSE_BUTTON_LEFT) return;
  s.dragging = action == GLFW_PRESS && !s.overlayHasMouse;  // a click on the overlay is not a drag
  glfwGetCursorPos(window, &s.lastX, &s.lastY);
}

void onCursor(GLFWwindow* window, double x, double y) {
  auto& s = *static_cast<DemoState*>(glfwGetWindowUserPointer(window));
  if (!s.dragging) return;
  s.yaw += (x - s.lastX) * 0.01;
  s.pitch = std::clamp(s.pitch - (y - s.lastY) * 0.01, -1.2, 1.2);
  s.lastX = x;
  s.lastY = y;
}

void onScroll(GLFWwindow* window, double, double dy) {
  auto& s = *static_cast<DemoState*>(glfwGetWindowUserPointer(window));
  if (s.overlayHasMouse) return;
  s.zoom = std::clamp(s.zoom * std::pow(0.9, dy), 0.2, 5.0);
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

// The scripted session (--script): frame k -> what happens before it is drawn.
void scriptStep(GLFWwindow* window, DemoState& s, int64_t frame) {
  switch (frame) {
    case 6: glfwSetWindowSize(window, 333, 211); break;
    case 12: glfwSetWindowSize(window, 500, 376); break;
    case 18: glfwIconifyWindow(window); break;
    case 19: glfwRestoreWindow(window); break;
    case 24: s.shading = ShadingMode::Gouraud, s.shadingChosen = true; break;
    case 28: glfwSetWindowSize(window, 401, 299); break;
    default: break;
  }
}

std::string timestampedName() {
  std::time_t now = std::time(nullptr);
  char name[64];
  std::strftime(name, sizeof name, "motorka_%Y%m%d_%H%M%S.png", std::localtime(&now));
  return name;
}

}  // namespace

void addDemoCommand(CLI::App& app, DemoOptions& options) {
  CLI::App* demo = app.add_subcommand("demo", "Show a scene in a window");
  demo->footer(std::string("Controls: ") + kDemoControls +
               "\nWithout a display it says so and exits non-zero: use 'motorka render' then.");
  demo->add_option("--scene", options.scene, "luxo, gallery, slice, a scene file (.json) or a glTF file (.gltf, .glb); reloaded when it changes on disk")
      ->capture_default_str();
  demo->add_option("--size", options.size, "Window size WxH")->capture_default_str();
  demo->add_option("--vsync", options.vsync, "on: FIFO; off: MAILBOX or IMMEDIATE")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  demo->add_option("--shading", options.shading, "gouraud, phong or npr to start with (a file: its own unless given)")
      ->check(CLI::IsMember({"gouraud", "phong", "npr"}))
      ->each([&options](const std::string&) { options.shadingGiven = true; })
      ->capture_default_str();
  demo->add_option("--tess", options.tessellation, "Tessellation N to start with (a file: its own unless given)")
      ->check(CLI::Range(2, 512))
      ->each([&options](const std::string&) { options.tessellationGiven = true; })
      ->capture_default_str();
  demo->add_option("--frames", options.frames, "Quit after N frames (time then advances 1/30 s per frame)")
      ->check(CLI::Range(1, 100000000));
  demo->add_option("--screenshot", options.screenshot, "Write the last frame to this PNG");
  demo->add_option("--scenario", options.scenario,
                   "A test session that measures itself: minimize (2 s iconified), resize-storm (50 resizes in 2 s) or "
                   "soak (10,000 frames, a resize every 500) or error-map (E pressed at the second frame; the screenshot is "
                   "taken once the map shows)")
      ->check(CLI::IsMember({"minimize", "resize-storm", "soak", "error-map"}));
  demo->add_flag("--hud", options.hud, "Show the overlay from the start (frame times, statistics, controls; H toggles it)");
  demo->add_option("--split", options.split,
                   "Draw the same frame in two or three shading modes side by side, e.g. gouraud,phong (also from the overlay)");
  demo->add_flag("--script", options.script,
                 "Run a scripted session: three resizes, a minimize and restore, a shading switch (32 frames unless --frames)");
}

int runDemo(const GlobalOptions& global, const DemoOptions& options) {
  Size size = parseSize(options.size);
  DemoState state;
  state.shading = parseShading(options.shading);
  state.shadingChosen = options.shadingGiven;
  state.tessellation = options.tessellation;
  state.tessellationChosen = options.tessellationGiven;
  state.hud = options.hud;
  state.vsync = options.vsync == "on";
  if (!options.split.empty()) {
    std::string rest = options.split;
    while (!rest.empty()) {
      const size_t comma = rest.find(',');
      const ShadingMode mode = parseShading(rest.substr(0, comma));
      if (std::find(state.split.begin(), state.split.end(), mode) != state.split.end()) {
        throw std::invalid_argument("--split names " + rest.substr(0, comma) + " twice");
      }
      state.split.push_back(mode);
      rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
    }
    if (state.split.size() < 2) throw std::invalid_argument("--split needs two or three modes, e.g. gouraud,phong");
  }
  checkSceneName(options.scene);
  WatchedScene source;
  source.name = options.scene;
  source.file = !isBuiltinScene(options.scene);
  if (source.file) {
    // A bad file at the start is an error: there is no last good scene to show.
    source.description = scenefile::readSceneFile(source.name);
    std::error_code ec;
    source.modified = std::filesystem::last_write_time(source.name, ec);
    source.bytes = std::filesystem::file_size(source.name, ec);
    if (!state.tessellationChosen) state.tessellation = std::clamp(source.description.tessellation, 2, 512);
  }
  const bool errorMapScenario = options.scenario == "error-map";  // drives the demo's own keys, below
  DemoScenario scenario(errorMapScenario ? std::string() : options.scenario);
  const int64_t frameLimit = options.frames > 0 ? options.frames : options.script ? 32 : 0;
  const bool fixedStep = frameLimit > 0;

  Glfw glfw;
  Window window(size.width, size.height);
  glfwSetWindowUserPointer(window.handle, &state);
  glfwSetKeyCallback(window.handle, onKey);
  glfwSetMouseButtonCallback(window.handle, onMouseButton);
  glfwSetCursorPosCallback(window.handle, onCursor);
  glfwSetScrollCallback(window.handle, onScroll);

  gpu::ContextOptions windowed = contextOptions(global);
  windowed.surface = gpu::glfwSurfaceSource(window.handle);
  gpu::Context ctx(windowed);
  render::Renderer renderer(ctx, pipelineCachePath(ctx));
  int fbw = 0, fbh = 0;
  glfwGetFramebufferSize(window.handle, &fbw, &fbh);
  render::Presenter presenter(ctx, renderer, uint32_t(std::max(fbw, 1)), uint32_t(std::max(fbh, 1)),
                              options.vsync == "on");
  if (global.verbose) std::fprintf(stderr, "motorka: swapchain %s\n", presenter.describe().c_str());
  // The overlay, the split view and the error map are made when first used: a plain demo has none.
  std::unique_ptr<DemoHud> hud;
  std::unique_ptr<render::Renderer> headless;  // the split view's parts and the error map's frame
  ErrorMapJob errorJob;
  std::optional<ErrorMapResult> shownMap;
  std::string errorStatus;
  std::vector<SplitLabel> labels;
  double errorMapTime = 0.0;

  Scene scene;
  std::optional<CameraOrbit> baseOrbit;
  int64_t drawn = 0, minimizedWaits = 0;
  double t = 0.0, averageMs = 0.0, lastT = 0.0;
  auto last = std::chrono::steady_clock::now(), lastTitle = last;
  while (!glfwWindowShouldClose(window.handle)) {
    if (options.script) scriptStep(window.handle, state, drawn);
    if (scenario.active() && !scenario.beforeFrame(window.handle, drawn, presenter.recreations())) break;
    glfwPollEvents();
    glfwGetFramebufferSize(window.handle, &fbw, &fbh);
    if (fbw == 0 || fbh == 0 || glfwGetWindowAttrib(window.handle, GLFW_ICONIFIED)) {
      // Minimized: wait for events without spinning (a script restores the window itself).
      ++minimizedWaits;
      if (options.script && minimizedWaits % 3 == 0) glfwRestoreWindow(window.handle);
      scenario.whileMinimized(window.handle);
      glfwWaitEventsTimeout(0.1);
      continue;
    }
    if (state.rebuild) {
      scene = source.build(choices(state));
      baseOrbit = scene.orbit;
      renderer.releaseUnused();
      state.rebuild = false;
      if (global.verbose) std::fprintf(stderr, "motorka: scene %s built\n", source.name.c_str());
    } else if (source.reloadIfChanged(choices(state), scene)) {
      baseOrbit = scene.orbit;
      renderer.releaseUnused();
    }
    pose(scene, baseOrbit, state, source.file, t);
    scene.camera.aspect = float(fbw) / float(fbh);
    if (state.targetError) applyTargetErrors(scene, uint32_t(fbh));
    presenter.setVsync(state.vsync);
    if (errorMapScenario && drawn == 1 && !errorJob.running() && !shownMap) state.errorMapWanted = true;
    const bool lastFrame = (frameLimit > 0 && drawn + 1 >= frameLimit) || (errorMapScenario && shownMap);
    const bool capture = state.screenshot || (lastFrame && !options.screenshot.empty());
    const bool split = state.split.size() >= 2 && uint32_t(fbw) >= state.split.size() * (kSplitDivider + 1);
    if (!headless && (split || state.errorMapWanted)) headless = std::make_unique<render::Renderer>(ctx);
    if (state.errorMapWanted) {
      state.errorMapWanted = false;
      if (shownMap) {
        shownMap.reset();  // E again: back to the frame
      } else if (!errorJob.running()) {
        // The frame as the window shows it, drawn headless, and the same scene posed anew for the
        // ray caster's thread (the demo goes on animating its own).
        Scene posed = source.build(choices(state));
        pose(posed, posed.orbit, state, source.file, t);
        posed.camera.aspect = scene.camera.aspect;
        if (state.targetError) applyTargetErrors(posed, uint32_t(fbh));
        Image8 frame = headless->render(posed, uint32_t(fbw), uint32_t(fbh));
        errorJob.start(std::move(posed), std::move(frame));
        errorMapTime = t;
      }
    }
    if (errorJob.running()) {
      try {
        if (auto result = errorJob.poll()) {
          char line[160];
          std::snprintf(line, sizeof line, "mean FLIP %.5f against the ray-cast reference", result->mean);
          errorStatus = line;
          std::printf("error map: %s, frame at t = %.17g s\n", line, errorMapTime);
          std::fflush(stdout);
          shownMap = std::move(result);
        }
      } catch (const std::exception& e) {
        errorStatus = std::string("no error map: ") + e.what();
        std::fprintf(stderr, "motorka: %s\n", errorStatus.c_str());
      }
    }
    if (shownMap && (shownMap->map.width != uint32_t(fbw) || shownMap->map.height != uint32_t(fbh))) shownMap.reset();
    render::RenderOptions renderOptions;
    renderOptions.measureGpuTime = state.hud;
    Image8 composed;
    labels.clear();
    if (split && !shownMap) {
      const SplitLayout layout = splitLayout(uint32_t(fbw), state.split.size());
      std::vector<Image8> parts;
      Scene& s = scene;
      s.camera.aspect = float(layout.partWidth) / float(fbh);
      render::RenderOptions timed = renderOptions;
      timed.measureGpuTime = true;
      for (size_t i = 0; i < state.split.size(); ++i) {
        s.setShading(state.split[i]);
        parts.push_back(headless->render(s, layout.partWidth, uint32_t(fbh), timed));
        const render::FrameStats& f = headless->lastFrame();
        char text[96];
        std::snprintf(text, sizeof text, "%s  %.2f ms", shadingName(state.split[i]),
                      f.gpuMilliseconds >= 0 ? f.gpuMilliseconds : f.cpuMilliseconds);
        labels.push_back({int(layout.x[i]), text});
      }
      composed = composeSplit(parts, layout, uint32_t(fbw), uint32_t(fbh));
    }
    const bool overlaid = state.hud || !labels.empty() || errorJob.running() || shownMap;
    if (!hud && overlaid) {
      hud = std::make_unique<DemoHud>(window.handle, ctx);
      presenter.setOverlay(&hud->overlay());
    }
    if (hud) {
      HudFrame frame;
      frame.stats = split && !shownMap ? headless->lastFrame() : renderer.lastFrame();
      if (!split) {
        frame.stats.gpuMilliseconds = presenter.lastGpuMilliseconds();
        frame.stats.cpuMilliseconds = presenter.lastCpuMilliseconds();
      }
      frame.frameMs = averageMs;
      frame.luxo = source.name == "luxo";
      frame.labels = labels;
      frame.errorStatus = shownMap ? errorStatus + " (E: back)" : errorStatus;
      frame.errorProgress = errorJob.running() ? errorJob.progress() : -1.0;
      hud->build(state, frame, t);
      state.overlayHasMouse = hud->wantsMouse();
    }
    const bool presented = shownMap                ? presenter.drawImage(shownMap->map, capture)
                           : split                 ? presenter.drawImage(composed, capture)
                                                   : presenter.drawFrame(scene, uint32_t(fbw), uint32_t(fbh), renderOptions, capture);
    if (!presented) continue;
    lastT = t;
    ++drawn;
    if (state.screenshot) {
      std::string path = timestampedName();
      writePng(path, presenter.capture());
      std::printf("screenshot %s\n", std::filesystem::absolute(path).c_str());
      state.screenshot = false;
    }

    auto now = std::chrono::steady_clock::now();
    double ms = std::chrono::duration<double, std::milli>(now - last).count();
    last = now;
    averageMs = averageMs == 0.0 ? ms : 0.9 * averageMs + 0.1 * ms;
    if (!state.paused) t += fixedStep ? kScriptStep : ms / 1000.0;
    if (now - lastTitle > std::chrono::milliseconds(500)) {
      char title[512];
      if (!source.error.empty()) {
        std::snprintf(title, sizeof title, "motorka: scene error (showing the last good scene): %s", source.error.c_str());
      } else {
        std::snprintf(title, sizeof title, "motorka: %.1f ms, %.0f fps, %s, N = %d, %zu triangles, %s%s | %s", averageMs,
                      1000.0 / averageMs, state.shadingChosen || !source.file ? shadingName(state.shading) : "the file's shading",
                      state.tessellation, renderer.lastFrame().triangles,
                      state.shadows ? shadowName(*state.shadows) : source.file ? "the file's shadows" : shadowName(ShadowTechnique::Map),
                      state.paused ? ", paused" : "", kDemoControls);
      }
      glfwSetWindowTitle(window.handle, title);
      lastTitle = now;
    }
    if (lastFrame) break;
  }
  presenter.waitIdle();
  // Where the overlay drew in the last frame, for whoever compares screenshots (the tests).
  if (hud && !options.screenshot.empty() && options.screenshot != "-") std::printf("overlay: %s\n", hud->rectangles().c_str());
  if (!options.screenshot.empty()) {
    if (presenter.capture().width == 0) throw std::runtime_error("no frame was drawn, so there is no screenshot");
    writePng(options.screenshot, presenter.capture());
  }
  // With the screenshot on stdout ('-'), what the demo says goes to stderr.
  std::fprintf(options.screenshot == "-" ? stderr : stdout, "demo: %lld frames, last at t = %.17g s, %ux%u, %s, %u swapchain recreations%s%s\n",
              static_cast<long long>(drawn), lastT, presenter.capture().width ? presenter.capture().width : uint32_t(fbw),
              presenter.capture().height ? presenter.capture().height : uint32_t(fbh), shadingName(state.shading),
              presenter.recreations(), options.screenshot.empty() ? "" : ", screenshot ",
              options.screenshot.empty() ? "" : std::filesystem::absolute(options.screenshot).c_str());
  if (ctx.validationMessageCount() > 0) {
    std::fprintf(stderr, "motorka: error: %zu validation message(s)\n", ctx.validationMessageCount());
    return 3;
  }
  return 0;
}

}  // namespace motorka::app
