#pragma once
// How fine each frame's shadow views are, and which casters each one draws. Plain GLM: the
// renderer feeds it boxes and matrices, the CPU tests check the rule.
//
// The rule: the receivers (every drawn object that the camera sees) cover A pixels of the image
// (their bounding rectangle on screen) and a fraction f of a shadow view (their bounding rectangle
// in that view's NDC, clipped to it). A square map of S x S texels spread evenly gives them f S^2
// texels, so S = density * sqrt(A / f) texels per side puts `density` texels on a screen pixel's
// width. The frame's maps share the largest S over its views, rounded up to a multiple of 32, at
// least kMinShadowMapSize and at most the cap.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace motorka {

struct Box {
  glm::dvec3 lo{0.0}, hi{0.0};
};

// An axis-aligned rectangle in normalized device coordinates, x and y in [-1, 1].
struct NdcRect {
  double x0 = 1, y0 = 1, x1 = -1, y1 = -1;  // empty as made
  bool empty() const { return !(x0 < x1 && y0 < y1); }
  double area() const { return empty() ? 0.0 : (x1 - x0) * (y1 - y0); }
  void add(const NdcRect& r);
};

// True when the box, seen through clipFromObject (Vulkan clip space, depth 0..w), lies wholly
// outside one of the view volume's planes: nothing of it can be drawn.
bool outsideView(const glm::dmat4& clipFromObject, const Box& box);

// The box's bounding rectangle in the view, clipped to it; the whole view when part of the box
// lies behind the view's eye plane; empty when it is outside the view.
NdcRect footprint(const glm::dmat4& clipFromObject, const Box& box);

constexpr uint32_t kMinShadowMapSize = 32;
constexpr uint32_t kMaxShadowMapSize = 2048;

struct ShadowResolutionRule {
  double density = 4.0;  // shadow texels per screen pixel, along a line
  uint32_t cap = kMaxShadowMapSize;
};

// S for one view: receivers covering `screenPixels` pixels and a fraction `viewFraction` of the view.
double shadowViewSize(double screenPixels, double viewFraction, const ShadowResolutionRule& rule);

// The frame's map size from the sizes of its views: the largest, rounded up to a multiple of 32,
// clamped to [kMinShadowMapSize, cap].
uint32_t shadowMapSize(const std::vector<double>& viewSizes, const ShadowResolutionRule& rule);

}  // namespace motorka
