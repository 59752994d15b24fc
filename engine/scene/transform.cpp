#include "scene/transform.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace motorka {
namespace {

glm::dmat4 rotation(const glm::vec3& axis, float angle) {
  glm::dvec3 a(axis);
  if (glm::length(a) == 0.0 || angle == 0.0f) return glm::dmat4(1.0);
  return glm::rotate(glm::dmat4(1.0), double(angle), glm::normalize(a));
}

}  // namespace

glm::dmat4 Transform::matrix() const {
  // T(translation + pivot) * R * S * T(-pivot), written out: every product with the identity's
  // zeros and ones is exact, so this is that product to the bit, at a tenth of its arithmetic
  // (it runs for every object of every frame).
  const glm::dmat4 R = rotation(axis, angle);
  glm::dmat4 M(1.0);
  for (int c = 0; c < 3; ++c) M[c] = R[c] * double(scale[c]);
  const glm::dvec4 moved(translation + pivot, 1.0);
  M[3] = M[0] * -pivot.x + M[1] * -pivot.y + M[2] * -pivot.z + moved;
  return M;
}

glm::dmat4 Transform::inverse() const {
  // T(pivot) * S^-1 * R^T * T(-(translation + pivot)), written out as matrix() is: the inverse of
  // a rotation is its transpose. A zero scale has no inverse and gives infinity, which the caller
  // must not ask for (the scene refuses zero scales until the cofactor path).
  const glm::dmat4 R = rotation(axis, angle);
  const glm::dvec3 inverseScale = 1.0 / glm::dvec3(scale);
  glm::dmat4 Minv(1.0);
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) Minv[c][r] = R[r][c] * inverseScale[r];  // (S^-1 R^T)[c][r]
  }
  const glm::dvec3 moved = -(translation + pivot);
  for (int r = 0; r < 3; ++r) Minv[3][r] = Minv[0][r] * moved.x + Minv[1][r] * moved.y + Minv[2][r] * moved.z + pivot[r];
  return Minv;
}

void Transform::setRotation(const glm::dquat& rotation) {
  const double length = glm::length(rotation);
  glm::dquat q = length > 0 && std::isfinite(length) ? rotation / length : glm::dquat(1.0, 0.0, 0.0, 0.0);
  if (q.w < 0) q = -q;
  const glm::dvec3 v(q.x, q.y, q.z);
  const double sinHalf = glm::length(v);
  if (sinHalf > 1e-12) {
    axis = glm::vec3(v / sinHalf);
    angle = float(2.0 * std::atan2(sinHalf, q.w));
  } else {
    axis = {0.0f, 0.0f, 1.0f};
    angle = 0.0f;
  }
}

glm::dmat3 normalMatrix(const glm::dmat4& M) {
  glm::dvec3 c0(M[0]), c1(M[1]), c2(M[2]);
  glm::dmat3 cofactor(glm::cross(c1, c2), glm::cross(c2, c0), glm::cross(c0, c1));
  return mirrors(M) ? -cofactor : cofactor;
}

bool mirrors(const glm::dmat4& M) { return glm::determinant(glm::dmat3(M)) < 0.0; }

}  // namespace motorka
