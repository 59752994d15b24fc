#pragma once
// The CPU reference: it ray-casts the exact surfaces of a scene (not their tessellation), one ray
// through each pixel centre, with the same camera, lights and per-pixel Blinn-Phong as the GPU.
// Its images are a ground truth that no tessellation or shading shortcut shares.
#include "image/image.hpp"
#include "scene/scene.hpp"

#include <atomic>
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
  glm::dvec2 uv;        // the surface's parameters there (texture coordinates)
};

// The nearest hit of `ray` against the draw list's exact surfaces, if any. Supports the surfaces
// with a closed-form intersection (sphere, plane, disc, cylinder, paraboloid, and composites of
// them such as the closed cylinder); throws std::invalid_argument for others (torus, flag, meshes).
std::optional<Hit> intersect(const std::vector<DrawItem>& draws, const Ray& ray);

// A reference frame: per pixel, which draw item its centre ray sees and the radiance there.
struct ReferenceImage {
  uint32_t width = 0, height = 0;
  std::vector<int> item;             // per pixel: draw index, -1 for background
  std::vector<glm::dvec3> radiance;  // per pixel: unclamped Blinn-Phong (the clear colour on background)
};

// The shaders' Blinn-Phong at a hit: the same lights (mounted ones placed, the lamp's angle test and
// housing rule), two-sided open surfaces, the texture sampled nearest, and exact shadows (a shadow
// ray) for every light that casts shadows by any technique.
glm::dvec3 shade(const Scene& scene, const std::vector<DrawItem>& draws, const std::vector<Light>& lights,
                 const Ray& ray, const Hit& hit);

// `rowsDone`, when given, counts the rows finished (for a progress bar on another thread).
ReferenceImage render(const Scene& scene, uint32_t width, uint32_t height, std::atomic<uint32_t>* rowsDone = nullptr);

// The radiance clamped to [0, 1] and rounded to 8 bits, as the GPU's colour target stores it.
Image8 toImage(const ReferenceImage& reference);

}  // namespace motorka::reference
