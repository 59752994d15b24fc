#pragma once
// `motorka render`: headless frames to PNG files.
#include "options.hpp"

#include <CLI/CLI.hpp>
#include <string>

namespace motorka::app {

struct RenderCommandOptions {
  std::string scene = "luxo";
  std::string out;               // default: <scene>.png, or <scene>_%04d.png for --frames
  std::string size = "600x600";  // the course's default window
  std::string shading = "phong";
  std::string frames;            // "A:B": frames A to B-1
  std::string errorMap;          // FILE.png: the frame's FLIP against the ray-cast reference, in magma
  std::string shard;             // "K/N": part K of N of the frames (options.hpp, shardFrames)
  std::string mesh;              // an OBJ for the gallery
  std::string texture;           // an image for the gallery's sphere
  std::string animation;         // which of a glTF's animations plays (index or name)
  std::string shadows = "map";   // luxo: none, planar or map
  std::string lampShadow = "cone";
  std::string depth = "reversed";
  bool glass = false;
  bool strict = false;           // a warning about the scene's files is an error
  bool shadingGiven = false, tessellationGiven = false, shadowsGiven = false;  // on the command line
  int tessellation = 32;
  double shadowDensity = 1.0;  // shadow texels per screen pixel along a line (docs/shadows.md's rule)
  int shadowMapSize = 0;       // texels per side of every shadow view; 0: by the rule
  bool fullCasters = false;    // casters keep their whole tessellation in the depth pass
  double time = 0.0;
  double fps = 30.0;
  double maxFlip = 0;    // > 0: the frame's error budget (--max-flip)
  int measureEvery = 1;  // with --max-flip and --frames: prove every K-th frame
  std::string planCosts = "measured";  // with --max-flip: the device's fitted costs, or "fixed" ones (repeatable)
};

void addRenderCommand(CLI::App& app, RenderCommandOptions& options);
int runRender(const GlobalOptions& global, const RenderCommandOptions& options);

}  // namespace motorka::app
