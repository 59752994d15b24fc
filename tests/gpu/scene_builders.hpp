#pragma once
// Small scenes for device tests, built from the course's surfaces.
#include "geometry/surfaces.hpp"
#include "scene/scene.hpp"

#include <numbers>

namespace motorka::test {

inline std::unique_ptr<Object> groundPlane(float halfSize, const Material& material) {
  auto ground = std::make_unique<Object>();
  ground->name = "ground";
  ground->geometry = std::make_shared<SurfaceGeometry>(std::make_shared<Plane>(), 1, 1, false);
  ground->material = material;
  ground->transform.scale = glm::vec3(halfSize);
  ground->transform.axis = {1, 0, 0};
  ground->transform.angle = -std::numbers::pi_v<float> / 2;
  ground->castsShadow = false;
  ground->planarShadowReceiver = true;
  return ground;
}

inline std::unique_ptr<Object> sphereAt(glm::vec3 centre, float radius, const Material& material, int tess = 96) {
  auto ball = std::make_unique<Object>();
  ball->name = "sphere";
  ball->geometry = std::make_shared<SurfaceGeometry>(std::make_shared<Sphere>(), tess, tess, true);
  ball->material = material;
  ball->transform.scale = glm::vec3(radius);
  ball->transform.translation = centre;
  return ball;
}

// A quad facing +z: [-1, 1]^2 scaled by `half`, centred at `centre`.
inline std::unique_ptr<Object> quadAt(glm::vec3 centre, glm::vec2 half, const Material& material) {
  auto quad = std::make_unique<Object>();
  quad->name = "quad";
  quad->geometry = std::make_shared<SurfaceGeometry>(std::make_shared<Plane>(), 1, 1, false);
  quad->material = material;
  quad->transform.scale = {half.x, half.y, 1.0f};
  quad->transform.translation = centre;
  return quad;
}

}  // namespace motorka::test
