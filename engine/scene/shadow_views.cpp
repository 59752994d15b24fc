#include "scene/shadow_views.hpp"

#include "scene/camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <stdexcept>

namespace motorka {

std::vector<glm::dmat4> shadowViews(const Light& light, const ShadowMapSettings& s) {
  if (light.position.w == 0.0f) throw std::invalid_argument("shadow maps need a point or cone light, not a directional one");
  glm::dvec3 eye = glm::dvec3(light.position) / double(light.position.w);
  if (light.hasCone()) {
    float half = std::acos(std::clamp(light.coneCos, -1.0f, 1.0f)) + s.coneMargin;
    if (half >= 1.5f) throw std::invalid_argument("a cone light's shadow map needs a cone narrower than 76 degrees");
    glm::dvec3 up = std::abs(light.coneAxis.y) < 0.9f ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    return {glm::dmat4(perspectiveVulkan(2 * half, 1.0f, s.nearPlane, s.farPlane, DepthMode::Reversed)) *
            lookAtView(eye, eye + glm::dvec3(light.coneAxis), up)};
  }
  const glm::dmat4 P(perspectiveVulkan(2 * std::atan(s.faceSlack), 1.0f, s.nearPlane, s.farPlane, DepthMode::Reversed));
  const glm::dvec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<glm::dmat4> views;
  for (const glm::dvec3& axis : axes) {
    glm::dvec3 up = std::abs(axis.y) > 0.5 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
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
