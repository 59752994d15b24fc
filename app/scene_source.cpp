#include "scene_source.hpp"

#include "scene_file/gallery_scene.hpp"
#include "scene_file/scene_builder.hpp"
#include "scene_file/scene_reader.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace motorka::app {

bool isBuiltinScene(const std::string& scene) { return scene == "luxo" || scene == "gallery" || scene == "slice"; }

void checkSceneName(const std::string& scene) {
  if (isBuiltinScene(scene)) return;
  std::error_code ec;
  if (!std::filesystem::exists(scene, ec)) {
    throw std::invalid_argument("unknown scene '" + scene + "' (luxo, gallery, slice, a scene file such as scenes/luxo.json, a glTF file or an OBJ)");
  }
}

std::string sceneStem(const std::string& scene) {
  return isBuiltinScene(scene) ? scene : std::filesystem::path(scene).stem().string();
}

void overrideShadows(Scene& scene, const scenefile::SceneDescription& description, ShadowTechnique technique) {
  for (size_t i = 0; i < description.lights.size() && i < scene.lights.size(); ++i) {
    if (description.lights[i].shadow == ShadowTechnique::None) continue;
    // A directional light has no shadow map (see shadow_views.hpp): it keeps planar shadows then.
    const bool directional = description.lights[i].position.w == 0.0;
    scene.lights[i].shadow = technique == ShadowTechnique::Map && directional ? ShadowTechnique::Planar : technique;
  }
}

Scene makeScene(const SceneRequest& r, const scenefile::SceneDescription& description, const std::string& file) {
  Scene scene = scenefile::buildScene(description, std::filesystem::path(file).parent_path().string(), {r.tessellation, r.animation, std::nullopt, r.strict});
  if (r.shadows && !description.gltf.empty()) {
    // A glTF light has no technique of its own: --shadows gives every one the technique asked for.
    for (Light& light : scene.lights) {
      const bool directional = light.mount.object ? light.mount.localPosition.w == 0.0f : light.position.w == 0.0f;
      light.shadow = *r.shadows == ShadowTechnique::Map && directional ? ShadowTechnique::Planar : *r.shadows;
    }
  } else if (r.shadows) {
    overrideShadows(scene, description, *r.shadows);
  }
  return scene;
}

Scene makeScene(const SceneRequest& r) {
  const int n = r.tessellation.value_or(32);
  if (r.scene == "luxo") {
    LuxoOptions luxo{n, 0.0, r.shadows.value_or(ShadowTechnique::Map), r.lampShadow, r.glass};
    return makeLuxoScene(luxo);
  }
  if (r.scene == "gallery") return makeGalleryScene({n, 0.0, r.mesh, r.texture});
  if (r.scene == "slice") return makeSliceScene(n);
  return makeScene(r, scenefile::readSceneFile(r.scene), r.scene);
}

SceneRequest WatchedScene::request(const SceneChoices& c) const {
  SceneRequest r;
  r.scene = name;
  if (c.tessellation || !file) r.tessellation = c.tessellation.value_or(c.builtinTessellation);
  r.shadows = file ? c.shadows : std::optional(c.shadows.value_or(ShadowTechnique::Map));
  if (name == "luxo") r.lampShadow = c.lampShadow, r.glass = c.glass;
  r.animation = animation;
  return r;
}

Scene WatchedScene::build(const SceneChoices& c) const {
  Scene scene = file ? makeScene(request(c), description, name) : makeScene(request(c));
  if (c.targetError) {
    for (auto& root : scene.objects) root->forEach([&](Object& o) { if (o.geometry) o.targetError = *c.targetError; });
  }
  return scene;
}

bool WatchedScene::reloadIfChanged(const SceneChoices& c, Scene& scene) {
  auto now = std::chrono::steady_clock::now();
  if (!file || now - lastCheck < std::chrono::milliseconds(250)) return false;
  lastCheck = now;
  std::error_code ec;
  auto time = std::filesystem::last_write_time(name, ec);
  uintmax_t size = ec ? 0 : std::filesystem::file_size(name, ec);
  if (ec || (time == modified && size == bytes)) return false;
  modified = time;
  bytes = size;
  try {
    scenefile::SceneDescription next = scenefile::readSceneFile(name);
    Scene built = makeScene(request(c), next, name);
    description = std::move(next);
    scene = std::move(built);
    error.clear();
    std::printf("motorka: reloaded %s\n", name.c_str());
    std::fflush(stdout);
    return true;
  } catch (const std::exception& e) {
    error = e.what();
    std::fprintf(stderr, "%s (keeping the last good scene)\n", error.c_str());
    return false;
  }
}

}  // namespace motorka::app
