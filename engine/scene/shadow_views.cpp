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

std::optional<EnclosingView> enclosingView(const glm::dvec3& light, const std::vector<glm::dvec3>& points,
                                           const ShadowMapSettings& s, double maxHalfAngle) {
  if (points.empty()) return std::nullopt;
  glm::dvec3 axis(0.0);
  for (const glm::dvec3& p : points) {
    double d = glm::length(p - light);
    if (!(d > 1e-9)) return std::nullopt;
    axis += (p - light) / d;
  }
  if (!(glm::length(axis) > 1e-9)) return std::nullopt;  // points all around the light
  axis = glm::normalize(axis);
  double half = 0.0;
  for (const glm::dvec3& p : points) half = std::max(half, std::acos(std::clamp(glm::dot(glm::normalize(p - light), axis), -1.0, 1.0)));
  half += 0.02;  // a margin: the PCF taps at the rim stay on the map
  if (!(half <= maxHalfAngle)) return std::nullopt;
  glm::dvec3 up = std::abs(axis.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
  glm::dmat4 P(perspectiveVulkan(float(2 * half), 1.0f, s.nearPlane, s.farPlane, DepthMode::Reversed));
  return EnclosingView{P * lookAtView(light, light + axis, up), 1.0 / double(P[0][0])};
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
