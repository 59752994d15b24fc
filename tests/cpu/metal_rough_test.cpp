// glTF's metallic-roughness BRDF on the CPU (scene/metal_rough.hpp) against values worked out by
// hand from the specification's appendix B and KHR_lights_punctual: the BRDF at normal incidence,
// a metal's Fresnel, the falloff of point and spot lights, the course light's pi, sRGB, and the
// roughness a course material's shininess stands for.
#include "scene/metal_rough.hpp"

#include <gtest/gtest.h>
#include <numbers>

namespace motorka {
namespace {

constexpr double kPi = std::numbers::pi;
const glm::dvec3 kUp(0, 0, 1);

TEST(MetalRoughBrdf, AWhiteDielectricAtNormalIncidenceIsWorkedOutByHand) {
  // N = L = V: H = N, F = F0 = 0.04; roughness 1: alpha = 1, D = 1 / pi, V = 1 / ((1 + 1)(1 + 1)).
  const glm::dvec3 f = metalRoughBrdfCos(kUp, kUp, kUp, glm::dvec3(1.0), 0.0, 1.0);
  EXPECT_NEAR(f.r, (0.96 / kPi) + 0.04 * (1.0 / kPi) * 0.25, 1e-12);
  // Roughness 0.5: alpha = 0.25, D = alpha^2 / (pi alpha^4) = 1 / (pi 0.0625), V = 1 / 4 still.
  const glm::dvec3 g = metalRoughBrdfCos(kUp, kUp, kUp, glm::dvec3(1.0), 0.0, 0.5);
  EXPECT_NEAR(g.r, 0.96 / kPi + 0.04 / (kPi * 0.0625) * 0.25, 1e-9);
  // Below the horizon: nothing.
  EXPECT_EQ(metalRoughBrdfCos(kUp, kUp, -kUp, glm::dvec3(1.0), 0.0, 1.0), glm::dvec3(0.0));
}

TEST(MetalRoughBrdf, AMetalReflectsItsBaseColourAndNoDiffuse) {
  const glm::dvec3 red(0.9, 0.1, 0.05);
  const glm::dvec3 f = metalRoughBrdfCos(kUp, kUp, kUp, red, 1.0, 1.0);
  // F0 = base, no diffuse: F D V = base / pi / 4.
  EXPECT_NEAR(f.r, 0.9 / kPi / 4.0, 1e-12);
  EXPECT_NEAR(f.g, 0.1 / kPi / 4.0, 1e-12);
  // At grazing view Fresnel goes to 1 for every colour: the highlight whitens.
  const glm::dvec3 L = glm::normalize(glm::dvec3(0.999, 0, 0.045)), V = glm::normalize(glm::dvec3(-0.999, 0, 0.045));
  const glm::dvec3 grazing = metalRoughBrdfCos(kUp, V, L, red, 1.0, 0.3);
  EXPECT_GT(grazing.g / grazing.r, 0.5) << "Schlick's (1 - F0)(1 - V.H)^5 lifts the weak channels";
}

TEST(MetalRoughBrdf, RoughnessBelowTheFloorIsTheFloor) {
  const glm::dvec3 a = metalRoughBrdfCos(kUp, kUp, kUp, glm::dvec3(1.0), 0.0, 0.0);
  const glm::dvec3 b = metalRoughBrdfCos(kUp, kUp, kUp, glm::dvec3(1.0), 0.0, kMinRoughness);
  EXPECT_TRUE(std::isfinite(a.r));
  EXPECT_EQ(a, b);
}

TEST(MetalRoughLights, APhotometricPointLightFallsOffWithTheSquareInsideItsRange) {
  Light point;
  point.position = {0, 0, 2, 1};
  point.photometric = true;
  EXPECT_NEAR(lightFalloff(point, glm::dvec3(0.0)), 1.0 / 4.0, 1e-12);
  point.range = 4.0f;  // (d / range)^4 = 1 / 16: the window is 15 / 16
  EXPECT_NEAR(lightFalloff(point, glm::dvec3(0.0)), 15.0 / 16.0 / 4.0, 1e-12);
  point.range = 2.0f;  // at the range itself: nothing
  EXPECT_EQ(lightFalloff(point, glm::dvec3(0.0)), 0.0);
  point.range = 1.0f;
  EXPECT_EQ(lightFalloff(point, glm::dvec3(0.0)), 0.0);
}

TEST(MetalRoughLights, ASpotsEdgeIsSmoothFromItsInnerToItsOuterCone) {
  Light spot;
  spot.position = {0, 0, 1, 1};
  spot.photometric = true;
  spot.coneAxis = {0, 0, -1};
  spot.coneCos = float(std::cos(0.5));
  spot.innerConeCos = float(std::cos(0.2));
  EXPECT_NEAR(lightFalloff(spot, glm::dvec3(0.0)), 1.0, 1e-6);  // on the axis, 1 below
  const double angle = 0.35, x = std::tan(angle), d2 = 1.0 + x * x;
  const double t = (std::cos(angle) - double(spot.coneCos)) / (double(spot.innerConeCos) - double(spot.coneCos));
  EXPECT_NEAR(lightFalloff(spot, glm::dvec3(x, 0, 0)), t * t / d2, 1e-6);
  EXPECT_EQ(lightFalloff(spot, glm::dvec3(std::tan(0.6), 0, 0)), 0.0);
}

TEST(MetalRoughLights, ACourseLightGivesAWhiteLambertianItsLeAsItIsShown) {
  Light sun;  // the course's: Le is what a white diffuse surface facing it shows
  sun.position = {0, 0, 1, 0};
  sun.Le = glm::vec3(0.8f);
  sun.La = glm::vec3(0.0f);
  EXPECT_NEAR(lightFalloff(sun, glm::dvec3(0.0)), 1.0, 1e-12);
  EXPECT_NEAR(lightIrradiance(sun).r, kPi * srgbToLinear(0.8), 1e-6);  // Le is a float
  MetalRoughPoint white;
  const Light lights[] = {sun};
  // pi decoded(0.8) x (0.96 + 0.01) / pi: the dielectric's Fresnel keeps 3% from the Lambertian's.
  const double r = metalRough(kUp, kUp, glm::dvec3(0.0), white, lights).r;
  EXPECT_NEAR(r, srgbToLinear(0.8) * 0.97, 1e-6);
  EXPECT_NEAR(linearToSrgb(r), 0.8, 0.012) << "shown as about the Le it has";
  sun.photometric = true;  // a glTF directional light: lux, linear
  const Light lux[] = {sun};
  EXPECT_NEAR(metalRough(kUp, kUp, glm::dvec3(0.0), white, lux).r, 0.8 * 0.97 / kPi, 1e-6);
  sun.Le = glm::vec3(2.0f);  // a course Le past 1: the curve continued
  EXPECT_NEAR(lightIrradiance(sun).r, 2.0, 1e-12);  // photometric: as it is
  sun.photometric = false;
  EXPECT_GT(lightIrradiance(sun).r, kPi * 1.0);
}

TEST(MetalRoughLights, TheAmbientTermIsTheDecodedLaTimesBaseTimesOcclusion) {
  Light dark;
  dark.Le = glm::vec3(0.0f);
  dark.La = glm::vec3(0.2f);
  MetalRoughPoint p;
  p.base = {0.5, 1.0, 0.25};
  p.occlusion = 0.5;
  const Light lights[] = {dark};
  const glm::dvec3 r = metalRough(kUp, kUp, glm::dvec3(0.0), p, lights);
  EXPECT_NEAR(r.r, srgbToLinear(0.2) * 0.5 * 0.5, 1e-7);  // La decoded: a display value, as the course's
  EXPECT_NEAR(r.b, srgbToLinear(0.2) * 0.25 * 0.5, 1e-7);
}

TEST(MetalRoughColour, SrgbRoundTripsAndMatchesItsKnownPoints) {
  EXPECT_NEAR(linearToSrgb(0.5), 0.735357, 1e-6);
  EXPECT_NEAR(srgbToLinear(0.5), 0.214041, 1e-6);
  EXPECT_EQ(linearToSrgb(0.0), 0.0);
  EXPECT_NEAR(linearToSrgb(1.0), 1.0, 1e-12);
  for (double c = 0.0; c <= 1.0; c += 0.01) EXPECT_NEAR(srgbToLinear(linearToSrgb(c)), c, 1e-12);
}

TEST(MetalRoughMaterial, ACourseMaterialBecomesADielectricOfItsShininess) {
  Material m;
  m.kd = {0.2f, 0.4f, 0.6f};
  m.shininess = 30.0f;
  const Material::MetalRough r = metalRoughOf(m);
  EXPECT_EQ(r.baseColor, m.kd);
  EXPECT_EQ(r.metallic, 0.0f);
  // s = 2 / r^4 - 2, the usual equivalence, read backward.
  EXPECT_NEAR(2.0 / std::pow(double(r.roughness), 4.0) - 2.0, 30.0, 1e-3);
  m.metalRough = Material::MetalRough{{1, 0, 0}, 0.25f, 0.75f, nullptr, nullptr, 1.0f};
  EXPECT_EQ(metalRoughOf(m).roughness, 0.75f);
}

}  // namespace
}  // namespace motorka
