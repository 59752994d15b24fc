#pragma once
// A scene as Python's motorka.Scene holds it: a built-in name, a file read once (scene file,
// glTF, OBJ), or a scene file's JSON given as a dict. Each is drawn through render's own setup.
#include "render_setup.hpp"
#include "scene_file/scene_description.hpp"

#include <optional>
#include <string>

namespace motorka::python {

class SceneSource {
 public:
  static SceneSource builtin(const std::string& name);  // luxo, gallery, slice
  static SceneSource load(const std::string& path);     // read and checked now
  // A scene file's JSON text (json.dumps of a dict); relative paths lie in `folder`. Errors are
  // std::invalid_argument with the key path: "objects[0].material: no material 'x' (...)".
  static SceneSource fromText(const std::string& text, const std::string& folder);

  // The scene file's JSON (built-in luxo and gallery are scene files too); throws for slice.
  std::string toText() const;
  std::string describe() const;  // "luxo", "scenes/orrery.json", "a dict"

  // The options' frame set up as `render` sets it up (options.scene is this scene).
  app::RenderSetup setup(app::RenderCommandOptions& options) const;

 private:
  std::string name_;  // a built-in's name or the file's path (a dict's: FOLDER/dict.json)
  bool builtin_ = false, dict_ = false;
  std::optional<scenefile::SceneDescription> description_;
};

}  // namespace motorka::python
