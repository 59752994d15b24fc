#include "scene_file/gallery_scene.hpp"

#include "geometry/polygon_mesh.hpp"
#include "geometry/surfaces.hpp"
#include "scene_file/builtin_scenes.hpp"
#include "scene_file/scene_builder.hpp"
#include "scene_file/scene_reader.hpp"

#include <algorithm>
#include <glm/geometric.hpp>
#include <numbers>

namespace motorka {

FlagObject::FlagObject(FlagShape shape, double speed) : speed_(speed) { wave = FlagWave{shape, 0.0}; }

void FlagObject::animate(double, double t1) { wave->phase = speed_ * t1; }

namespace {

std::unique_ptr<Object> item(const char* name, std::shared_ptr<const Geometry> geometry, const Material& m,
                             glm::vec3 position, float scale = 1.0f) {
  auto o = std::make_unique<Object>();
  o->name = name;
  o->geometry = std::move(geometry);
  o->material = m;
  o->transform.translation = position;
  o->transform.scale = glm::vec3(scale);
  return o;
}

// Scales and centres a mesh so that its bounding box's sphere has radius `radius`.
void frame(Object& object, const MeshData& mesh, float radius) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const Vertex& v : mesh.vertices) {
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
  }
  float r = std::max(glm::length(hi - lo) / 2, 1e-12f);
  object.transform.scale = glm::vec3(radius / r);
  object.transform.translation -= (lo + hi) / 2.0f * (radius / r);
}

}  // namespace

Scene makeGalleryScene(const GalleryOptions& options) {
  static const scenefile::SceneDescription description =
      scenefile::readSceneText(scenefile::kGallerySceneJson, scenefile::kGallerySceneName, {.checkFiles = false});
  Scene scene = scenefile::buildScene(description, "", {options.tessellation});
  if (!options.texturePath.empty()) scene.find("sphere")->texture = loadTexture(options.texturePath);
  if (!options.meshPath.empty()) {
    auto mesh = PolygonMesh::load(options.meshPath);
    const Material gold = description.materials.at("gold");
    auto o = item("mesh", mesh, gold, {0.0f, 1.0f, 0.0f});
    frame(*o, mesh->data(), 0.9f);
    scene.add(std::move(o));
  }
  scene.animate(0.0, options.time);
  return scene;
}

}  // namespace motorka
