// The foundation slice scene: a sphere over a plane, one light.
#include "geometry/surfaces.hpp"
#include "scene/scene.hpp"

#include <numbers>

namespace motorka {

Scene makeSliceScene(int tessellation) {
  Scene scene;
  scene.clearColor = {0.05f, 0.05f, 0.08f, 1.0f};
  scene.camera.eye = {0.0f, 3.0f, 7.0f};
  scene.camera.lookat = {0.0f, 0.6f, 0.0f};
  scene.camera.fov = 40.0f * std::numbers::pi_v<float> / 180.0f;
  scene.camera.nearPlane = 0.5f;
  scene.camera.farPlane = 50.0f;
  scene.lights.push_back({glm::vec3(0.2f), glm::vec3(0.8f), glm::vec4(4.0f, 6.0f, 5.0f, 1.0f)});

  auto ground = std::make_unique<Object>();
  ground->name = "ground";
  ground->geometry = std::make_shared<SurfaceGeometry>(std::make_shared<Plane>(), 1, 1, false);
  ground->material = {glm::vec3(0.25f, 0.35f, 0.25f), glm::vec3(0.3f, 0.45f, 0.3f), glm::vec3(0.1f), 10.0f};
  ground->transform.scale = glm::vec3(2.5f);  // [-2.5, 2.5]^2
  ground->transform.axis = {1.0f, 0.0f, 0.0f};
  ground->transform.angle = -std::numbers::pi_v<float> / 2;  // the plane's +z normal becomes +y
  scene.add(std::move(ground));

  auto ball = std::make_unique<Object>();
  ball->name = "sphere";
  ball->geometry = std::make_shared<SurfaceGeometry>(std::make_shared<Sphere>(), tessellation, tessellation, true);
  ball->material = {glm::vec3(0.3f, 0.12f, 0.08f), glm::vec3(0.6f, 0.25f, 0.15f), glm::vec3(0.3f), 30.0f};
  ball->transform.translation = {0.0f, 1.0f, 0.0f};
  scene.add(std::move(ball));
  return scene;
}

Scene makeHighlightSphereScene(int tessellation) {
  Scene scene;
  scene.clearColor = {0.02f, 0.02f, 0.03f, 1.0f};
  scene.camera.eye = {0.0f, 0.4f, 3.2f};
  scene.camera.lookat = {0.0f, 0.0f, 0.0f};
  scene.camera.fov = 40.0f * std::numbers::pi_v<float> / 180.0f;
  scene.camera.nearPlane = 0.1f;
  scene.camera.farPlane = 20.0f;
  scene.lights.push_back({glm::vec3(0.1f), glm::vec3(0.9f), glm::vec4(2.0f, 3.0f, 4.0f, 1.0f)});
  auto ball = std::make_unique<Object>();
  ball->name = "sphere";
  ball->geometry = std::make_shared<SurfaceGeometry>(std::make_shared<Sphere>(), tessellation, tessellation, true);
  // Mostly specular, so the highlight's peak (ks Le = 0.63 over a diffuse 0.2) shows what Gouraud loses.
  ball->material = {glm::vec3(0.05f), glm::vec3(0.22f, 0.2f, 0.18f), glm::vec3(0.7f), 60.0f};
  scene.add(std::move(ball));
  return scene;
}

}  // namespace motorka
