#pragma once
// The course's shading formulas (docs/course.md, "Shading") on the CPU, in double precision: the same sums the
// shaders make (shaders_glsl/lighting.glsl), for tests and the reference renderer.
#include "scene/light.hpp"
#include "scene/material.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <span>

namespace motorka {

// The course's three modes, and glTF's metallic-roughness BRDF per pixel (scene/metal_rough.hpp).
enum class ShadingMode { Gouraud, Phong, Npr, Pbr };
inline constexpr ShadingMode kShadingModes[] = {ShadingMode::Gouraud, ShadingMode::Phong, ShadingMode::Npr, ShadingMode::Pbr};

// "gouraud", "phong", "npr", "pbr": the command line's and the scene file's names.
inline const char* shadingModeName(ShadingMode mode) {
  switch (mode) {
    case ShadingMode::Gouraud: return "gouraud";
    case ShadingMode::Npr: return "npr";
    case ShadingMode::Pbr: return "pbr";
    case ShadingMode::Phong: break;
  }
  return "phong";
}

// wLight = Lpos.xyz * wPos.w - wPos.xyz * Lpos.w with wPos.w = 1.
inline glm::dvec3 lightVector(const Light& light, const glm::dvec3& worldPos) {
  return glm::dvec3(light.position) - worldPos * double(light.position.w);
}

// The lamp's angle test: does the light's Le reach `worldPos`? Always, without a cone.
inline bool insideCone(const Light& light, const glm::dvec3& worldPos) {
  if (!light.testsCone() || light.position.w == 0.0f) return true;
  glm::dvec3 toPoint = worldPos - glm::dvec3(light.position);
  double length = glm::length(toPoint);
  if (length == 0.0) return true;  // at the light itself
  return glm::dot(toPoint / length, glm::dvec3(light.coneAxis)) >= double(light.coneCos);
}

// Does light i's Le reach a point with normal N? Its angle test, or, on its housing (coneExempt bit
// i set), whether the point faces it: the inside of the lamp's shade is lit, the outside is not.
inline bool lightReaches(const Light& light, const glm::dvec3& worldPos, const glm::dvec3& N, bool housing) {
  if (housing) return glm::dot(N, lightVector(light, worldPos)) > 0.0;
  return insideCone(light, worldPos);
}

// Blinn-Phong summed over the lights: L = sum ka*La + (kd*max(N.L,0) + ks*max(N.H,0)^s)*Le, with
// Le only where the light reaches. N and V unit length; texColor multiplies ka and kd, as the
// course's textured shaders do, and the specular term by the material's specularTint. Where
// L + V = 0, H is 0 (no highlight) rather than NaN.
inline glm::dvec3 blinnPhong(const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& worldPos, const Material& m,
                             std::span<const Light> lights, unsigned coneExempt = 0,
                             glm::dvec3 texColor = glm::dvec3(1.0)) {
  glm::dvec3 radiance(0.0);
  const glm::dvec3 specular = glm::dvec3(m.ks) * glm::mix(glm::dvec3(1.0), texColor, double(m.specularTint));
  for (size_t i = 0; i < lights.size(); ++i) {
    const Light& light = lights[i];
    radiance += glm::dvec3(m.ka) * texColor * glm::dvec3(light.La);
    glm::dvec3 toLight = lightVector(light, worldPos);
    // A point light lying on the surface has no direction there: it adds no Le (not NaN).
    if (glm::dot(toLight, toLight) == 0.0 || !lightReaches(light, worldPos, N, (coneExempt & (1u << i)) != 0)) continue;
    glm::dvec3 L = glm::normalize(toLight);
    glm::dvec3 halfway = L + V;
    double length = glm::length(halfway);
    glm::dvec3 H = length > 0 ? halfway / length : glm::dvec3(0.0);
    double cost = std::max(glm::dot(N, L), 0.0);
    double cosd = std::max(glm::dot(N, H), 0.0);
    radiance += (glm::dvec3(m.kd) * texColor * cost + specular * std::pow(cosd, double(m.shininess))) *
                glm::dvec3(light.Le);
  }
  return radiance;
}

// The course's toon shading (NPR): black where |N.V| < 0.2 (the silhouette); else (kd +
// specularTint * ks) * texColor,
// at full strength where some light whose Le is not zero reaches the point (its angle test or
// housing rule, and not shadowed: such a light arrives here with Le = 0) with N.L > 0.5, at half
// strength elsewhere. No ambient term, as in the shaders.
inline glm::dvec3 toon(const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& worldPos, const Material& m,
                       std::span<const Light> lights, unsigned coneExempt = 0, glm::dvec3 texColor = glm::dvec3(1.0)) {
  if (std::abs(glm::dot(N, V)) < 0.2) return glm::dvec3(0.0);
  bool lit = false;
  for (size_t i = 0; i < lights.size() && !lit; ++i) {
    const Light& light = lights[i];
    if (light.Le.r <= 0.0f && light.Le.g <= 0.0f && light.Le.b <= 0.0f) continue;
    glm::dvec3 toLight = lightVector(light, worldPos);
    if (glm::dot(toLight, toLight) == 0.0) continue;
    lit = glm::dot(N, glm::normalize(toLight)) > 0.5 && lightReaches(light, worldPos, N, (coneExempt & (1u << i)) != 0);
  }
  return (lit ? 1.0 : 0.5) * (glm::dvec3(m.kd) + double(m.specularTint) * glm::dvec3(m.ks)) * texColor;
}

}  // namespace motorka
