#pragma once
// What the shaders compute at a surface point, evaluated exactly at a reference hit: per-pixel
// Blinn-Phong (the ideal of Gouraud and Phong alike) or the course's toon rule for NPR objects,
// textures sampled at the hit's exact texture coordinate.
#include "reference/ray.hpp"
#include "scene/object.hpp"

#include <vector>

namespace motorka::reference {

// The texture's colour at `uv` with repeat wrapping, as the GPU's sampler addresses it: the nearest
// texel for TextureFilter::Nearest (the checkerboard: exact), bilinear on the full-size image for
// Linear and Trilinear. Trilinear's mip levels are the GPU's answer to minification: against the
// full-size texel they show as error, which is what they cost.
glm::dvec3 sampleTexture(const Texture& texture, glm::dvec2 uv);
// The same with the texel's alpha.
glm::dvec4 sampleTexel(const Texture& texture, glm::dvec2 uv);

// What multiplies the material's colour at the hit: its texture's texel times its vertex colour.
glm::dvec4 baseColour(const DrawItem& item, const Hit& hit);
// The surface's alpha at the hit: the material's times the base colour's.
double surfaceAlpha(const DrawItem& item, const Hit& hit);
// False where an alpha-masked surface (Material::alphaCutoff) is cut away: the ray goes on through.
bool maskKeeps(const DrawItem& item, const Hit& hit);

// The colour of an unlit point or line at texture coordinate `uv` with its (interpolated) vertex
// colour, as the renderer draws it: pbr's base colour (encoded to sRGB), or ka, times the texture
// and vertex colours, and the emission added. NPR draws them as Phong does.
glm::dvec3 unlitColour(const DrawItem& item, const glm::dvec4& vertexColour, glm::dvec2 uv);

// The radiance leaving `hit` toward the ray's origin. `lights` are the frame's (resolved) lights
// with Le set to 0 for each one that an occlusion ray found blocked; `coneExempt` the item's
// housing bits. Open surfaces are two-sided, as in the shaders. An unlit material gives ka times
// the base colour; the emission is added to either.
glm::dvec3 surfaceRadiance(const DrawItem& item, unsigned coneExempt, const std::vector<Light>& lights, const Ray& ray,
                           const Hit& hit);

}  // namespace motorka::reference
