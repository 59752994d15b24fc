#include "scene/shadow_views.hpp"

#include "scene/camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <stdexcept>

namespace motorka {

std::vector<glm::mat4> shadowViews(const Light& light, const ShadowMapSettings& s) {
  if (light.position.w == 0.0f) throw std::invalid_argument("shadow maps need a point or cone light, not a directional one");
  glm::vec3 eye = glm::vec3(light.position) / light.position.w;
  if (light.hasCone()) {
    float half = std::acos(std::clamp(light.coneCos, -1.0f, 1.0f)) + s.coneMargin;
    if (half >= 1.5f) throw std::invalid_argument("a cone light's shadow map needs a cone narrower than 76 degrees");
    glm::vec3 up = std::abs(light.coneAxis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    return {perspectiveVulkan(2 * half, 1.0f, s.nearPlane, s.farPlane, DepthMode::Reversed) *
            lookAtView(eye, eye + light.coneAxis, up)};
  }
  const glm::mat4 P = perspectiveVulkan(2 * std::atan(s.faceSlack), 1.0f, s.nearPlane, s.farPlane, DepthMode::Reversed);
  const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<glm::mat4> views;
  for (const glm::vec3& axis : axes) {
    glm::vec3 up = std::abs(axis.y) > 0.5f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    views.push_back(P * lookAtView(eye, eye + axis, up));
  }
  return views;
}

glm::mat4 planarShadowMatrix(const glm::vec4& plane, const glm::vec4& L) {
  float dot = glm::dot(plane, L);
  glm::mat4 S(0.0f);
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) S[c][r] = (c == r ? dot : 0.0f) - L[r] * plane[c];
  }
  return S;
}

}  // namespace motorka
