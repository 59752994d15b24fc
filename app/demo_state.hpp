#pragma once
// What the user changes while the demo runs: by keys, the mouse, or the overlay's controls.
#include "scene/light.hpp"
#include "scene_file/luxo_scene.hpp"
#include "scene/shading_model.hpp"

#include <optional>
#include <vector>

namespace motorka::app {

struct DemoState {
  ShadingMode shading = ShadingMode::Phong;
  bool shadingChosen = false;  // by --shading or a key; else a file's own
  int tessellation = 32;
  bool tessellationChosen = false;  // by --tess or +/-; else a file's own N
  std::optional<double> targetError;       // set: every surface tessellated for this error in pixels
  std::optional<double> maxFlip;           // set: the error budget plans each object's mode and N (B, [ and ])
  float maxFlipSlider = 0.003f;            // the overlay's slider while it is dragged (applied when let go)
  bool budgetMeasure = false;              // measure the planned frame against the reference now
  bool budgetView = false;                 // V: each object in a colour for the mode and N the budget gave it
  std::optional<ShadowTechnique> shadows;  // unset: the scene's own (luxo: maps)
  LampShadow lampShadow = LampShadow::Cone;  // luxo
  bool glass = false;                        // luxo
  bool reversedDepth = true;
  bool paused = false, rebuild = true, screenshot = false;
  bool vsync = true;
  bool hud = false;                 // the overlay (H)
  std::vector<ShadingMode> split;   // two or three: the same frame in each, side by side
  bool errorMapWanted = false;      // E: compute the current frame's FLIP map
  bool showErrorMap = false;        // the map is shown instead of the frame
  double yaw = 0.0, pitch = 0.0, zoom = 1.0;
  bool dragging = false;
  bool overlayHasMouse = false;  // the overlay is under the pointer (set each frame)
  double lastX = 0.0, lastY = 0.0;
};

}  // namespace motorka::app
