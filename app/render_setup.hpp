#pragma once
// What `render` makes of its options before it touches the device: every option checked, the
// scene read and set up (shading, depth, aspect ratio). `check` renders its cases through the same
// setup, so that a case and the `render` command line it prints draw the same frame.
#include "options.hpp"
#include "render/renderer.hpp"
#include "render_command.hpp"
#include "scene/scene.hpp"
#include "scene_source.hpp"

#include <string>

namespace motorka::app {

struct RenderSetup {
  Size size;
  bool file = false;  // a scene file, glTF or OBJ (not a built-in scene)
  SceneRequest request;
  Scene scene;
  render::RenderOptions renderOptions;  // shadow density, map size, coarse casters
  double maxFlip = 0;                   // the frame's error budget (--max-flip or the file's); 0: none
};

// Throws std::invalid_argument (or SceneFileError for a bad file) before anything is drawn.
RenderSetup prepareRender(const RenderCommandOptions& options);
// The same for a scene file already read (a Python dict): `file` names it in errors and gives
// its relative paths' folder; options.scene is not read.
RenderSetup prepareRender(const RenderCommandOptions& options, const scenefile::SceneDescription& description, const std::string& file);

struct DrawnFrame {
  Image8 image;
  std::string drawnWith;     // frameChoices, or the budget's line (budgetSummary)
  render::FrameStats stats;  // the drawn frame's (a budget's: its last frame's)
};

// One frame as `render` draws it at options.time: planned within its budget (a budget no frame
// meets throws std::runtime_error, as render says it) or drawn at the options' N.
DrawnFrame drawFrame(render::Renderer& renderer, const RenderCommandOptions& options, RenderSetup& setup, bool measureGpuTime = false);

// "phong, N = 32, 17984 triangles": what a frame drawn without a budget was drawn with.
std::string frameChoices(const RenderCommandOptions& options, const RenderSetup& setup, size_t triangles);

}  // namespace motorka::app
