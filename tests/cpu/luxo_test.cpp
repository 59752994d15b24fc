// LuxoGrandpa's hierarchy: the lamp's focus and axis, its angle test, and its determinism.
#include "geometry/surfaces.hpp"
#include "scene/animation.hpp"
#include "scene_file/luxo_scene.hpp"

#include <cmath>
#include <numbers>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace motorka {
namespace {

// The shade's world matrix computed step by step from the documented constants (luxo_scene.hpp,
// degrees as scenes/luxo.json writes them), with GLM alone: an independent check of the scene
// file's tracks, Object's composition and Scene::resolveLights.
glm::dmat4 shadeMatrixByHand(double t) {
  const glm::dmat4 I(1.0);
  auto R = [&](glm::dvec3 axis, double degrees) { return glm::rotate(I, glm::radians(degrees), glm::normalize(axis)); };
  const double pi = 3.14159265358979323846;
  auto T = [&](double x, double y, double z) { return glm::translate(I, glm::dvec3(x, y, z)); };
  glm::dmat4 joint1 = T(0, 0.3, 0) * R({0.15, 1, 0.1}, 25.8 * t);
  glm::dmat4 joint2 = T(0, 1.6, 0) * R({1, 0.25, 0.35}, 31.5 + 20 * std::sin(2 * pi * t / 7.85));
  glm::dmat4 joint3 = T(0, 1.4, 0) * R({0.3, 0.2, 1}, 114.6 + 17.2 * std::sin(2 * pi * t / 4.83 + glm::radians(57.3)));
  glm::dmat4 shade = T(0, 0.05, 0) * glm::scale(I, glm::dvec3(0.4));
  return joint1 * joint2 * joint3 * shade;
}

TEST(Luxo, FocusAndAxisFollowTheHierarchy) {
  for (double t : {0.0, 0.7, 3.3, 10.0, 123.4}) {
    Scene scene = makeLuxoScene({8, t});
    Light lamp = scene.resolveLights()[luxo::kLampLight];
    glm::dmat4 M = shadeMatrixByHand(t);
    glm::dvec3 focus(M * glm::dvec4(0, Paraboloid::focusHeight(), 0, 1));
    glm::dvec3 axis = glm::normalize(glm::dvec3(M * glm::dvec4(0, 1, 0, 0)));
    glm::dvec3 rim(M * glm::dvec4(1.5, 2.25, 0, 1));
    EXPECT_NEAR(glm::length(glm::dvec3(lamp.position) - focus), 0.0, 1e-5) << "t = " << t;
    EXPECT_EQ(lamp.position.w, 1.0f);
    EXPECT_NEAR(glm::length(glm::dvec3(lamp.coneAxis) - axis), 0.0, 1e-5) << "t = " << t;
    EXPECT_NEAR(lamp.coneCos, glm::dot(glm::normalize(rim - focus), axis), 1e-5);
    EXPECT_NEAR(lamp.coneCos, Paraboloid(1.5).openingCosine(), 1e-5);  // a uniform scale keeps the angle
  }
}

TEST(Luxo, TheShadeDrawsWithTheMatrixTheLightUses) {
  Scene scene = makeLuxoScene({8, 2.5});
  Object* shade = scene.find(luxo::kShade);
  ASSERT_NE(shade, nullptr);
  for (const DrawItem& d : scene.collectDraws()) {
    if (d.object != shade) continue;
    glm::dvec4 focus = d.M * glm::dvec4(0, 0.25, 0, 1);
    glm::dvec4 light(scene.resolveLights()[luxo::kLampLight].position);
    EXPECT_NEAR(glm::length(glm::dvec3(focus - light)), 0.0, 1e-6);
    return;
  }
  FAIL() << "the shade was not drawn";
}

TEST(Luxo, AngleTestOnHandPlacedPoints) {
  Scene scene = makeLuxoScene({8, 1.0});
  Light lamp = scene.resolveLights()[luxo::kLampLight];
  glm::dvec3 f(lamp.position), a(lamp.coneAxis);
  // A unit vector perpendicular to the axis, to tilt away from it.
  glm::dvec3 side = glm::normalize(glm::cross(a, std::abs(a.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
  double half = std::acos(double(lamp.coneCos));
  auto at = [&](double angle, double distance) { return f + distance * (std::cos(angle) * a + std::sin(angle) * side); };
  EXPECT_TRUE(insideCone(lamp, at(0.0, 2.0)));            // on the axis
  EXPECT_TRUE(insideCone(lamp, at(half * 0.95, 3.0)));    // just inside
  EXPECT_TRUE(insideCone(lamp, at(half - 1e-4, 1.0)));    // on the cone, to rounding
  EXPECT_FALSE(insideCone(lamp, at(half * 1.05, 3.0)));   // just outside
  EXPECT_FALSE(insideCone(lamp, at(3.14159, 2.0)));       // behind the shade
  EXPECT_FALSE(insideCone(lamp, at(1.5707963, 0.5)));     // beside it
  // A light without a cone reaches everything.
  Light plain = scene.lights[1];
  EXPECT_TRUE(insideCone(plain, at(3.14159, 2.0)));
}

TEST(Luxo, TheShadeIsTheLampsHousing) {
  Scene scene = makeLuxoScene({8, 0.0});
  EXPECT_EQ(scene.coneExemptMask(scene.find(luxo::kShade)), 1u << luxo::kLampLight);
  EXPECT_EQ(scene.coneExemptMask(scene.find(luxo::kBase)), 0u);
  // On the housing a point is lit from the side that faces the light, not from behind.
  Light lamp = scene.resolveLights()[luxo::kLampLight];
  glm::dvec3 f(lamp.position), a(lamp.coneAxis);
  glm::dvec3 point = f - 0.1 * a;  // near the apex, behind the focus
  glm::dvec3 inward = glm::normalize(f - point);
  EXPECT_TRUE(lightReaches(lamp, point, inward, true));
  EXPECT_FALSE(lightReaches(lamp, point, -inward, true));
  EXPECT_FALSE(lightReaches(lamp, point, inward, false));  // the plain angle test says no
}

TEST(Luxo, StructureFollowsTheSeed) {
  Scene scene = makeLuxoScene({8, 0.0});
  std::vector<std::string> names;
  for (const DrawItem& d : scene.collectDraws()) names.push_back(d.name);
  std::vector<std::string> expected{"ground", "base", "joint1.sphere", "rod1", "joint2.sphere", "rod2",
                                    "joint3.sphere", "shade"};
  EXPECT_EQ(names, expected);
  EXPECT_EQ(scene.lights.size(), 2u);
  EXPECT_TRUE(scene.collectDraws()[1].geometry->closed());   // the closed cylinder base
  EXPECT_FALSE(scene.collectDraws()[7].geometry->closed());  // the open shade
  EXPECT_NE(scene.collectDraws()[0].texture, nullptr);       // the checkerboard
}

TEST(Luxo, FramesAreDeterministicAndIndependent) {
  // The state at t comes from t alone, not from the path taken to it.
  Scene direct = makeLuxoScene({8, 7.25});
  Scene stepped = makeLuxoScene({8, 0.0});
  for (int i = 0; i < 29; ++i) stepped.animate(i * 0.25, (i + 1) * 0.25);
  std::vector<DrawItem> a = direct.collectDraws(), b = stepped.collectDraws();
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[i].M[c][r], b[i].M[c][r], 1e-6);
  }
  EXPECT_NEAR(glm::length(direct.camera.eye - stepped.camera.eye), 0.0f, 1e-5f);
  // And the camera does orbit the lamp.
  Scene later = makeLuxoScene({8, 3.0});
  EXPECT_GT(glm::length(later.camera.eye - direct.camera.eye), 0.5f);
  EXPECT_NEAR(glm::length(glm::vec2(later.camera.eye.x, later.camera.eye.z)), 6.5f, 1e-4f);
}

}  // namespace
}  // namespace motorka

namespace motorka {
namespace {

// The demo's time slider spans the scene's animation: LuxoGrandpa's longest period is the camera's
// orbit (2 pi / 0.3 rad/s); the base turns at 25.8 degrees/s (13.95 s a turn), the joints swing in
// 7.85 and 4.83 s.
TEST(AnimationSpan, LuxoGrandpasLongestPeriodAndTracksOfEachKind) {
  Scene luxo = makeLuxoScene({8, 0.0});
  ASSERT_TRUE(luxo.orbit);
  EXPECT_NEAR(luxo.animationSpan(), 2 * std::numbers::pi / double(luxo.orbit->speed), 1e-6);
  luxo.orbit.reset();
  EXPECT_NEAR(luxo.animationSpan(), 360.0 / 25.8, 1e-6);

  Track<double> swing;
  swing.amplitude = 0.3;
  swing.period = 4.5;
  EXPECT_DOUBLE_EQ(swing.span(), 4.5);
  Track<double> turn;
  turn.rate = std::numbers::pi / 2;  // a quarter turn a second
  EXPECT_DOUBLE_EQ(turn.span(true), 4.0);
  EXPECT_DOUBLE_EQ(turn.span(false), 0.0);  // a translation at a rate never comes back
  Track<glm::dvec3> keys;
  keys.keys = {{0.5, glm::dvec3(0)}, {2.75, glm::dvec3(1)}};
  EXPECT_DOUBLE_EQ(keys.span(), 2.75);
  EXPECT_DOUBLE_EQ(Track<double>{}.span(true), 0.0);
  Scene still;
  EXPECT_DOUBLE_EQ(still.animationSpan(), 0.0);
}

}  // namespace
}  // namespace motorka
