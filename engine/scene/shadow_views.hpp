#pragma once
// The views a shadow-casting light renders its depth from, and the seed's planar shadow matrix.
// Plain GLM: the renderer uploads these, the tests check them.
#include "scene/light.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <vector>

namespace motorka {

struct ShadowMapSettings {
  float nearPlane = 0.02f;  // the lamp's focus is 0.1 from its shade's apex
  float farPlane = 100.0f;
  float coneMargin = 0.17f;  // radians added to a cone's half-angle, so the map sees its housing's rim
  float faceSlack = 1.05f;   // cube faces span 2*atan(1.05) instead of 90 degrees: PCF taps at a
                             // face's edge stay inside that face
};

// Light clip-space matrices (Vulkan conventions, reversed-Z): one for a cone light, along its axis;
// six for a point light, the cube faces +X, -X, +Y, -Y, +Z, -Z in the order the shaders pick them.
// Throws std::invalid_argument for a directional light (not supported by shadow maps).
// Built in double precision: the renderer makes them camera-relative before rounding to float.
std::vector<glm::dmat4> shadowViews(const Light& worldLight, const ShadowMapSettings& settings = {});

// A point light whose casters all lie within a cone of half-angle `maxHalfAngle` around some axis
// needs no cube: one perspective view along that axis, just wide enough to hold every point
// (world space), renders each caster once where the cube would render it into every face it
// crosses. std::nullopt where the points do not fit (or one lies on the light).
struct EnclosingView {
  glm::dmat4 viewProj;  // light clip space, reversed-Z
  double tanHalf;       // tan of half its field of view
};
std::optional<EnclosingView> enclosingView(const glm::dvec3& light, const std::vector<glm::dvec3>& points,
                                           const ShadowMapSettings& settings = {}, double maxHalfAngle = 1.0);

// The seed's planar shadow: S = (P.L) I - L P^T projects every point onto the plane P (n.x + d = 0)
// along the line from the homogeneous light position L (a point or a direction).
glm::mat4 planarShadowMatrix(const glm::vec4& plane, const glm::vec4& light);

}  // namespace motorka
