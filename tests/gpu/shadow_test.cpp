// Shadows against analytic answers: the shadow of a sphere on a plane from a point light (the
// exact region where the segment to the light meets the sphere), with shadow maps (a point light's
// cube and a cone light's perspective map) and with the seed's planar shadows; no acne on a lit
// plane; no gap where an object rests on the plane.
#include "gpu/scene_builders.hpp"
#include "reference/ray_caster.hpp"
#include "scene/shading_model.hpp"
#include "scene/shadow_resolution.hpp"
#include "support/gpu_fixture.hpp"

#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

namespace motorka::test {
namespace {

// Every test runs at each of these sizes: the shadow maps are sized to the image, so each size
// gets maps of its own.
struct ImageSize {
  uint32_t w, h;
};
const Material kGround{glm::vec3(0.1f), glm::vec3(0.8f), glm::vec3(0.0f), 1.0f};
const Material kBall{glm::vec3(0.1f), glm::vec3(0.6f, 0.3f, 0.2f), glm::vec3(0.2f), 20.0f};

struct ShadowSetup {
  glm::vec3 centre;
  float radius;
  glm::vec4 light;
  glm::vec3 eye, lookat;
  float coneCos = -2.0f;  // > -1: a cone light aimed at the shadow
};

Scene shadowScene(const ShadowSetup& s, ShadowTechnique technique, ImageSize size) {
  Scene scene;
  scene.clearColor = {0, 0, 0, 1};
  scene.camera.eye = s.eye;
  scene.camera.lookat = s.lookat;
  scene.camera.aspect = float(size.w) / float(size.h);
  scene.camera.nearPlane = 0.1f;
  scene.camera.farPlane = 50.0f;
  Light light{glm::vec3(0.2f), glm::vec3(0.9f), s.light};
  if (s.coneCos > -1.0f) {
    light.coneCos = s.coneCos;
    glm::vec3 shadowCentre = s.centre - (glm::vec3(s.light) - s.centre) * (s.centre.y / (s.light.y - s.centre.y));
    light.coneAxis = glm::normalize(shadowCentre - glm::vec3(s.light));
  }
  light.shadow = technique;
  scene.lights.push_back(light);
  scene.add(groundPlane(8.0f, kGround));
  scene.add(sphereAt(s.centre, s.radius, kBall));
  return scene;
}

// Per pixel: -1 not a visible ground point (sphere, sky), 0 lit ground, 1 ground in the exact shadow.
std::vector<int> analyticShadow(const Scene& scene, const ShadowSetup& s, ImageSize size) {
  const uint32_t kW = size.w, kH = size.h;
  std::vector<int> mask(size_t(kW) * kH, -1);
  std::vector<DrawItem> draws = scene.collectDraws();
  glm::dvec3 L(s.light), c(s.centre);
  for (uint32_t y = 0; y < kH; ++y) {
    for (uint32_t x = 0; x < kW; ++x) {
      auto hit = reference::intersect(draws, reference::pixelRay(scene.camera, kW, kH, x, y));
      if (!hit || draws[size_t(hit->item)].name != "ground") continue;
      glm::dvec3 p = hit->position, d = L - p;
      double t = std::clamp(glm::dot(c - p, d) / glm::dot(d, d), 0.0, 1.0);
      bool shadowed = glm::length(p + t * d - c) < double(s.radius);
      mask[size_t(y) * kW + x] = shadowed ? 1 : 0;
    }
  }
  return mask;
}

double luminance(const std::array<uint8_t, 4>& p) { return 0.25 * p[0] + 0.5 * p[1] + 0.25 * p[2]; }

class Shadows : public GpuTest, public ::testing::WithParamInterface<ImageSize> {
 protected:
  const uint32_t kW = GetParam().w, kH = GetParam().h;
  Scene shadowScene(const ShadowSetup& s, ShadowTechnique technique) const {
    return test::shadowScene(s, technique, GetParam());
  }
  std::vector<int> analyticShadow(const Scene& scene, const ShadowSetup& s) const {
    return test::analyticShadow(scene, s, GetParam());
  }

  // The rendered shadow as a mask: a ground pixel is in shadow when it lost more than half of what
  // the shadowed light adds there (lit: the frame without shadows; dark: the full shadow).
  void expectAnalyticShadow(const ShadowSetup& s, ShadowTechnique technique, const char* what) {
    Scene with = shadowScene(s, technique), without = shadowScene(s, ShadowTechnique::None);
    Image8 shadowed = renderer().render(with, kW, kH);
    const uint32_t shadowMapSize = renderer().lastFrame().shadowMapSize;
    Image8 lit = renderer().render(without, kW, kH);
    Scene unlit = shadowScene(s, ShadowTechnique::None);
    unlit.lights[0].Le = glm::vec3(0.0f);
    Image8 dark = renderer().render(unlit, kW, kH);
    const double opacity = unlit.planarShadowOpacity;

    std::vector<int> truth = analyticShadow(with, s);
    size_t area = 0, xorCount = 0;
    Image8 diff(kW, kH);
    for (size_t i = 0; i < truth.size(); ++i) {
      if (truth[i] < 0) continue;
      uint32_t x = uint32_t(i % kW), y = uint32_t(i / kW);
      double a = luminance(shadowed.at(x, y)), l = luminance(lit.at(x, y));
      double full = technique == ShadowTechnique::Planar ? l * (1.0 - opacity) : luminance(dark.at(x, y));
      if (l - full < 8) continue;  // the light adds (almost) nothing here: nothing to see
      bool gpuShadow = (l - a) > 0.5 * (l - full);
      area += truth[i] == 1;
      if (gpuShadow != (truth[i] == 1)) {
        ++xorCount;
        diff.set(x, y, {255, 0, 0, 255});
      } else if (gpuShadow) {
        diff.set(x, y, {80, 80, 80, 255});
      }
    }
    double ratio = double(xorCount) / double(std::max<size_t>(area, 1));
    std::printf("%ux%u %s: analytic shadow %zu px, XOR %zu px (%.2f%%), maps of %u texels\n", kW, kH, what, area,
                xorCount, 100 * ratio, shadowMapSize);
    EXPECT_GT(area, 3000u * kW * kH / (480 * 360)) << what;
    EXPECT_LE(ratio, 0.01) << what;
    if (ratio > 0.01) {
      std::string tag = std::string(what) + "_" + std::to_string(kW) + "x" + std::to_string(kH) + ".png";
      writePng(testOutputPath("shadow_" + tag), shadowed);
      writePng(testOutputPath("shadow_xor_" + tag), diff);
    }
  }
};

const ShadowSetup kFloating{{0.0f, 1.3f, 0.0f}, 0.6f, {1.2f, 4.5f, 0.8f, 1.0f}, {0.5f, 4.5f, 5.0f}, {-0.4f, 0.2f, -0.3f}};

TEST_P(Shadows, PointLightCubeMapMatchesTheAnalyticShadow) {
  expectAnalyticShadow(kFloating, ShadowTechnique::Map, "cube");
  EXPECT_EQ(renderer().lastFrame().shadowViews, 0u);  // the last frame rendered had no shadows
}

TEST_P(Shadows, ConeLightMapMatchesTheAnalyticShadow) {
  ShadowSetup cone = kFloating;
  cone.coneCos = std::cos(0.75f);
  expectAnalyticShadow(cone, ShadowTechnique::Map, "cone");
}

TEST_P(Shadows, PlanarShadowMatchesTheAnalyticShadow) { expectAnalyticShadow(kFloating, ShadowTechnique::Planar, "planar"); }

TEST_P(Shadows, PassesExistOnlyWhenALightCastsShadows) {
  renderer().render(shadowScene(kFloating, ShadowTechnique::None), 64, 48);
  EXPECT_EQ(renderer().lastFrame().shadowViews, 0u);
  EXPECT_EQ(renderer().lastFrame().planarShadows, 0u);
  renderer().render(shadowScene(kFloating, ShadowTechnique::Map), 64, 48);
  // A point light whose only caster (the sphere) lies on one side of it: one view holds it, drawn
  // once, instead of a cube.
  EXPECT_EQ(renderer().lastFrame().shadowViews, 1u);
  EXPECT_EQ(renderer().lastFrame().shadowViewsSkipped, 0u);
  EXPECT_EQ(renderer().lastFrame().shadowDraws, 1u);
  EXPECT_GE(renderer().lastFrame().shadowMapSize, kMinShadowMapSize);
  renderer().render(shadowScene(kFloating, ShadowTechnique::Planar), 64, 48);
  EXPECT_EQ(renderer().lastFrame().shadowViews, 0u);
  EXPECT_EQ(renderer().lastFrame().planarShadows, 1u);  // the sphere, flattened
}

TEST_P(Shadows, CasterOnEverySideGetsACubeWithOnlyTheFacesThatSeeCasters) {
  // Spheres left and right of a point light: one view cannot hold them, so the light gets a cube.
  // Casters are culled by their boxes, which reach from each side face into the face toward -y:
  // faces +x, -x and -y are drawn (four caster draws), +y, +z and -z are skipped (the ground does
  // not cast). Each sphere's
  // shadow falls on the ground away from the light: the pixel under it is darker than the lit
  // frame's, and a pixel where no caster is stays as lit as without shadows.
  ShadowSetup s{{0, 1.3f, 0}, 0.4f, {0.0f, 2.0f, 0.0f, 1.0f}, {0.0f, 4.0f, 7.0f}, {0.0f, 0.0f, 0.0f}};
  Scene with = shadowScene(s, ShadowTechnique::Map), without = shadowScene(s, ShadowTechnique::None);
  for (Scene* scene : {&with, &without}) {
    scene->objects.pop_back();
    scene->add(sphereAt({-1.5f, 1.2f, 0.0f}, 0.4f, kBall));
    scene->add(sphereAt({1.5f, 1.2f, 0.0f}, 0.4f, kBall));
  }
  Image8 a = renderer().render(with, kW, kH);
  const render::FrameStats stats = renderer().lastFrame();
  Image8 b = renderer().render(without, kW, kH);
  EXPECT_EQ(stats.shadowViews, 3u);
  EXPECT_EQ(stats.shadowViewsSkipped, 3u);
  EXPECT_EQ(stats.shadowDraws, 4u);
  // The ground point under the sphere at x = 1.5 along the ray from the light: the light at
  // (0, 2, 0) through the sphere's centre (1.5, 1.2, 0) meets y = 0 at x = 3.75.
  auto pixelOf = [&](glm::dvec3 p) {
    glm::dvec4 c = glm::dmat4(with.camera.projection()) * glm::dmat4(with.camera.view()) * glm::dvec4(p, 1.0);
    return glm::uvec2(uint32_t((c.x / c.w * 0.5 + 0.5) * kW), uint32_t((c.y / c.w * 0.5 + 0.5) * kH));
  };
  for (double x : {-3.75, 3.75}) {
    glm::uvec2 p = pixelOf({x, 0.0, 0.0});
    EXPECT_LT(luminance(a.at(p.x, p.y)), luminance(b.at(p.x, p.y)) - 20) << "no shadow at x = " << x;
  }
  glm::uvec2 q = pixelOf({0.0, 0.0, 2.5});  // in front of the light: nothing casts there
  EXPECT_NEAR(luminance(a.at(q.x, q.y)), luminance(b.at(q.x, q.y)), 2.0);
}

TEST_P(Shadows, NoAcneOnALitPlane) {
  // Only the plane, lit from a low angle: nothing can shadow it, so no pixel may get darker.
  for (float coneCos : {-2.0f, std::cos(0.9f)}) {
    ShadowSetup s{{0, -5, 0}, 0.1f, {3.0f, 1.2f, 1.0f, 1.0f}, {0.0f, 3.0f, 5.0f}, {0.0f, 0.0f, 0.0f}, coneCos};
    Scene with = shadowScene(s, ShadowTechnique::Map), without = shadowScene(s, ShadowTechnique::None);
    with.objects.pop_back();  // no sphere
    without.objects.pop_back();
    with.objects[0]->castsShadow = true;  // the plane is in its own shadow map: the bias must keep it lit
    if (coneCos > -1.0f) with.lights[0].coneAxis = without.lights[0].coneAxis = glm::normalize(glm::vec3(-3.0f, -1.2f, -1.0f));
    Image8 a = renderer().render(with, kW, kH), b = renderer().render(without, kW, kH);
    size_t ground = 0, darker = 0;
    for (uint32_t y = 0; y < kH; ++y) {
      for (uint32_t x = 0; x < kW; ++x) {
        if (b.at(x, y) == std::array<uint8_t, 4>{0, 0, 0, 255}) continue;
        ++ground;
        darker += luminance(b.at(x, y)) - luminance(a.at(x, y)) > 2.0;
      }
    }
    std::printf("%ux%u acne (%s): %zu of %zu plane pixels darker\n", kW, kH, coneCos > -1 ? "cone" : "cube", darker,
                ground);
    EXPECT_GT(ground, 50000u * kW * kH / (480 * 360));
    EXPECT_LT(double(darker), 0.001 * double(ground));
  }
}

TEST_P(Shadows, NoContactGapUnderARestingSphere) {
  // A sphere resting on the plane, lit from the side (+x): its shadow starts at the contact point
  // and runs to -x. Left of the sphere's silhouette, in every row where the exact shadow touches
  // the silhouette, at most one lit pixel may separate the sphere from its shadow.
  for (ShadowTechnique technique : {ShadowTechnique::Map, ShadowTechnique::Planar}) {
    ShadowSetup s{{0.0f, 0.5f, 0.0f}, 0.5f, {4.0f, 2.2f, 0.3f, 1.0f}, {-0.6f, 1.2f, 4.0f}, {-0.6f, 0.3f, 0.0f}};
    Scene with = shadowScene(s, technique), without = shadowScene(s, ShadowTechnique::None);
    with.objects[0]->castsShadow = technique == ShadowTechnique::Map;  // the ground in the map too
    Image8 shadowed = renderer().render(with, kW, kH), lit = renderer().render(without, kW, kH);
    std::vector<int> truth = analyticShadow(with, s);
    std::vector<DrawItem> draws = with.collectDraws();
    int worstGap = 0, rows = 0;
    for (uint32_t y = 0; y < kH; ++y) {
      for (uint32_t x = 1; x < kW; ++x) {
        // x is the sphere's leftmost pixel in this row and x - 1 is ground in the exact shadow.
        size_t i = size_t(y) * kW + x;
        if (truth[i] != -1 || truth[i - 1] != 1) continue;
        auto hit = reference::intersect(draws, reference::pixelRay(with.camera, kW, kH, x, y));
        if (!hit || draws[size_t(hit->item)].name != "sphere") continue;
        ++rows;
        int gap = 0;
        for (uint32_t k = x - 1; k > 0 && truth[size_t(y) * kW + k] == 1; --k) {
          double a = luminance(shadowed.at(k, y)), l = luminance(lit.at(k, y));
          if (l - a > 0.25 * l) break;  // shadowed here
          ++gap;
        }
        worstGap = std::max(worstGap, gap);
        break;
      }
    }
    std::printf("%ux%u contact (%s): %d rows, widest gap %d px\n", kW, kH, technique == ShadowTechnique::Map ? "map" : "planar",
                rows, worstGap);
    EXPECT_GT(rows, 5);
    EXPECT_LE(worstGap, 1);
  }
}

// The per-pixel modes interpolate one looked-up point per light with one shadow view, in a shader
// variant with exactly as many (shadowClips). A cone light's shadow is the same, pixel for pixel,
// whether it is the only such light or the third of three, the other two dark but with their maps
// drawn; wrong indexing would look it up in another light's view.
class ShadowLights : public GpuTest {};

TEST_F(ShadowLights, TheThirdOfThreeOneViewLightsShadowsAsTheOnlyOneDoes) {
  ShadowSetup cone = kFloating;
  cone.coneCos = std::cos(0.75f);
  const ImageSize size{320, 240};
  render::RenderOptions fixed;
  fixed.shadowMapSize = 512;  // the same map for the light whatever the other views ask for
  // Phong: a dark light adds nothing there (the toon shading counts a light by N.L alone).
  for (ShadingMode mode : {ShadingMode::Phong}) {
    const char* what = "phong";
    Scene alone = shadowScene(cone, ShadowTechnique::Map, size);
    alone.setShading(mode);
    Image8 one = renderer().render(alone, size.w, size.h, fixed);
    ASSERT_EQ(renderer().lastFrame().shadowViews, 1u);
    Scene three = shadowScene(cone, ShadowTechnique::Map, size);
    three.setShading(mode);
    for (glm::vec3 at : {glm::vec3(-1.5f, 4.0f, 1.0f), glm::vec3(1.0f, 4.0f, -1.5f)}) {
      Light dark{glm::vec3(0.0f), glm::vec3(0.0f), glm::vec4(at, 1.0f)};
      dark.coneCos = std::cos(0.6f);
      dark.coneAxis = glm::normalize(cone.centre - at);
      dark.shadow = ShadowTechnique::Map;
      three.lights.insert(three.lights.begin(), dark);
    }
    Image8 third = renderer().render(three, size.w, size.h, fixed);
    EXPECT_EQ(renderer().lastFrame().shadowViews, 3u) << what;
    EXPECT_EQ(differingPixels(one, third), 0u) << what;
    Scene unshadowed = shadowScene(cone, ShadowTechnique::None, size);
    unshadowed.setShading(mode);
    EXPECT_GT(differingPixels(one, renderer().render(unshadowed, size.w, size.h)), 1000u) << what << ": no shadow to compare";
  }
}

INSTANTIATE_TEST_SUITE_P(ImageSizes, Shadows, ::testing::Values(ImageSize{320, 240}, ImageSize{640, 480}, ImageSize{1280, 720}),
                         [](const ::testing::TestParamInfo<ImageSize>& size) {
                           return std::to_string(size.param.w) + "x" + std::to_string(size.param.h);
                         });

}  // namespace
}  // namespace motorka::test
