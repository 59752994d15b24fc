#include "demo_command.hpp"

#include "demo_input.hpp"
#include "demo_session.hpp"
#include "demo_state.hpp"
#include "scene_file/scene_reader.hpp"
#include "scene_source.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace motorka::app {

const char* const kDemoControls =
    "drag: orbit, scroll: zoom, 1/2/3: Gouraud/Phong/NPR, +/-: tessellation, B: error budget, [/]: halve/double it, "
    "V: what each object got, S: shadows, P: pause, H: overlay, E: error map, F12: screenshot, Esc: quit";

namespace {

// --split "gouraud,phong": two or three modes, each once.
std::vector<ShadingMode> parseSplit(const std::string& text) {
  std::vector<ShadingMode> modes;
  std::string rest = text;
  while (!rest.empty()) {
    const size_t comma = rest.find(',');
    const ShadingMode mode = parseShading(rest.substr(0, comma));
    if (std::find(modes.begin(), modes.end(), mode) != modes.end()) {
      throw std::invalid_argument("--split names " + rest.substr(0, comma) + " twice");
    }
    modes.push_back(mode);
    rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
  }
  if (!text.empty() && (modes.size() < 2 || modes.size() > 3)) throw std::invalid_argument("--split needs two or three modes, e.g. gouraud,phong");
  return modes;
}

}  // namespace

void addDemoCommand(CLI::App& app, DemoOptions& options) {
  CLI::App* demo = app.add_subcommand("demo", "Show a scene in a window");
  demo->footer(std::string("Controls: ") + kDemoControls +
               "\nWithout a display it says so and exits non-zero: use 'motorka render' then.");
  demo->add_option("--scene", options.scene, "luxo, gallery, slice, a scene file (.json), a glTF file (.gltf, .glb) or an OBJ (.obj, with its MTL); reloaded when it changes on disk")
      ->capture_default_str();
  demo->add_option("--size", options.size, "Window size WxH")->capture_default_str();
  demo->add_option("--vsync", options.vsync, "on: FIFO; off: MAILBOX or IMMEDIATE")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  demo->add_option("--shading", options.shading, "gouraud, phong, npr or pbr to start with (a file: its own unless given; a glTF: pbr)")
      ->check(CLI::IsMember({"gouraud", "phong", "npr", "pbr"}))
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
                   "taken once the map shows) or budget (an error budget set, doubled, halved, then its false-colour view)")
      ->check(CLI::IsMember({"minimize", "resize-storm", "soak", "error-map", "budget"}));
  demo->add_option("--max-flip", options.maxFlip,
                   "Start with an error budget: each object's mode and N chosen for this mean FLIP against the reference "
                   "(render --max-flip; B, [ and ] change it)")
      ->check(CLI::Range(kLeastBudget, kMostBudget));
  demo->add_flag("--budget-view", options.budgetView, "With a budget: each object in a colour for the mode and N it got (V)");
  demo->add_flag("--hud", options.hud, "Show the overlay from the start (frame times, statistics, controls; H toggles it)");
  demo->add_option("--split", options.split,
                   "Draw the same frame in two or three shading modes side by side, e.g. gouraud,phong (also from the overlay)");
  demo->add_option("--animation", options.animation, "Which of a glTF file's animations plays: its index or name (default: the first)");
  demo->add_flag("--script", options.script,
                 "Run a scripted session: three resizes, a minimize and restore, vsync off and on, a shading switch (32 frames unless --frames)");
}

int runDemo(const GlobalOptions& global, const DemoOptions& options) {
  parseSize(options.size);  // a bad size is refused before anything opens
  DemoState state;
  state.shading = parseShading(options.shading);
  state.shadingChosen = options.shadingGiven;
  state.tessellation = options.tessellation;
  state.tessellationChosen = options.tessellationGiven;
  state.hud = options.hud;
  state.vsync = options.vsync == "on";
  state.split = parseSplit(options.split);
  if (options.maxFlip > 0) {
    if (options.tessellationGiven || options.shadingGiven) throw std::invalid_argument("--max-flip chooses the shading and N: leave out --tess and --shading");
    setBudget(state, options.maxFlip);
  }
  state.budgetView = options.budgetView;
  checkSceneName(options.scene);
  WatchedScene source;
  source.name = options.scene;
  source.file = !isBuiltinScene(options.scene);
  if (!options.animation.empty() && !source.file) throw std::invalid_argument("--animation is for glTF files and the scene files that include them");
  source.animation = options.animation;
  if (source.file) {
    // A bad file at the start is an error: there is no last good scene to show.
    source.description = scenefile::readSceneFile(source.name);
    std::error_code ec;
    source.modified = std::filesystem::last_write_time(source.name, ec);
    source.bytes = std::filesystem::file_size(source.name, ec);
    if (!state.tessellationChosen) state.tessellation = std::clamp(source.description.tessellation, 2, 512);
  }
  DemoSession session(global, options, state, std::move(source));
  while (session.step()) {
  }
  return session.finish();
}

}  // namespace motorka::app
