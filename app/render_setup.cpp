#include "render_setup.hpp"

#include "render_budget.hpp"
#include "scene_file/gltf_loader.hpp"
#include "scene_file/obj_scene.hpp"

#include <stdexcept>

namespace motorka::app {
namespace {

ShadowTechnique parseShadows(const std::string& text) {
  if (text == "none") return ShadowTechnique::None;
  if (text == "planar") return ShadowTechnique::Planar;
  if (text == "map") return ShadowTechnique::Map;
  throw std::invalid_argument("shadows '" + text + "' is not none, planar or map");
}

// The scene the options ask for, every option checked against the scene it applies to.
SceneRequest renderRequest(const RenderCommandOptions& options, bool file) {
  const bool luxoOnly = options.glass || options.lampShadow != "cone";
  if (luxoOnly && options.scene != "luxo") throw std::invalid_argument("--lamp-shadow and --glass are for --scene luxo");
  if (options.shadowsGiven && !file && options.scene != "luxo") {
    throw std::invalid_argument("--shadows is for --scene luxo and scene files");
  }
  if ((!options.mesh.empty() || !options.texture.empty()) && options.scene != "gallery") {
    throw std::invalid_argument("--mesh and --texture are shown by --scene gallery");
  }
  SceneRequest request{options.scene, std::nullopt, std::nullopt, options.lampShadow == "map" ? LampShadow::Map : LampShadow::Cone,
                       options.glass, options.mesh, options.texture};
  if (!options.animation.empty() && !file) throw std::invalid_argument("--animation is for glTF files and the scene files that include them");
  request.animation = options.animation;
  if (options.tessellationGiven || !file) request.tessellation = options.tessellation;
  if (options.shadowsGiven || !file) request.shadows = parseShadows(options.shadows);
  return request;
}

}  // namespace

RenderSetup prepareRender(const RenderCommandOptions& options) {
  RenderSetup setup;
  setup.size = parseSize(options.size);
  const ShadingMode shading = parseShading(options.shading);
  checkTimeAndFps(options.time, options.fps);
  checkSceneName(options.scene);
  setup.file = !isBuiltinScene(options.scene);
  setup.request = renderRequest(options, setup.file);
  setup.scene = makeScene(setup.request);
  setup.renderOptions.shadowDensity = options.shadowDensity;
  setup.renderOptions.shadowMapSize = uint32_t(options.shadowMapSize);
  setup.renderOptions.coarseCasters = !options.fullCasters;
  setup.maxFlip = frameBudget(options, setup.scene);
  if (setup.maxFlip == 0 && (options.shadingGiven || !setup.file)) setup.scene.setShading(shading);
  setup.scene.camera.aspect = float(setup.size.width) / float(setup.size.height);
  setup.scene.camera.depth = options.depth == "standard" ? DepthMode::Standard : DepthMode::Reversed;
  return setup;
}

std::string frameChoices(const RenderCommandOptions& options, const RenderSetup& setup, size_t triangles) {
  std::string n = setup.request.tessellation             ? "N = " + std::to_string(*setup.request.tessellation)
                  : scenefile::isGltfPath(options.scene) ? "the glTF's meshes"
                  : scenefile::isObjPath(options.scene)  ? "the OBJ's mesh"
                                                         : "the file's N";
  return std::string(setup.file && !options.shadingGiven ? "the file's shading" : options.shading) + ", " + n + ", " +
         std::to_string(triangles) + " triangles";
}

}  // namespace motorka::app
