#pragma once
// What a frame needs from its lights' shadows, planned on the CPU before anything is recorded:
// which lights have shadow maps (a cube of six views for a point light, one for a cone light, or
// one view that encloses a point light's casters), the planar projection if a light casts planar
// shadows, and the order the shaders take the lights in. Plain C++ and GLM, tested without a
// device (tests/cpu/shadow_plan_test.cpp). Once the draws are known, each view is cropped to what
// it must cover and sized to the image (scene/shadow_resolution.hpp has the rule).
#include "scene/scene.hpp"
#include "scene/shadow_resolution.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <vector>

namespace motorka::render {

struct ShadowPlan {
  std::vector<glm::dmat4> views;     // world to light clip space (reversed-Z), every view of every light
  std::vector<double> tanHalf;       // per view: tan of half its field of view (narrowed by a crop)
  std::vector<glm::vec4> crop;       // per view: its crop's centre (xy) and half side (z) in the whole view
  // Per light, as the shaders read it (LightData.shadow): its first view, its view count, 1 for a
  // cone light, and (set when the views are sized) bit f for each of its views that sees no caster.
  std::vector<glm::uvec4> perLight;
  std::optional<glm::mat4> planar;   // the planar shadow's projection onto the scene's shadow plane
  uint32_t shadowLightMask = 0;      // bit i: light i has shadow maps
  uint32_t cubeLightMask = 0;        // bit i: they are a cube (six views)
};

// The views of every map-shadowed light and the planar projection; throws std::invalid_argument
// for a second planar-shadowed light or more than `maxViews` views.
ShadowPlan planShadows(const Scene& scene, const std::vector<Light>& lights, size_t maxViews);

// A point light whose casters (the corners of their boxes, world space) fit in one view gets that
// view instead of its cube (scene/shadow_views.hpp, enclosingView): each caster is drawn once,
// and its lookups need no face.
void encloseCasters(ShadowPlan& plan, const std::vector<Light>& lights, const std::vector<glm::dvec3>& casterCorners);

// The order the shaders want (lighting.glsl, MOTORKA_FOR_EACH_LIGHT): lights with a cube of
// shadow maps first, then those with one view, then the rest, each group in the scene's order;
// `order[k]` is the scene's index of light k.
std::vector<uint32_t> shaderLightOrder(const ShadowPlan& plan);

// The plan with its lights in `order`, their views laid out in that order and the masks renamed.
ShadowPlan reorder(const ShadowPlan& plan, const std::vector<uint32_t>& order);

// A mask over the scene's lights as a mask over `order`.
uint32_t reorderMask(uint32_t mask, const std::vector<uint32_t>& order);

// A drawn object that may receive shadows.
struct ShadowReceiver {
  glm::dmat4 model{1.0};           // object to world
  glm::dmat4 cameraClip{1.0};      // object to the camera's clip space
  Box bounds;                      // object space
  std::vector<glm::dvec4> planes;  // the camera's view volume in the object's space
};

// The receiver as the camera sees it (null: its box lies outside the camera's view volume).
std::optional<ShadowReceiver> shadowReceiver(const glm::dmat4& model, const glm::dmat4& cameraClip, const Box& bounds);

// What one shadow view must cover: the part of each receiver that the camera and the view both see
// and that lies where the view's casters are (`casters`, their rectangle in the view), as one
// rectangle in the view and one on screen. Empty: the casters shadow nothing the camera sees.
struct ShadowCoverage {
  NdcRect inView, onScreen;
};
ShadowCoverage shadowCoverage(const glm::dmat4& view, const NdcRect& casters, const std::vector<ShadowReceiver>& receivers);

// A view cropped to the square around its coverage (a margin of 3% keeps the PCF taps and the
// normal offset at the square's rim on the map): `cropFromView` times the view is the new view, its
// tan(half fov) shrinks by `half`, `rect` is the crop as the shaders read it (centre xy, half side
// z), and `size` the texels per side the rule gives it (`pixelsPerNdcArea`: the image's pixels per
// unit of NDC area).
struct ShadowCrop {
  glm::dmat4 cropFromView{1.0};
  double half = 1.0;
  glm::vec4 rect{0.0f, 0.0f, 1.0f, 0.0f};
  double size = 0.0;
};
ShadowCrop cropShadowView(const ShadowCoverage& coverage, double pixelsPerNdcArea, const ShadowResolutionRule& rule);

}  // namespace motorka::render
