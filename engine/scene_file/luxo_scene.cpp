#include "scene_file/luxo_scene.hpp"

#include "scene_file/builtin_scenes.hpp"
#include "scene_file/scene_builder.hpp"
#include "scene_file/scene_reader.hpp"

namespace motorka {

Scene makeLuxoScene(const LuxoOptions& options) {
  // Read once: the compiled-in file cannot change while motorka runs.
  static const scenefile::SceneDescription description =
      scenefile::readSceneText(scenefile::kLuxoSceneJson, scenefile::kLuxoSceneName, {.checkFiles = false});
  Scene scene = scenefile::buildScene(description, "", {options.tessellation});
  scene.lights.at(luxo::kSecondLight).shadow = options.shadows;
  if (options.lampShadow == LampShadow::Map) {
    // The shade's geometry blocks the light instead of the angle test; the cone only frames the map.
    Light& lamp = scene.lights.at(luxo::kLampLight);
    lamp.coneTest = false;
    lamp.shadow = ShadowTechnique::Map;
    lamp.mount.housing = nullptr;
  }
  scene.find(luxo::kGlass)->visible = options.glass;
  scene.animate(0.0, options.time);
  return scene;
}

}  // namespace motorka
