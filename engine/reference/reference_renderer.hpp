#pragma once
// The CPU reference: the ground truth every frame is measured against. One ray through each pixel
// centre, with the same camera and lights as the GPU, against the scene's exact geometry (not the
// tessellation the GPU draws; see traced_scene.hpp): triangle meshes as they are, parametric
// surfaces refined onto r(u, v) itself. Each hit is shaded by the model the shaders approximate
// (surface_shading.hpp): exact Blinn-Phong for Gouraud and Phong objects, the exact toon rule for
// NPR ones; every light that casts shadows by any technique is tested by an occlusion ray;
// transparent surfaces are composited along the ray in true depth order, back to front, each
// clamped to [0, 1] as the colour target clamps a fragment before blending.
#include "image/image.hpp"
#include "reference/ray.hpp"
#include "scene/scene.hpp"

#include <atomic>
#include <cstddef>
#include <vector>

namespace motorka::reference {

// A reference frame: per pixel, which draw item its centre ray sees and the radiance there.
struct ReferenceImage {
  uint32_t width = 0, height = 0;
  std::vector<int> item;             // per pixel: draw index of the nearest surface, -1 for background
  std::vector<glm::dvec3> radiance;  // per pixel: unclamped where opaque (the clear colour on background)
  std::vector<int> shadowedBy;       // per pixel: the draw whose shadow falls on that surface there (the
                                     // first light it blocks), -1 for none; empty: not traced
  std::vector<double> distance;      // per pixel: the eye's distance to the nearest opaque surface or
                                     // point or line drawn there; infinity for none
};

// What a reference frame cost.
struct ReferenceStats {
  double buildSeconds = 0;  // tessellating the surfaces and building Embree's hierarchy
  double traceSeconds = 0;  // casting and shading, on every core
  size_t triangles = 0;     // in the traced tessellation
  unsigned threads = 0;
};

// `rowsDone`, when given, counts the rows' worth of pixels finished (for a progress bar on another
// thread); `stats`, when given, receives the costs. Tiles are traced on every core.
ReferenceImage render(const Scene& scene, uint32_t width, uint32_t height, std::atomic<uint32_t>* rowsDone = nullptr,
                      ReferenceStats* stats = nullptr);

// The radiance clamped to [0, 1] and rounded to 8 bits, as the GPU's colour target stores it.
Image8 toImage(const ReferenceImage& reference);

}  // namespace motorka::reference
