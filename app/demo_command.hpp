#pragma once
// `motorka demo`: the scene in a window (GLFW and a Vulkan swapchain).
#include "options.hpp"

#include <CLI/CLI.hpp>
#include <string>

namespace motorka::app {

struct DemoOptions {
  std::string scene = "luxo";
  std::string size = "800x600";
  std::string vsync = "on";
  std::string shading = "phong";
  int tessellation = 32;
  int frames = 0;          // > 0: quit after this many frames (fixed 1/30 s steps)
  std::string screenshot;  // write the last frame here
  bool shadingGiven = false, tessellationGiven = false;  // on the command line
  std::string scenario;    // a self-measuring test session (demo_scenario.hpp)
  bool script = false;     // a scripted session: resizes, a minimize, a shading switch
  bool hud = false;        // the overlay from the start
  std::string split;       // "gouraud,phong": the same frame in each mode, side by side
  std::string animation;   // which of a glTF's animations plays (index or name)
  double maxFlip = 0;      // > 0: start with this error budget
  bool budgetView = false; // start with the budget's false-colour view
};

// The controls, for --help and the window's title bar.
extern const char* const kDemoControls;

void addDemoCommand(CLI::App& app, DemoOptions& options);
int runDemo(const GlobalOptions& global, const DemoOptions& options);

}  // namespace motorka::app
