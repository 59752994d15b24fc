#pragma once
// Rays and hits in world space, double precision, as both reference casters use them.
#include "scene/camera.hpp"

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace motorka::reference {

struct Ray {
  glm::dvec3 origin, direction;  // direction need not be unit length
};

// The ray through the centre of pixel (x, y) (x right, y down, as in the PNG) of a width x height
// image, matching Camera::projection() and Vulkan's viewport transform.
Ray pixelRay(const Camera& camera, uint32_t width, uint32_t height, double x, double y);

struct Hit {
  double t;             // ray parameter (world units when direction is unit length)
  glm::dvec3 position;  // world space
  glm::dvec3 normal;    // world space, unit, on the side the surface's normal points to
  int item;             // index into the draw list
  glm::dvec2 uv;        // the surface's parameters there (texture coordinates)
  glm::dvec4 colour{1.0};  // a mesh's vertex colour there (interpolated), else white
  glm::dvec4 tangent{0.0};  // a mesh's tangent there (world xyz, interpolated; w the handedness), else 0
};

}  // namespace motorka::reference
