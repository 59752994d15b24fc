#include "scene/transform.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace motorka {
namespace {

glm::mat4 rotation(const glm::vec3& axis, float angle) {
  if (glm::length(axis) == 0.0f || angle == 0.0f) return glm::mat4(1.0f);
  return glm::rotate(glm::mat4(1.0f), angle, glm::normalize(axis));
}

}  // namespace

glm::mat4 Transform::matrix() const {
  return glm::translate(glm::mat4(1.0f), translation) * rotation(axis, angle) * glm::scale(glm::mat4(1.0f), scale);
}

glm::mat4 Transform::inverse() const {
  // The inverse of a rotation is its transpose; a zero scale has no inverse and gives infinity,
  // which the caller must not ask for (the scene refuses zero scales until the cofactor path).
  return glm::scale(glm::mat4(1.0f), 1.0f / scale) * glm::transpose(rotation(axis, angle)) *
         glm::translate(glm::mat4(1.0f), -translation);
}

}  // namespace motorka
