#pragma once
// The CPU reference: it ray-casts the exact surfaces of a scene (not their tessellation), one ray
// through each pixel centre, with the same camera, lights and per-pixel Blinn-Phong as the GPU.
// Its images are a ground truth that no tessellation or shading shortcut shares.
#include "scene/scene.hpp"

#include <glm/vec3.hpp>
#include <optional>
#include <vector>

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
};

// The nearest hit of `ray` against the draw list's exact surfaces, if any. Supports the surfaces
// with a closed-form intersection (Sphere, Plane); throws std::invalid_argument for others.
std::optional<Hit> intersect(const std::vector<DrawItem>& draws, const Ray& ray);

// A reference frame: per pixel, which draw item its centre ray sees and the radiance there.
struct ReferenceImage {
  uint32_t width = 0, height = 0;
  std::vector<int> item;             // per pixel: draw index, -1 for background
  std::vector<glm::dvec3> radiance;  // per pixel: unclamped Blinn-Phong (the clear colour on background)
};

ReferenceImage render(const Scene& scene, uint32_t width, uint32_t height);

}  // namespace motorka::reference
