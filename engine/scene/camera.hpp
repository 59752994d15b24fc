#pragma once
// The course's camera (docs/course.md, "Transformations and the camera") with Vulkan's conventions: column vectors (M * v),
// clip space y down and depth 0..1. Reversed-Z by default: near maps to depth 1, far to 0, which
// keeps float depth's relative precision near 2^-24 at every distance.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <limits>
#include <optional>

namespace motorka {

enum class DepthMode { Standard, Reversed };

// A model's box that the camera keeps whole in view from a direction (a model file without a
// camera): setAspect places the eye again for each aspect ratio.
struct Framing {
  glm::dvec3 low{0.0}, high{0.0};        // world space
  glm::dvec3 direction{0.0, 0.0, 1.0};   // unit, from the box's centre toward the eye
};

struct Camera {
  // Positions in double: a camera far from the origin (1e5) still sits exactly where it is put.
  glm::dvec3 eye{0.0, 0.0, 5.0};
  glm::dvec3 lookat{0.0};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov = 0.785398163f;  // vertical field of view, radians
  float aspect = 1.0f;       // width / height
  float nearPlane = 0.1f;    // the seed's fp
  float farPlane = 100.0f;   // the seed's bp; +infinity for an infinite far plane
  DepthMode depth = DepthMode::Reversed;
  std::optional<Framing> framing;  // set: eye, lookat, near and far follow the aspect ratio

  // Sets the aspect ratio; with a framing, moves the eye so that the box fits (frame()).
  void setAspect(float widthOverHeight);
  // Looks at the box's centre from its direction, as close as keeps each of its eight corners
  // inside the field of view both ways (5% to spare on each side), near and far planes around it.
  void frame(const Framing& box);

  glm::mat4 view() const;
  // The view's rotation alone (the eye at the origin), for camera-relative rendering.
  glm::mat4 viewRotation() const;
  // The clip space from the world, camera-relative in double: P * Vrot * T(-eye) (what the
  // renderer composes each object's clip matrix from, and what culling tests against).
  glm::dmat4 clipFromWorld() const;
  glm::dmat4 viewDouble() const;
  glm::mat4 projection() const;
  // The depth test that goes with `depth`: GREATER_OR_EQUAL for reversed, LESS_OR_EQUAL for standard.
  bool depthGreater() const { return depth == DepthMode::Reversed; }
  // The depth buffer's clear value: the far plane's depth.
  float clearDepth() const { return depth == DepthMode::Reversed ? 0.0f : 1.0f; }
};

// V = R * T(-eye), rows of R = (u, v, w), w = normalize(eye - lookat), u = normalize(cross(up, w)),
// v = cross(w, u) (the seed's V = Translate(-eye) * [u v w], transposed for column vectors). When
// up is parallel to the view direction, another up (the axis least aligned with w) is used.
glm::dmat4 lookAtView(const glm::dvec3& eye, const glm::dvec3& lookat, const glm::dvec3& up);

// Perspective for Vulkan clip space: x right, y down, depth in [0, 1]. sy = 1 / tan(fov / 2).
glm::mat4 perspectiveVulkan(float fov, float aspect, float nearPlane, float farPlane, DepthMode depth);

}  // namespace motorka
