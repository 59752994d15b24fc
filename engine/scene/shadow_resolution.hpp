#pragma once
// How fine each frame's shadow views are, and which casters each one draws. Plain GLM: the
// renderer feeds it boxes and matrices, the CPU tests check the rule.
//
// The rule: for each shadow view, the receivers it lights (the part of every drawn object's box
// that lies in both the camera's view volume and the shadow view's) cover A pixels of the image
// (their bounding rectangle on screen) and a fraction f of the shadow view (their bounding
// rectangle in its NDC). A square map of S x S texels spread evenly gives them f S^2
// texels, so S = density * sqrt(A / f) texels per side puts `density` texels on a screen pixel's
// width. The frame's maps share the largest S over its views, rounded up to a multiple of 32, at
// least kMinShadowMapSize and at most the cap.
//
// A point light's cube faces are first cropped to the square around the receivers' part where the
// face's casters are (their rectangle in the face): texels elsewhere would only ever be lit, and
// a face whose casters fall on no receiver that the camera sees is skipped like one with no
// caster. (A cone light's view keeps its frame: outside it lies the light's housing.)
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "geometry/box.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace motorka {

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

// The view volume of clipFromObject as six planes in object space: p . (x, y, z, 1) >= 0 inside.
std::vector<glm::dvec4> viewVolume(const glm::dmat4& clipFromObject);

// The corners of the part of `box` on the inner side of every plane (empty when there is none):
// the box's faces are clipped plane by plane, each plane closing the solid with its cap.
std::vector<glm::dvec3> clipBox(const Box& box, const std::vector<glm::dvec4>& planes);

// The corners of the part of `box` (object space) inside the view volume of clipFromObject.
std::vector<glm::dvec3> clipToView(const glm::dmat4& clipFromObject, const Box& box);

// The bounding rectangle of the convex hull of `points` in the view, clipped to it (the part of
// the hull behind the view's eye plane is left out; what comes near it reaches the view's edge).
NdcRect footprint(const glm::dmat4& clipFromObject, const std::vector<glm::dvec3>& points);

// The four planes (object space) that bound clip-space points to `rect` in NDC.
std::vector<glm::dvec4> rectPlanes(const glm::dmat4& clipFromObject, const NdcRect& rect);

// The square around `rect` (grown by `margin` of its side), and the clip-space matrix that maps it
// onto the whole view: a point light's view cropped to where its casters meet what the camera sees.
NdcRect squareAround(const NdcRect& rect, double margin);
glm::dmat4 cropTo(const NdcRect& square);

// The floor: below it a map costs little against the frame, while the PCF's edge (about a texel
// wide) spans a larger part of a small image; at 200x150 and 320x240 LuxoGrandpa's FLIP against
// the ray-cast frame stays within about 10% of what a 1024 map gives.
constexpr uint32_t kMinShadowMapSize = 384;
constexpr uint32_t kMaxShadowMapSize = 1024;

struct ShadowResolutionRule {
  // Shadow texels per screen pixel, along a line: one. With the lookups' half-texel normal offset
  // and single bilinear tap, LuxoGrandpa at 640x480 (a 480 map) is as close to the ray-cast frame
  // as the earlier 4-tap lookups were with 1024 (docs/performance.md), and the shadow tests keep
  // their limits at 320x240 to 1280x720.
  double density = 1.0;
  uint32_t cap = kMaxShadowMapSize;
};

// S for one view: receivers covering `screenPixels` pixels and a fraction `viewFraction` of the view.
double shadowViewSize(double screenPixels, double viewFraction, const ShadowResolutionRule& rule);

// The frame's map size from the sizes of its views: the largest, rounded up to a multiple of 32,
// clamped to [kMinShadowMapSize, cap].
uint32_t shadowMapSize(const std::vector<double>& viewSizes, const ShadowResolutionRule& rule);

// A bound, in texels of a view `size` texels wide, on how far a point of an object moves in the
// view (across it, or along its depth in texel widths) when it moves by at most `deviation` along
// each of the object's axes and by at most `distance` in all: how much a coarser caster mesh
// (geometry/coarse_grids.hpp) can change the map. worldToClip: the view (Vulkan clip space); M:
// object to world; box: object space. Infinite where the box reaches the view's eye plane.
double deviationInTexels(const glm::dmat4& worldToClip, const glm::dmat4& M, const Box& box,
                         const glm::dvec3& deviation, double distance, uint32_t size);

// The largest such bound a caster's mesh may have in the depth pass: a quarter of a texel, half
// the lookups' normal offset, so no surface shadows itself, and less than the map's own rounding
// of an edge to its texels (docs/performance.md: LuxoGrandpa's frame changes in a few pixels).
constexpr double kCasterDeviationTexels = 0.25;

}  // namespace motorka
