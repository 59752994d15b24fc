#pragma once
// "Model only what a scene requires": the smallest tessellation per object whose error on screen
// stays under a target. A circle of radius r cut into N segments misses it by r(1 - cos(pi/N)) (the
// chord error; in pixels with the projected radius), and Gouraud's worst highlight loss with a
// Blinn exponent s is about 1 - cos^s(pi/N) (the highlight's peak midway between two vertices, an
// angle pi/N from the normals that are shaded).
#include "scene/scene.hpp"

namespace motorka {

constexpr int kMinAdaptiveN = 3, kMaxAdaptiveN = 1024;

// The smallest N with radiusPixels * (1 - cos(pi / N)) <= maxPixels.
int chordTessellation(double radiusPixels, double maxPixels);
// The smallest N with 1 - cos(pi / N)^shininess <= maxLoss.
int highlightTessellation(double shininess, double maxLoss);

struct AdaptiveChoice {
  std::string object;
  double radiusPixels;
  int n;
};

// Re-tessellates every parametric object of `scene` for a width x height frame so that its chord
// error stays under `target` pixels and, for Gouraud shading, its highlight loss under `target`.
// Returns each object's choice.
std::vector<AdaptiveChoice> tessellateForError(Scene& scene, uint32_t width, uint32_t height, double target);

// The same for the objects that carry their own target (Object::targetError, from scene files),
// at a frame `height` pixels high; the others keep their tessellation.
// Both throw BudgetError (scene/work_budget.hpp) naming the object whose chosen N takes the draws
// past processWorkBudget()'s triangles.
std::vector<AdaptiveChoice> applyTargetErrors(Scene& scene, uint32_t height);

// The geometry again at tessellation n, its N and M (or its parts') scaled by n / reference, so
// that composites keep their proportions; null for a mesh, which keeps its triangles.
std::shared_ptr<const Geometry> retessellate(const Geometry& g, int n, int reference);
// The tessellation a geometry was built with (the larger of its N and M, or of its parts'); 0: a mesh.
int currentTessellation(const Geometry& g);
// A plane or a disc: no chord error at any N (per-vertex lighting still asks it for vertices).
bool isFlat(const Geometry& g);
// The radius of the geometry's bounding sphere around its own origin (from a coarse mesh).
double boundingRadius(const Geometry& g);
// The radius on screen, in pixels, of the draw's bounding sphere (its geometry's boundingRadius,
// given) for a frame `height` pixels high.
double projectedRadiusPixels(const Scene& scene, const DrawItem& d, double objectRadius, uint32_t height);

}  // namespace motorka
