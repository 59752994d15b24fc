#include "render_setup.hpp"

#include "render_budget.hpp"
#include "scene/adaptive_tessellation.hpp"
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
  request.strict = options.strict;
  if (options.tessellationGiven || !file) request.tessellation = options.tessellation;
  if (options.shadowsGiven || !file) request.shadows = parseShadows(options.shadows);
  return request;
}

}  // namespace

namespace {

// Both kinds of scene: the options checked, the scene made by `make`, then set up for the frame.
template <typename MakeScene>
RenderSetup setUp(const RenderCommandOptions& options, bool file, const std::string& sceneName, MakeScene make) {
  RenderSetup setup;
  setup.size = parseSize(options.size);
  const ShadingMode shading = parseShading(options.shading);
  checkTimeAndFps(options.time, options.fps);
  setup.file = file;
  RenderCommandOptions named = options;
  named.scene = sceneName;  // the checks that name the scene name it so
  setup.request = renderRequest(named, file);
  setup.scene = make(setup.request);
  setup.renderOptions.shadowDensity = options.shadowDensity;
  setup.renderOptions.shadowMapSize = uint32_t(options.shadowMapSize);
  setup.renderOptions.coarseCasters = !options.fullCasters;
  setup.maxFlip = frameBudget(options, setup.scene);
  if (setup.maxFlip == 0 && (options.shadingGiven || !setup.file)) setup.scene.setShading(shading);
  setup.scene.camera.setAspect(float(setup.size.width) / float(setup.size.height));
  setup.scene.camera.depth = options.depth == "standard" ? DepthMode::Standard : DepthMode::Reversed;
  return setup;
}

}  // namespace

RenderSetup prepareRender(const RenderCommandOptions& options) {
  checkSceneName(options.scene);
  return setUp(options, !isBuiltinScene(options.scene), options.scene, [](const SceneRequest& r) { return makeScene(r); });
}

RenderSetup prepareRender(const RenderCommandOptions& options, const scenefile::SceneDescription& description, const std::string& file) {
  return setUp(options, true, file, [&](const SceneRequest& r) { return makeScene(r, description, file); });
}

DrawnFrame drawFrame(render::Renderer& renderer, const RenderCommandOptions& options, RenderSetup& setup, bool measureGpuTime) {
  DrawnFrame drawn;
  setup.scene.animate(0.0, options.time);
  render::RenderOptions renderOptions = setup.renderOptions;
  renderOptions.measureGpuTime = measureGpuTime;
  if (setup.maxFlip > 0) {
    budget::BudgetRenderer planner(renderer, budgetSettings(options, setup.maxFlip));
    budget::BudgetFrame frame = planner.render(setup.scene, setup.size.width, setup.size.height, renderOptions, true);
    checkBudgetMet(frame, "");
    drawn.drawnWith = budgetSummary(frame);
    drawn.image = std::move(frame.image);
  } else {
    applyTargetErrors(setup.scene, setup.size.height);
    drawn.image = renderer.render(setup.scene, setup.size.width, setup.size.height, renderOptions);
    drawn.drawnWith = frameChoices(options, setup, renderer.lastFrame().triangles);
  }
  drawn.stats = renderer.lastFrame();
  return drawn;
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
