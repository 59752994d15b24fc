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

}  // namespace motorka
