#pragma once
#include <glm/vec3.hpp>

namespace motorka {

// The course's diffuse-specular material: L = ka*La + (kd*cos(theta) + ks*cos(delta)^shininess)*Le.
struct Material {
  glm::vec3 ka{0.1f};
  glm::vec3 kd{0.5f};
  glm::vec3 ks{0.0f};
  float shininess = 1.0f;
  float alpha = 1.0f;  // 1: opaque
  bool operator==(const Material&) const = default;
};

}  // namespace motorka
