#pragma once
// Turns a scene file's description into the engine's Scene: geometry tessellated (shared between
// objects that describe the same surface), textures made or loaded, tracks converted from the
// file's degrees to radians, lights mounted on their objects. Posed at t = 0.
#include "scene/scene.hpp"
#include "scene/work_budget.hpp"
#include "scene_file/scene_description.hpp"

#include <optional>
#include <string>

namespace motorka::scenefile {

struct BuildOptions {
  std::optional<int> tessellation;  // replaces the file's scene-wide N (the command line's --tess)
  std::string animation;            // the animation a glTF plays (--animation): empty for its first
  std::optional<WorkBudget> budget;  // what it may make (scene/work_budget.hpp); unset: processWorkBudget()
  bool strict = false;  // a warning about its files (a texture left out, a part not drawn) is an error (--strict)
};

// `baseDir`: the folder that relative mesh and texture paths start from. Throws SceneFileError
// (at the path's place in the file) when a mesh or texture cannot be loaded, and (at the object's)
// when the scene would draw more triangles or take more memory than its budget.
Scene buildScene(const SceneDescription& description, const std::string& baseDir, const BuildOptions& options = {});

// readSceneFile + buildScene.
Scene loadSceneFile(const std::string& path, const BuildOptions& options = {});

// The tessellation (n, m) a surface gets from the scene's N when the file does not set it.
std::pair<int, int> defaultTessellation(SurfaceKind surface, std::optional<int> n, std::optional<int> m, int sceneN);

}  // namespace motorka::scenefile
