#pragma once
// The shading formulas of SEED.md section 4 on the CPU, in double precision: the same sums the
// shaders make, for tests and the reference renderer to compare against.
#include "scene/light.hpp"
#include "scene/material.hpp"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <cmath>
#include <span>

namespace motorka {

// wLight = Lpos.xyz * wPos.w - wPos.xyz * Lpos.w with wPos.w = 1.
inline glm::dvec3 lightVector(const Light& light, const glm::dvec3& worldPos) {
  return glm::dvec3(light.position) - worldPos * double(light.position.w);
}

// N and V unit length; returns the radiance sum over the lights (before any clamping to [0, 1]).
inline glm::dvec3 blinnPhong(const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& worldPos,
                             const Material& m, std::span<const Light> lights) {
  glm::dvec3 radiance(0.0);
  for (const Light& light : lights) {
    glm::dvec3 L = glm::normalize(lightVector(light, worldPos));
    glm::dvec3 H = glm::normalize(L + V);
    double cost = std::max(glm::dot(N, L), 0.0);
    double cosd = std::max(glm::dot(N, H), 0.0);
    radiance += glm::dvec3(m.ka) * glm::dvec3(light.La) +
                (glm::dvec3(m.kd) * cost + glm::dvec3(m.ks) * std::pow(cosd, double(m.shininess))) *
                    glm::dvec3(light.Le);
  }
  return radiance;
}

}  // namespace motorka
