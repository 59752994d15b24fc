#pragma once
// Which scene a command draws: a built-in one by name (luxo, gallery, slice) or a scene file
// (docs/scenes.md), with the command line's overrides applied.
#include "scene_file/luxo_scene.hpp"
#include "scene/scene.hpp"
#include "scene_file/scene_description.hpp"

#include <chrono>
#include <cstdint>
#include <filesystem>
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
  std::string animation;                     // a glTF's animation (--animation): empty for its first
  bool strict = false;                       // --strict: a warning about its files is an error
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

// What a user asks of a scene that is built again and again (the demo's keys and options).
struct SceneChoices {
  std::optional<int> tessellation;  // chosen (--tess, + and -); unset: a file's own N
  int builtinTessellation = 32;     // a built-in scene's N when none is chosen
  std::optional<ShadowTechnique> shadows;  // unset: the scene's own (luxo: maps)
  LampShadow lampShadow = LampShadow::Cone;  // luxo
  bool glass = false;                        // luxo
  std::optional<double> targetError;         // set: every surface tessellated for this error in pixels
};

// A scene by name that can be built again with other choices; a scene file is watched: when it
// changes on disk it is read again, and a bad version leaves the last good scene and its error.
struct WatchedScene {
  std::string name;
  bool file = false;
  scenefile::SceneDescription description;  // the last good read of the file
  std::filesystem::file_time_type modified{};
  uintmax_t bytes = 0;
  std::string error;  // the last reload's error; empty once a reload succeeds
  std::string animation;  // the glTF animation it plays (--animation)
  std::chrono::steady_clock::time_point lastCheck{};

  SceneRequest request(const SceneChoices& c) const;
  Scene build(const SceneChoices& c) const;
  // Reads the file again when its time or size changed (checked at most four times a second).
  // Returns true when a new description was read and built into `scene`; on a bad file prints
  // its error on stderr and keeps `scene`.
  bool reloadIfChanged(const SceneChoices& c, Scene& scene);
};

// Every light whose scene gives it a shadow technique other than none takes `technique` instead.
void overrideShadows(Scene& scene, const scenefile::SceneDescription& description, ShadowTechnique technique);

}  // namespace motorka::app
