#include "scene_source.hpp"

#include "scene_file/gallery_scene.hpp"
#include "scene_file/scene_builder.hpp"
#include "scene_file/scene_reader.hpp"

#include <filesystem>
#include <stdexcept>

namespace motorka::app {

bool isBuiltinScene(const std::string& scene) { return scene == "luxo" || scene == "gallery" || scene == "slice"; }

void checkSceneName(const std::string& scene) {
  if (isBuiltinScene(scene)) return;
  std::error_code ec;
  if (!std::filesystem::exists(scene, ec)) {
    throw std::invalid_argument("unknown scene '" + scene + "' (luxo, gallery, slice, a scene file such as scenes/luxo.json or a glTF file)");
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
  Scene scene = scenefile::buildScene(description, std::filesystem::path(file).parent_path().string(), {r.tessellation});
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

}  // namespace motorka::app
