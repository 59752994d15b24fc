#include "reference/ray.hpp"

#include <cmath>
#include <glm/mat4x4.hpp>

namespace motorka::reference {

Ray pixelRay(const Camera& camera, uint32_t width, uint32_t height, double x, double y) {
  // The same basis as lookAtView (its rows), including its fallback for a parallel up vector.
  glm::dmat4 V(lookAtView(camera.eye, camera.lookat, camera.up));
  glm::dvec3 u(V[0][0], V[1][0], V[2][0]), v(V[0][1], V[1][1], V[2][1]), w(V[0][2], V[1][2], V[2][2]);
  double tanHalf = std::tan(double(camera.fov) / 2.0);
  double ndcX = 2.0 * (x + 0.5) / width - 1.0;
  double ndcY = 2.0 * (y + 0.5) / height - 1.0;  // Vulkan: +y is down
  glm::dvec3 dir = ndcX * tanHalf * double(camera.aspect) * u - ndcY * tanHalf * v - w;
  return {glm::dvec3(camera.eye), dir};
}

}  // namespace motorka::reference
