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
  // How much of ks the texture's colour tints, 0 to 1: a metal's highlight has its base colour
  // (glTF's metallic factor); 0 is the course's rule, the texture multiplies ka and kd alone. NPR
  // draws kd + specularTint * ks: a metal's toon colour is its base colour too.
  float specularTint = 0.0f;
  bool operator==(const Material&) const = default;
};

}  // namespace motorka
