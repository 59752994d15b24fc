// The renderer's shadow planning, without a device: which lights get maps and how many views,
// the planar projection, a point light's cube narrowed to one view around its casters, and the
// order the shaders take the lights in, with the masks that follow them, and each view cropped to
// the part of the receivers that its casters can shadow and the camera sees.
#include "render/shadow_plan.hpp"

#include "scene/camera.hpp"
#include "scene/shadow_views.hpp"

#include <gtest/gtest.h>
#include <stdexcept>

namespace motorka::render {
namespace {

Light pointLight(glm::vec3 at, ShadowTechnique shadow) {
  Light l;
  l.position = glm::vec4(at, 1.0f);
  l.shadow = shadow;
  return l;
}

Light coneLight(glm::vec3 at, ShadowTechnique shadow) {
  Light l = pointLight(at, shadow);
  l.coneAxis = {0, -1, 0};
  l.coneCos = 0.8f;
  return l;
}

TEST(ShadowPlan, MapsPerLightAndThePlanarProjection) {
  Scene scene;
  const std::vector<Light> lights{pointLight({0, 5, 0}, ShadowTechnique::None), coneLight({1, 4, 0}, ShadowTechnique::Map),
                                  pointLight({2, 6, 1}, ShadowTechnique::Map), pointLight({0, 9, 0}, ShadowTechnique::Planar)};
  const ShadowPlan plan = planShadows(scene, lights, 12);
  EXPECT_EQ(plan.shadowLightMask, 0b0110u);
  EXPECT_EQ(plan.cubeLightMask, 0b0100u);
  ASSERT_EQ(plan.views.size(), 7u);  // the cone's one, the point light's six
  ASSERT_EQ(plan.tanHalf.size(), 7u);
  ASSERT_EQ(plan.perLight.size(), 4u);
  EXPECT_EQ(plan.perLight[0], glm::uvec4(0, 0, 0, 0));
  EXPECT_EQ(plan.perLight[1], glm::uvec4(0, 1, 1, 0));  // first view 0, one view, a cone
  EXPECT_EQ(plan.perLight[2], glm::uvec4(1, 6, 0, 0));
  EXPECT_EQ(plan.perLight[3], glm::uvec4(0, 0, 0, 0));
  ASSERT_TRUE(plan.planar);
  // The projection drops a point onto the shadow plane (y = 0) along the line from the light.
  const glm::vec4 p = *plan.planar * glm::vec4(1.0f, 2.0f, 0.0f, 1.0f);
  EXPECT_NEAR(p.y / p.w, 0.0f, 1e-5);
  EXPECT_NEAR(p.x / p.w, 1.0f * 9.0f / 7.0f, 1e-5);  // from (0, 9, 0) through (1, 2, 0)
}

TEST(ShadowPlan, RefusesASecondPlanarLightAndTooManyViews) {
  Scene scene;
  EXPECT_THROW(planShadows(scene, {pointLight({0, 5, 0}, ShadowTechnique::Planar), pointLight({1, 5, 0}, ShadowTechnique::Planar)}, 12),
               std::invalid_argument);
  const std::vector<Light> three{pointLight({0, 5, 0}, ShadowTechnique::Map), pointLight({1, 5, 0}, ShadowTechnique::Map),
                                 pointLight({2, 5, 0}, ShadowTechnique::Map)};
  EXPECT_THROW(planShadows(scene, three, 12), std::invalid_argument);  // 18 views
  EXPECT_EQ(planShadows(scene, three, 18).views.size(), 18u);
}

TEST(ShadowPlan, APointLightsCubeBecomesOneViewWhenItsCastersFitInOne) {
  Scene scene;
  const std::vector<Light> lights{pointLight({0, 5, 0}, ShadowTechnique::Map), coneLight({3, 4, 0}, ShadowTechnique::Map)};
  ShadowPlan plan = planShadows(scene, lights, 12);
  // Casters below the point light, within a narrow cone.
  std::vector<glm::dvec3> corners;
  for (int k = 0; k < 8; ++k) corners.push_back({(k & 1) ? 0.5 : -0.5, (k & 2) ? 1.0 : 0.0, (k & 4) ? 0.5 : -0.5});
  encloseCasters(plan, lights, corners);
  EXPECT_EQ(plan.cubeLightMask, 0u);
  EXPECT_EQ(plan.shadowLightMask, 0b11u);
  ASSERT_EQ(plan.views.size(), 2u);
  EXPECT_EQ(plan.perLight[0], glm::uvec4(0, 1, 0, 0));
  EXPECT_EQ(plan.perLight[1], glm::uvec4(1, 1, 1, 0));  // the cone light's view, moved after it
  // Every corner projects inside the one view.
  for (const glm::dvec3& c : corners) {
    const glm::dvec4 clip = plan.views[0] * glm::dvec4(c, 1.0);
    EXPECT_LE(std::abs(clip.x / clip.w), 1.0);
    EXPECT_LE(std::abs(clip.y / clip.w), 1.0);
  }
  // Casters on every side keep the cube.
  ShadowPlan around = planShadows(scene, lights, 12);
  encloseCasters(around, lights, {{0, 0, 0}, {0, 10, 0}, {5, 5, 0}, {-5, 5, 0}});
  EXPECT_EQ(around.cubeLightMask, 0b01u);
  EXPECT_EQ(around.views.size(), 7u);
}

TEST(ShadowPlan, TheShadersOrderPutsCubesFirstThenSingleViewsThenTheRest) {
  Scene scene;
  const std::vector<Light> lights{pointLight({0, 5, 0}, ShadowTechnique::None), coneLight({1, 4, 0}, ShadowTechnique::Map),
                                  pointLight({2, 6, 1}, ShadowTechnique::None), pointLight({3, 6, 1}, ShadowTechnique::Map)};
  const ShadowPlan plan = planShadows(scene, lights, 12);
  const std::vector<uint32_t> order = shaderLightOrder(plan);
  EXPECT_EQ(order, (std::vector<uint32_t>{3, 1, 0, 2}));  // the cube, the cone, then the others in scene order
  const ShadowPlan ordered = reorder(plan, order);
  EXPECT_EQ(ordered.cubeLightMask, 0b0001u);
  EXPECT_EQ(ordered.shadowLightMask, 0b0011u);
  EXPECT_EQ(ordered.perLight[0], glm::uvec4(0, 6, 0, 0));
  EXPECT_EQ(ordered.perLight[1], glm::uvec4(6, 1, 1, 0));
  ASSERT_EQ(ordered.views.size(), 7u);
  EXPECT_EQ(ordered.views[0], plan.views[1]);  // the cube's first face, which followed the cone's view
  EXPECT_EQ(ordered.views[6], plan.views[0]);
  // A mask over the scene's lights follows them: light 1 (the cone) is now light 1, light 3 light 0.
  EXPECT_EQ(reorderMask(0b1010u, order), 0b0011u);
  EXPECT_EQ(reorderMask(0b0101u, order), 0b1100u);
}


// A ground slab (x, z in [-4, 4], y in [-0.1, 0]) seen by a camera from (0, 3, 6), under a cone
// light at (0, 5, 0) looking straight down.
struct GroundUnderACone {
  Camera camera;
  glm::dmat4 view;
  Box ground{{-4.0, -0.1, -4.0}, {4.0, 0.0, 4.0}};
  GroundUnderACone() {
    camera.eye = {0.0, 3.0, 6.0};
    camera.aspect = 4.0f / 3.0f;
    const Light cone = coneLight({0, 5, 0}, ShadowTechnique::Map);
    view = shadowViews(cone).at(0);
  }
  glm::dmat4 cameraClip() const { return glm::dmat4(camera.projection()) * camera.viewDouble(); }
};

TEST(ShadowPlan, AReceiverIsWhatTheCameraSeesAndItsCoverageLiesUnderTheCasters) {
  GroundUnderACone s;
  // Behind the camera: no receiver.
  EXPECT_FALSE(shadowReceiver(glm::dmat4(1.0), s.cameraClip(), Box{{-1.0, 0.0, 20.0}, {1.0, 1.0, 22.0}}));
  const std::optional<ShadowReceiver> ground = shadowReceiver(glm::dmat4(1.0), s.cameraClip(), s.ground);
  ASSERT_TRUE(ground);
  EXPECT_EQ(ground->planes.size(), 6u);
  // A caster (a unit box at y in [1, 2]) covers a small rectangle of the light's view.
  const NdcRect casters = footprint(s.view, Box{{-0.5, 1.0, -0.5}, {0.5, 2.0, 0.5}});
  ASSERT_FALSE(casters.empty());
  const ShadowCoverage coverage = shadowCoverage(s.view, casters, {*ground});
  ASSERT_FALSE(coverage.inView.empty());
  ASSERT_FALSE(coverage.onScreen.empty());
  // Within the casters' rectangle, and not a sliver of it: the ground under the box fills it.
  EXPECT_GE(coverage.inView.x0, casters.x0 - 1e-9);
  EXPECT_LE(coverage.inView.x1, casters.x1 + 1e-9);
  EXPECT_GE(coverage.inView.y0, casters.y0 - 1e-9);
  EXPECT_LE(coverage.inView.y1, casters.y1 + 1e-9);
  EXPECT_GT(coverage.inView.area(), 0.9 * casters.area());
  // On screen: the ground near the origin, in the lower middle of the image.
  EXPECT_LT(coverage.onScreen.x0, 0.0);
  EXPECT_GT(coverage.onScreen.x1, 0.0);
  // Casters whose rectangle holds no receiver shadow nothing: a box at x in [2, 2.5] over a ground
  // that ends at x = 1 (its shadow falls beyond x = 2.5).
  const NdcRect aside = footprint(s.view, Box{{2.0, 1.0, -0.5}, {2.5, 2.0, 0.5}});
  ASSERT_FALSE(aside.empty());
  const std::optional<ShadowReceiver> small = shadowReceiver(glm::dmat4(1.0), s.cameraClip(), Box{{-1.0, -0.1, -1.0}, {1.0, 0.0, 1.0}});
  ASSERT_TRUE(small);
  EXPECT_TRUE(shadowCoverage(s.view, aside, {*small}).inView.empty());
  EXPECT_FALSE(shadowCoverage(s.view, casters, {*small}).inView.empty());
  EXPECT_TRUE(shadowCoverage(s.view, casters, {}).inView.empty());
}

TEST(ShadowPlan, AViewIsCroppedToTheSquareAroundItsCoverageAndSizedByTheRule) {
  ShadowCoverage coverage;
  coverage.inView = {-0.2, 0.1, 0.2, 0.3};   // 0.4 x 0.2 in the view
  coverage.onScreen = {-0.5, -0.5, 0.5, 0.5};  // a quarter of the screen's NDC area
  ShadowResolutionRule rule;
  const double pixelsPerNdcArea = 640.0 * 480.0 / 4.0;
  const ShadowCrop crop = cropShadowView(coverage, pixelsPerNdcArea, rule);
  // The square: side 0.4 and 3% more, centred on the coverage.
  EXPECT_NEAR(crop.half, 0.4 * 1.03 / 2, 1e-12);
  EXPECT_FLOAT_EQ(crop.rect.x, 0.0f);
  EXPECT_FLOAT_EQ(crop.rect.y, 0.2f);
  EXPECT_FLOAT_EQ(crop.rect.z, float(crop.half));
  // The crop maps the square's corners onto the whole view.
  const glm::dvec4 corner = crop.cropFromView * glm::dvec4(-crop.half, 0.2 - crop.half, 0.5, 1.0);
  EXPECT_NEAR(corner.x / corner.w, -1.0, 1e-12);
  EXPECT_NEAR(corner.y / corner.w, -1.0, 1e-12);
  // The rule's size for a quarter of the image and the coverage's fraction of the square.
  const double fraction = coverage.inView.area() / (4.0 * crop.half * crop.half);
  EXPECT_NEAR(crop.size, shadowViewSize(coverage.onScreen.area() * pixelsPerNdcArea, fraction, rule), 1e-9);
  EXPECT_GT(crop.size, 0.0);
}

}  // namespace
}  // namespace motorka::render
