#pragma once
// An object's own transformation: scale, rotation by an angle about an axis, translation.
// The seed writes row vectors, M = S*R*T; with GLM's column vectors the same map is M = T*R*S,
// and Minv = S^-1 * R^-1 * T^-1 is composed from the inverse factors, never by inverting M.
// A pivot moves the centre of scaling and rotation: M = T * T(pivot) * R * S * T(-pivot).
// Both are built in double precision: deep trees compose many of them, and M * Minv stays I to
// about 1e-12; the renderer rounds to float once, at upload.
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace motorka {

struct Transform {
  glm::vec3 scale{1.0f};
  glm::vec3 axis{0.0f, 0.0f, 1.0f};  // need not be unit length; a zero axis means no rotation
  float angle = 0.0f;                // radians, counter-clockwise about `axis`
  glm::dvec3 translation{0.0};  // double: objects far from the origin stay where they are put
  glm::dvec3 pivot{0.0};        // the point (in the object's own frame) that S and R keep fixed

  glm::dmat4 matrix() const;
  glm::dmat4 inverse() const;
  // The rotation a quaternion (w, x, y, z; normalized here) says, as axis and angle.
  void setRotation(const glm::dquat& q);
};

// The matrix normals go through: sign(det) * cofactor of M's upper 3x3. It is the inverse transpose
// times |det| (the length does not matter: normals are normalized), it keeps outward normals outward
// under a mirroring (negative determinant), and it exists for a zero scale, where the inverse does
// not: a sphere flattened to a disc gets the disc's normals.
glm::dmat3 normalMatrix(const glm::dmat4& M);

// True when M mirrors (negative determinant): its triangles' winding flips on screen.
bool mirrors(const glm::dmat4& M);

}  // namespace motorka
