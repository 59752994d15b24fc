#include "scene_file/default_view.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

namespace motorka::scenefile {
namespace {

// Up, right and in front: the model's +x, +y and +z faces are seen.
const glm::dvec3 kDefaultViewDirection = glm::normalize(glm::dvec3(0.6, 0.5, 0.8));

}  // namespace

Light defaultLight() {
  return {glm::vec3(0.25f), glm::vec3(0.9f), glm::vec4(glm::normalize(glm::vec3(0.5f, 1.0f, 0.8f)), 0.0f)};
}

void frameScene(Scene& scene) {
  glm::dvec3 low(std::numeric_limits<double>::max()), high(-std::numeric_limits<double>::max());
  for (const DrawItem& item : scene.collectDraws()) {
    for (const Vertex& v : item.geometry->mesh().vertices) {
      const glm::dvec3 p(item.M * glm::dvec4(glm::dvec3(v.position), 1.0));
      low = glm::min(low, p);
      high = glm::max(high, p);
    }
  }
  if (!(low.x <= high.x)) low = high = glm::dvec3(0.0);  // nothing drawn
  const glm::dvec3 centre = (low + high) * 0.5;
  const double radius = std::max(glm::length(high - low) * 0.5, 1e-6);
  const double distance = radius / std::sin(double(scene.camera.fov) * 0.5) * 1.05;
  scene.camera.lookat = centre;
  scene.camera.eye = centre + kDefaultViewDirection * distance;
  scene.camera.up = {0.0f, 1.0f, 0.0f};
  scene.camera.nearPlane = float(std::max(distance - radius * 1.5, distance * 1e-3));
  scene.camera.farPlane = float(distance + radius * 1.5);
}

}  // namespace motorka::scenefile
