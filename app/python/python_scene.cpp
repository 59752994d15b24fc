#include "python_scene.hpp"

#include "scene_file/builtin_scenes.hpp"
#include "scene_file/scene_file_error.hpp"
#include "scene_file/scene_reader.hpp"
#include "scene_file/scene_writer.hpp"
#include "scene_source.hpp"

#include <filesystem>
#include <stdexcept>

namespace motorka::python {

SceneSource SceneSource::builtin(const std::string& name) {
  if (!app::isBuiltinScene(name)) throw std::invalid_argument("'" + name + "' is not a built-in scene (luxo, gallery, slice)");
  SceneSource s;
  s.name_ = name;
  s.builtin_ = true;
  return s;
}

SceneSource SceneSource::load(const std::string& path) {
  app::checkSceneName(path);
  if (app::isBuiltinScene(path)) return builtin(path);
  SceneSource s;
  s.name_ = path;
  s.description_ = scenefile::readSceneFile(path);
  return s;
}

SceneSource SceneSource::fromText(const std::string& text, const std::string& folder) {
  SceneSource s;
  s.name_ = (std::filesystem::path(folder.empty() ? "." : folder) / "dict.json").string();
  s.dict_ = true;
  try {
    s.description_ = scenefile::readSceneText(text, s.name_);
  } catch (const scenefile::SceneFileError& e) {
    // The dict has no lines of its own (json.dumps wrote them): its key path says where.
    throw std::invalid_argument(e.path.empty() ? e.message : e.path + ": " + e.message);
  }
  return s;
}

std::string SceneSource::toText() const {
  if (builtin_) {
    if (name_ == "luxo") return scenefile::kLuxoSceneJson;
    if (name_ == "gallery") return scenefile::kGallerySceneJson;
    throw std::invalid_argument("the slice scene is built in code, not from a scene file: it has no dict");
  }
  return scenefile::writeSceneText(*description_);
}

std::string SceneSource::describe() const { return dict_ ? "a dict" : name_; }

app::RenderSetup SceneSource::setup(app::RenderCommandOptions& options) const {
  options.scene = name_;
  if (builtin_) return app::prepareRender(options);
  try {
    return app::prepareRender(options, *description_, name_);
  } catch (const scenefile::SceneFileError& e) {
    if (!dict_) throw;
    throw std::invalid_argument(e.path.empty() ? e.message : e.path + ": " + e.message);
  }
}

}  // namespace motorka::python
