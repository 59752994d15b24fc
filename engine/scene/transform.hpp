#pragma once
// An object's own transformation: scale, rotation by an angle about an axis, translation.
// The seed writes row vectors, M = S*R*T; with GLM's column vectors the same map is M = T*R*S,
// and Minv = S^-1 * R^-1 * T^-1 is composed from the inverse factors, never by inverting M.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace motorka {

struct Transform {
  glm::vec3 scale{1.0f};
  glm::vec3 axis{0.0f, 0.0f, 1.0f};  // need not be unit length; a zero axis means no rotation
  float angle = 0.0f;                // radians, counter-clockwise about `axis`
  glm::vec3 translation{0.0f};

  glm::mat4 matrix() const;
  glm::mat4 inverse() const;
};

}  // namespace motorka
