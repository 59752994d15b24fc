#include "scene/gallery_scene.hpp"

#include "geometry/polygon_mesh.hpp"
#include "geometry/surfaces.hpp"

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
  const int N = options.tessellation;
  constexpr float pi = std::numbers::pi_v<float>;
  Scene scene;
  scene.clearColor = {0.03f, 0.03f, 0.06f, 1.0f};
  scene.camera.fov = 40.0f * pi / 180.0f;
  scene.camera.nearPlane = 0.1f;
  scene.camera.farPlane = 60.0f;
  scene.orbit = CameraOrbit{{0.0f, 0.6f, 0.0f}, 10.0f, 4.0f, 0.2f, 1.3f};
  scene.lights.push_back({glm::vec3(0.15f), glm::vec3(0.8f, 0.8f, 0.75f), glm::vec4(3.0f, 6.0f, 4.0f, 1.0f)});
  scene.lights.push_back({glm::vec3(0.05f), glm::vec3(0.25f, 0.3f, 0.4f), glm::vec4(-1.0f, 0.5f, -0.5f, 0.0f)});

  auto ground = item("ground", std::make_shared<SurfaceGeometry>(std::make_shared<Plane>(), N, N, false),
                     Material{glm::vec3(0.3f), glm::vec3(0.6f), glm::vec3(0.1f), 20.0f}, {});
  ground->transform.axis = {1, 0, 0};
  ground->transform.angle = -pi / 2;
  ground->transform.scale = glm::vec3(5.0f);
  ground->texture = makeCheckerboard(10, 10);
  scene.add(std::move(ground));

  const Material red{glm::vec3(0.1f, 0.02f, 0.02f), glm::vec3(0.7f, 0.15f, 0.1f), glm::vec3(0.5f), 40.0f};
  const Material green{glm::vec3(0.02f, 0.1f, 0.03f), glm::vec3(0.15f, 0.6f, 0.2f), glm::vec3(0.4f), 30.0f};
  const Material gold{glm::vec3(0.1f, 0.08f, 0.02f), glm::vec3(0.8f, 0.6f, 0.15f), glm::vec3(0.6f), 60.0f};
  const Material white{glm::vec3(0.1f), glm::vec3(0.8f), glm::vec3(0.3f), 20.0f};
  auto ball = item("sphere", std::make_shared<SurfaceGeometry>(std::make_shared<Sphere>(), N, N, true), red,
                   {-2.5f, 0.8f, -1.5f}, 0.8f);
  if (!options.texturePath.empty()) ball->texture = loadTexture(options.texturePath);
  scene.add(std::move(ball));
  auto torus = item("torus", std::make_shared<SurfaceGeometry>(std::make_shared<Torus>(), N, 2 * N, true), gold,
                    {0.0f, 0.5f, -2.0f}, 0.7f);
  torus->transform.axis = {1, 0, 0};
  torus->transform.angle = -pi / 2;
  scene.add(std::move(torus));
  scene.add(item("cylinder", makeClosedCylinder(N, std::max(1, N / 4)), green, {2.5f, 0.7f, -1.5f}, 0.7f));
  auto bowl = item("paraboloid", std::make_shared<SurfaceGeometry>(std::make_shared<Paraboloid>(1.0), N, N, false),
                   white, {-2.5f, 0.05f, 1.5f}, 0.8f);
  scene.add(std::move(bowl));
  auto disc = item("disc", std::make_shared<SurfaceGeometry>(std::make_shared<Disc>(), std::max(1, N / 4), N, false),
                   green, {2.5f, 0.6f, 1.5f}, 0.6f);
  disc->transform.axis = {0, 1, 0};
  disc->transform.angle = -pi / 4;
  scene.add(std::move(disc));

  FlagShape shape{2.0, 1.2, 0.12, 7.0};
  auto flagObject = std::make_unique<FlagObject>(shape, 3.0);
  flagObject->name = "flag";
  // Tessellated once at phase 0: the vertex stage moves it.
  flagObject->geometry = std::make_shared<SurfaceGeometry>(std::make_shared<Flag>(shape), N, 2 * N, false);
  flagObject->material = white;
  flagObject->texture = makeCheckerboard(8, 5);
  flagObject->transform.translation = {-1.0f, 1.6f, 1.8f};
  scene.add(std::move(flagObject));

  if (!options.meshPath.empty()) {
    auto mesh = PolygonMesh::load(options.meshPath);
    auto o = item("mesh", mesh, gold, {0.0f, 1.0f, 0.0f});
    frame(*o, mesh->data(), 0.9f);
    scene.add(std::move(o));
  }
  scene.animate(0.0, options.time);
  return scene;
}

}  // namespace motorka
