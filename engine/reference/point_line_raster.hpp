#pragma once
// Points and lines in the reference frame: no ray meets them, so they are rasterized as Vulkan
// rasterizes them (strict lines of width 1: the pixels whose centres lie in the rectangle of
// width 1 around the segment, between its ends; points of size 1: the pixel whose centre is in the
// square of side 1 around the point), depth-tested against the traced surfaces, in their unlit
// colour (reference/surface_shading.hpp's unlitColour), vertex colours interpolated perspective-
// correctly.
#include "reference/reference_renderer.hpp"
#include "scene/scene.hpp"

#include <vector>

namespace motorka::reference {

// Draws every points and lines item of `draws` over `image`, whose `distance` holds each pixel's
// nearest traced surface (the eye's distance along its ray; infinity for none).
void rasterizePointsAndLines(const Scene& scene, const std::vector<DrawItem>& draws, ReferenceImage& image);

}  // namespace motorka::reference
