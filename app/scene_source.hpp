#pragma once
// Which scene a command draws: a built-in one by name (luxo, gallery, slice) or a scene file
// (docs/scenes.md), with the command line's overrides applied.
#include "scene_file/luxo_scene.hpp"
#include "scene/scene.hpp"
#include "scene_file/scene_description.hpp"

#include <optional>
#include <string>

namespace motorka::app {

struct SceneRequest {
  std::string scene = "luxo";       // a built-in name or a path to a .json file
  std::optional<int> tessellation;  // unset: luxo/gallery/slice 32, a file its own
  std::optional<ShadowTechnique> shadows;  // luxo: the second light; a file: every light that has a technique
  LampShadow lampShadow = LampShadow::Cone;  // luxo only
  bool glass = false;                        // luxo only
  std::string mesh, texture;                 // gallery only
};

bool isBuiltinScene(const std::string& scene);
// Throws std::invalid_argument when `scene` is neither a built-in name nor an existing file.
void checkSceneName(const std::string& scene);
// The name an output file takes after: "luxo", or a file's stem ("orrery" for scenes/orrery.json).
std::string sceneStem(const std::string& scene);

// The scene posed at t = 0. A file is read and built (SceneFileError on a bad one).
Scene makeScene(const SceneRequest& request);
// The same from an already read file, for the demo's reload (`file` gives relative paths' folder).
Scene makeScene(const SceneRequest& request, const scenefile::SceneDescription& description, const std::string& file);

// Every light whose scene gives it a shadow technique other than none takes `technique` instead.
void overrideShadows(Scene& scene, const scenefile::SceneDescription& description, ShadowTechnique technique);

}  // namespace motorka::app
