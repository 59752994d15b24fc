// The shadow-map sizing rule and the culling it relies on, without a device.
#include "scene/camera.hpp"
#include "scene/shadow_resolution.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace motorka {
namespace {

// A 90-degree view from the origin down -z (Vulkan clip space, reversed-Z, near 0.1, far 100).
glm::dmat4 viewDownZ() {
  return glm::dmat4(perspectiveVulkan(float(M_PI / 2), 1.0f, 0.1f, 100.0f, DepthMode::Reversed));
}

Box cube(glm::dvec3 centre, double half) { return {centre - half, centre + half}; }

TEST(ShadowResolution, BoxesOutsideAnyPlaneAreCulledAndOthersKept) {
  const glm::dmat4 P = viewDownZ();
  EXPECT_FALSE(outsideView(P, cube({0, 0, -5}, 1)));   // in front
  EXPECT_TRUE(outsideView(P, cube({0, 0, 5}, 1)));     // behind the eye
  EXPECT_TRUE(outsideView(P, cube({20, 0, -5}, 1)));   // right of the 45-degree plane
  EXPECT_TRUE(outsideView(P, cube({0, -20, -5}, 1)));  // below
  EXPECT_TRUE(outsideView(P, cube({0, 0, -500}, 1)));  // past the far plane
  EXPECT_FALSE(outsideView(P, cube({5.5, 0, -5}, 1))); // straddles the right plane
  EXPECT_FALSE(outsideView(P, cube({0, 0, 0}, 1)));    // around the eye
}

TEST(ShadowResolution, FootprintIsTheClippedBoundingRectangle) {
  const glm::dmat4 P = viewDownZ();
  // A cube of side 2 from 5 to 7 in front: its near face (z = -5) spans x, y in [-1/5, 1/5].
  NdcRect r = footprint(P, cube({0, 0, -6}, 1));
  EXPECT_NEAR(r.x0, -1.0 / 5.0, 1e-12);
  EXPECT_NEAR(r.x1, 1.0 / 5.0, 1e-12);
  EXPECT_NEAR(r.area(), 0.16, 1e-12);
  // Clipped to the view: a box reaching out to the right.
  NdcRect clipped = footprint(P, Box{{0, -1, -6}, {100, 1, -5}});
  EXPECT_DOUBLE_EQ(clipped.x1, 1.0);
  EXPECT_NEAR(clipped.x0, 0.0, 1e-12);
  // Reaching behind the eye: the whole view.
  EXPECT_DOUBLE_EQ(footprint(P, cube({0, 0, 0}, 1)).area(), 4.0);
  EXPECT_TRUE(footprint(P, cube({0, 0, 5}, 1)).empty());
}

TEST(ShadowResolution, ClippingKeepsThePartInsideTheView) {
  const glm::dmat4 P = viewDownZ();
  // A slab under the eye, y in [-1.1, -1], reaching from 50 behind to 200 in front: the view
  // (90 degrees, far at 100) holds the part with z in [-100, -1].
  std::vector<glm::dvec3> seen = clipToView(P, {{-300, -1.1, -200}, {300, -1, 50}});
  ASSERT_FALSE(seen.empty());
  double zmin = 0, zmax = -1e9;
  for (const glm::dvec3& p : seen) {
    glm::dvec4 c = P * glm::dvec4(p, 1.0);  // every corner lies in the view, up to rounding
    const double eps = 1e-9 * c.w;
    EXPECT_TRUE(std::abs(c.x) <= c.w + eps && std::abs(c.y) <= c.w + eps && c.z >= -eps && c.z <= c.w + eps);
    zmin = std::min(zmin, p.z), zmax = std::max(zmax, p.z);
  }
  EXPECT_NEAR(zmin, -100.0, 1e-4);  // the projection is made in float
  EXPECT_NEAR(zmax, -1.0, 1e-4);  // the near side starts where the 45-degree plane meets y = -1
  // Its footprint in a view looking straight down on it from (0, 50, -50) covers less than the slab's.
  glm::dmat4 down = viewDownZ() * glm::dmat4(glm::rotate(glm::dmat4(1.0), M_PI / 2, glm::dvec3(1, 0, 0))) *
                    glm::translate(glm::dmat4(1.0), glm::dvec3(0, -50, 50));
  EXPECT_LT(footprint(down, seen).area(), footprint(down, Box{{-300, -1.1, -200}, {300, -1, 50}}).area());
  // A box outside the view has no part inside; one around the whole view volume keeps its corners.
  EXPECT_TRUE(clipToView(P, cube({0, 0, 50}, 1)).empty());
  EXPECT_GE(clipToView(P, cube({0, 0, 0}, 500)).size(), 4u);
}

TEST(ShadowResolution, SizeGivesTheDensityOfTexelsPerPixel) {
  ShadowResolutionRule rule;
  rule.density = 2.0;
  // Receivers on 640x480 pixels that fill a quarter of the view: S^2 / 4 texels on 307,200
  // pixels at 2 texels per pixel along a line, S = 2 * sqrt(4 * 307200).
  double s = shadowViewSize(640.0 * 480.0, 0.25, rule);
  EXPECT_NEAR(s, 2.0 * std::sqrt(4.0 * 640 * 480), 1e-9);
  EXPECT_NEAR(std::sqrt(0.25 * s * s / (640.0 * 480.0)), 2.0, 1e-12);
  EXPECT_EQ(shadowViewSize(0.0, 0.5, rule), 0.0);  // nothing on screen
  EXPECT_EQ(shadowViewSize(100.0, 0.0, rule), 0.0);  // nothing in the view
}

TEST(ShadowResolution, FrameSizeIsTheLargestRoundedUpAndClamped) {
  ShadowResolutionRule rule;
  EXPECT_EQ(shadowMapSize({100.0, 417.0, 30.0}, rule), 448u);
  EXPECT_EQ(shadowMapSize({100.0, 257.0, 30.0}, rule), kMinShadowMapSize);  // small images keep the floor
  EXPECT_EQ(shadowMapSize({1.0}, rule), kMinShadowMapSize);
  EXPECT_EQ(shadowMapSize({}, rule), kMinShadowMapSize);
  EXPECT_EQ(shadowMapSize({1e9}, rule), kMaxShadowMapSize);
  rule.cap = 512;
  EXPECT_EQ(shadowMapSize({700.0}, rule), 512u);
  EXPECT_EQ(shadowMapSize({std::nan("")}, rule), 512u);  // a NaN never makes a map larger than the cap
}

// How far a coarser caster mesh may move the map, in texels: exact for an orthographic view (the
// texel is the view's width over its size), through the nearest corner's depth for a perspective
// one, scaled per axis by the object's matrix, and unbounded where the box reaches the eye plane.
TEST(ShadowResolution, DeviationInTexelsFollowsTheViewsTexelAtTheCasterAndTheObjectsScale) {
  const Box unit{glm::dvec3(-1.0), glm::dvec3(1.0)};
  const double kAny = 1e9;  // no bound on the move's length: the per-axis bound alone
  const glm::dmat4 I(1.0);
  // Orthographic, 8 world units across: 512 texels make 64 per unit.
  const glm::dmat4 ortho = glm::scale(I, glm::dvec3(2.0 / 8.0, 2.0 / 8.0, 0.1));
  EXPECT_NEAR(deviationInTexels(ortho, I, unit, {0.01, 0.0, 0.0}, kAny, 512), 0.64, 1e-12);
  EXPECT_NEAR(deviationInTexels(ortho, I, unit, {0.0, 0.0, 0.01}, kAny, 512), 0.64, 1e-12);  // along the depth too
  EXPECT_NEAR(deviationInTexels(ortho, I, unit, {0.03, 0.0, 0.04}, kAny, 512), 3.2, 1e-12);  // a length
  // The object's axes scale it: a rod 0.1 wide moves a tenth as far across, 2 along its length.
  const glm::dmat4 rod = glm::scale(I, glm::dvec3(0.1, 2.0, 0.1));
  EXPECT_NEAR(deviationInTexels(ortho, rod, unit, {0.01, 0.0, 0.0}, kAny, 512), 0.064, 1e-12);
  EXPECT_NEAR(deviationInTexels(ortho, rod, unit, {0.0, 0.01, 0.0}, kAny, 512), 1.28, 1e-12);
  // A rotation about z mixes x into y: |(cos, sin)| d stays d.
  const glm::dmat4 turned = glm::rotate(I, 0.5, glm::dvec3(0, 0, 1));
  EXPECT_NEAR(deviationInTexels(ortho, turned, unit, {0.01, 0.0, 0.0}, kAny, 512), 0.64, 1e-12);
  // The length bounds it too: at most 0.01 in all, through a matrix that scales by 2 and turns,
  // moves 0.02 (the per-axis bound, 0.01 on each axis, allows more).
  const glm::dmat4 scaledTurn = glm::rotate(glm::scale(I, glm::dvec3(2.0)), 0.7, glm::normalize(glm::dvec3(1, 2, 3)));
  EXPECT_GT(deviationInTexels(ortho, scaledTurn, unit, {0.01, 0.01, 0.01}, kAny, 512), 1.28 * 1.2);
  EXPECT_NEAR(deviationInTexels(ortho, scaledTurn, unit, {0.01, 0.01, 0.01}, 0.01, 512), 1.28, 1e-9);
  // A 90-degree perspective (|row 0| = 1, |row 3| = 1), the box 4 to 6 units in front of the eye:
  // d (1 + 1) / 4 NDC units, of which a texel is 2 / size.
  const glm::dmat4 P = glm::perspective(glm::radians(90.0), 1.0, 0.1, 100.0);
  const glm::dmat4 ahead = glm::translate(I, glm::dvec3(0, 0, -5));
  EXPECT_NEAR(deviationInTexels(P, ahead, unit, {0.01, 0.0, 0.0}, kAny, 400), 0.01 * 2 / 4 * 200, 1e-9);
  EXPECT_NEAR(deviationInTexels(P, glm::translate(I, glm::dvec3(0, 0, -9)), unit, {0.01, 0.0, 0.0}, kAny, 400),
              0.01 * 2 / 8 * 200, 1e-9);  // twice as far, half the texels
  EXPECT_TRUE(std::isinf(deviationInTexels(P, glm::translate(I, glm::dvec3(0, 0, -0.5)), unit, {0.01, 0, 0}, kAny, 400)));
  EXPECT_EQ(deviationInTexels(P, ahead, unit, {0.0, 0.0, 0.0}, kAny, 400), 0.0);
}

}  // namespace
}  // namespace motorka
