#include "scene_file/default_view.hpp"

#include "scene/morph.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

namespace motorka::scenefile {
namespace {

// Up, right and in front: the model's +x, +y and +z faces are seen.
const glm::dvec3 kDefaultViewDirection = glm::normalize(glm::dvec3(0.6, 0.5, 0.8));
constexpr int kFramingSamples = 32;

}  // namespace

Light defaultLight() {
  return {glm::vec3(0.25f), glm::vec3(0.9f), glm::vec4(glm::normalize(glm::vec3(0.5f, 1.0f, 0.8f)), 0.0f)};
}

namespace {

// The drawn geometry's world box at the scene's present pose, skins posed, added to [low, high].
void addDrawnBounds(const Scene& scene, glm::dvec3& low, glm::dvec3& high) {
  std::vector<DrawItem> draws = scene.collectDraws();
  scene.poseSkins(draws);
  for (const DrawItem& item : draws) {
    const MeshData mesh = posedMesh(item);
    for (const Vertex& v : mesh.vertices) {
      const glm::dvec3 p(item.M * glm::dvec4(glm::dvec3(v.position), 1.0));
      low = glm::min(low, p);
      high = glm::max(high, p);
    }
  }
}

}  // namespace

void frameScene(Scene& scene) {
  glm::dvec3 low(std::numeric_limits<double>::max()), high(-std::numeric_limits<double>::max());
  // Over the animation that plays (its span sampled 32 times), so that no pose leaves the view.
  const double span = scene.animationSpan();
  const int samples = span > 0.0 && std::isfinite(span) ? kFramingSamples : 0;
  for (int i = 0; i <= samples; ++i) {
    if (samples > 0) scene.animate(0.0, span * double(i) / double(samples));
    addDrawnBounds(scene, low, high);
  }
  if (samples > 0) scene.animate(0.0, 0.0);
  if (!(low.x <= high.x)) low = high = glm::dvec3(0.0);  // nothing drawn
  scene.camera.frame({low, high, kDefaultViewDirection});
}

}  // namespace motorka::scenefile
