#pragma once
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace motorka {

// A light as the course has it: ambient La, emitted Le and a homogeneous world position
// (w = 1: point light at xyz; w = 0: directional light from direction xyz).
struct Light {
  glm::vec3 La{0.0f};
  glm::vec3 Le{1.0f};
  glm::vec4 position{0.0f, 0.0f, 1.0f, 0.0f};
};

}  // namespace motorka
