#pragma once
// The closed-form caster: exact ray intersections for the surfaces that have one (sphere, plane,
// disc, cylinder, paraboloid, and composites of them such as the closed cylinder), solved in each
// surface's own frame. The reference renderer (reference_renderer.hpp) draws every scene by
// tessellation and Newton refinement instead; this caster is kept as the independent oracle that
// its hits and images are checked against, and as a quick "what does this ray hit" for tests.
#include "reference/reference_renderer.hpp"

#include <optional>
#include <vector>

namespace motorka::reference {

// The nearest hit of `ray` against the draw list's exact surfaces, if any; throws
// std::invalid_argument for surfaces without a closed form (torus, flag) and for meshes.
std::optional<Hit> intersect(const std::vector<DrawItem>& draws, const Ray& ray);

// The reference frame by closed-form intersections alone, shaded as reference::render shades
// (surface_shading.hpp, exact shadow rays for every shadowed light). Opaque scenes only: it
// composites no transparency.
ReferenceImage renderClosedForm(const Scene& scene, uint32_t width, uint32_t height);

}  // namespace motorka::reference
