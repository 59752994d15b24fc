// LuxoGrandpa on lavapipe: reference images at three times in each shading mode, and analytic
// checks of the lamp's light (its spot on the ground, the inside and outside of its shade), and of
// texture sampling.
#include "geometry/surfaces.hpp"
#include "reference/ray_caster.hpp"
#include "scene_file/luxo_scene.hpp"
#include "support/gpu_fixture.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/geometric.hpp>

namespace motorka::test {
namespace {

constexpr uint32_t kWidth = 200, kHeight = 150;

struct ReferenceCase {
  ShadingMode shading;
  const char* mode;
  double time;
};

// Test names and failure messages show the case, not its bytes.
void PrintTo(const ReferenceCase& c, std::ostream* os) { *os << c.mode << " at t = " << c.time; }

std::string referenceName(const ReferenceCase& c) {
  char name[64];
  std::snprintf(name, sizeof name, "luxo_%s_t%.1f.png", c.mode, c.time);
  return name;
}

class LuxoReference : public GpuTest, public ::testing::WithParamInterface<ReferenceCase> {};

TEST_P(LuxoReference, MatchesTheStoredImage) {
  const ReferenceCase& c = GetParam();
  Scene scene = makeLuxoScene({24, c.time});
  scene.setShading(c.shading);
  scene.camera.aspect = float(kWidth) / float(kHeight);
  Image8 actual = renderer().render(scene, kWidth, kHeight);
  std::string name = referenceName(c);
  std::string path = referencePath(name);
  if (updatingReferences()) {
    writePng(path, actual);
    GTEST_SKIP() << "wrote reference " << path;
  }
  ASSERT_TRUE(std::filesystem::exists(path)) << "missing reference " << path
                                             << " (MOTORKA_UPDATE_REFERENCES=1 writes it; look at it before committing)";
  Image8 expected = readImage(path);
  // Lavapipe renders deterministically; the tolerance allows another LLVM's rounding of a few
  // edge pixels, never a changed picture.
  Tolerance tolerance{2, 0.002, 0.25};
  Comparison result = compareImages(actual, expected, tolerance);
  if (!result.passes(tolerance)) {
    writePng(testOutputPath("actual_" + name), actual);
    writePng(testOutputPath("diff_" + name), diffImage(actual, expected, tolerance));
  }
  EXPECT_TRUE(result.passes(tolerance)) << name << ": " << result.describe() << "; actual and diff written to "
                                        << testOutputPath("");
}

INSTANTIATE_TEST_SUITE_P(ThreeTimesThreeModes, LuxoReference,
                         ::testing::Values(ReferenceCase{ShadingMode::Phong, "phong", 0.0},
                                           ReferenceCase{ShadingMode::Phong, "phong", 2.5},
                                           ReferenceCase{ShadingMode::Phong, "phong", 7.0},
                                           ReferenceCase{ShadingMode::Gouraud, "gouraud", 0.0},
                                           ReferenceCase{ShadingMode::Gouraud, "gouraud", 2.5},
                                           ReferenceCase{ShadingMode::Gouraud, "gouraud", 7.0},
                                           ReferenceCase{ShadingMode::Npr, "npr", 0.0},
                                           ReferenceCase{ShadingMode::Npr, "npr", 2.5},
                                           ReferenceCase{ShadingMode::Npr, "npr", 7.0}),
                         [](const auto& param) {
                           return std::string(param.param.mode) + "_t" + std::to_string(int(param.param.time * 10));
                         });

TEST(ImageCompare, FailsOnAChangedPicture) {
  // The comparison itself can fail: a reference check that always passes would prove nothing.
  Image8 a(40, 30), b(40, 30);
  for (size_t i = 0; i < a.rgba.size(); ++i) a.rgba[i] = b.rgba[i] = uint8_t(i * 7);
  Tolerance t;
  EXPECT_TRUE(compareImages(a, b, t).passes(t));
  for (uint32_t x = 10; x < 20; ++x) b.set(x, 5, {0, 0, 0, 255});  // a short black line: 10 of 1200 pixels
  EXPECT_FALSE(compareImages(a, b, t).passes(t));
  EXPECT_FALSE(compareImages(a, Image8(40, 31), t).passes(t));
}

class LampLight : public GpuTest {
 protected:
  static Light& lamp(Scene& scene) { return scene.lights[luxo::kLampLight]; }
  static Image8 render(const Scene& scene, uint32_t w, uint32_t h) { return renderer().render(scene, w, h); }
};

TEST_F(LampLight, SpotOnTheGroundLiesWhereTheConeMeetsThePlane) {
  const uint32_t w = 320, h = 240;
  for (double t : {0.0, 2.0}) {
    Scene scene = makeLuxoScene({32, t});
    scene.camera.aspect = float(w) / float(h);
    // Only the ground is drawn (the lamp still places its light) and it is untextured, so the
    // lamp's contribution is the difference between two frames, one with its Le off.
    for (auto& object : scene.objects) {
      object->forEach([](Object& o) { o.visible = o.name == luxo::kGround; });
    }
    scene.find(luxo::kGround)->texture = nullptr;
    Image8 lit = render(scene, w, h);
    lamp(scene).Le = glm::vec3(0.0f);
    Image8 dark = render(scene, w, h);

    // The CPU: the pixel-centre ray meets the ground plane y = 0 inside the cone.
    Light world = scene.resolveLights()[luxo::kLampLight];
    double cpuX = 0, cpuY = 0, gpuX = 0, gpuY = 0;
    size_t cpuCount = 0, gpuCount = 0;
    for (uint32_t y = 0; y < h; ++y) {
      for (uint32_t x = 0; x < w; ++x) {
        auto a = lit.at(x, y), b = dark.at(x, y);
        int diff = std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
        if (diff > 2) {
          gpuX += x, gpuY += y, ++gpuCount;
        }
        reference::Ray ray = reference::pixelRay(scene.camera, w, h, x, y);
        if (ray.direction.y >= 0) continue;
        glm::dvec3 p = ray.origin + (-ray.origin.y / ray.direction.y) * ray.direction;
        if (std::abs(p.x) > 6 || std::abs(p.z) > 6) continue;
        if (insideCone(world, p)) {
          cpuX += x, cpuY += y, ++cpuCount;
        }
      }
    }
    ASSERT_GT(cpuCount, 500u) << "t = " << t << ": the spot should be in view";
    ASSERT_GT(gpuCount, 500u);
    double dx = gpuX / double(gpuCount) - cpuX / double(cpuCount), dy = gpuY / double(gpuCount) - cpuY / double(cpuCount);
    std::printf("t = %.1f: spot of %zu pixels (CPU %zu), centroid off by (%.2f, %.2f) px\n", t, gpuCount, cpuCount, dx, dy);
    EXPECT_LE(std::hypot(dx, dy), 2.0) << "t = " << t;
    EXPECT_NEAR(double(gpuCount), double(cpuCount), 0.03 * double(cpuCount));
  }
}

TEST_F(LampLight, LightsTheInsideOfItsShadeAndNotTheOutside) {
  const uint32_t w = 160, h = 160;
  for (double side : {1.0, -1.0}) {  // +1: looking into the opening, -1: at the back of the shade
    Scene scene = makeLuxoScene({32, 1.5});
    scene.camera.aspect = 1.0f;
    for (auto& object : scene.objects) {
      object->forEach([](Object& o) { o.visible = o.name == luxo::kShade; });
    }
    Light world = scene.resolveLights()[luxo::kLampLight];
    glm::vec3 focus(world.position);
    scene.orbit.reset();
    scene.camera.lookat = focus;
    scene.camera.eye = focus + float(side) * 2.5f * world.coneAxis;
    scene.camera.up = glm::abs(world.coneAxis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    Image8 on = render(scene, w, h);
    lamp(scene).Le = glm::vec3(0.0f);
    Image8 off = render(scene, w, h);
    std::array<uint8_t, 4> clear{uint8_t(std::lround(scene.clearColor.r * 255)), uint8_t(std::lround(scene.clearColor.g * 255)),
                                 uint8_t(std::lround(scene.clearColor.b * 255)), 255};
    size_t shadePixels = 0, brighter = 0;
    double meanGain = 0;
    for (uint32_t y = 0; y < h; ++y) {
      for (uint32_t x = 0; x < w; ++x) {
        if (off.at(x, y) == clear) continue;
        ++shadePixels;
        int gain = on.at(x, y)[0] - off.at(x, y)[0];
        meanGain += gain;
        brighter += gain > 0;
      }
    }
    ASSERT_GT(shadePixels, 2000u);
    meanGain /= double(shadePixels);
    if (side > 0) {
      EXPECT_GT(meanGain, 30.0) << "the inside of the shade is lit by the lamp";
      EXPECT_GT(double(brighter), 0.9 * double(shadePixels));
    } else {
      EXPECT_EQ(brighter, 0u) << "the outside of the shade is not lit by the lamp (mean gain " << meanGain << ")";
    }
  }
}

// A square of the course's checkerboard seen straight from above under a light along its normal:
// every pixel shows its texel's exact colour.
Scene checkerboardScene(int cells, std::shared_ptr<Texture> texture, float distance) {
  Scene scene;
  scene.clearColor = {0, 0, 0, 1};
  scene.camera.eye = {0, distance, 0};
  scene.camera.lookat = {0, 0, 0};
  scene.camera.up = {0, 0, -1};
  scene.camera.nearPlane = 0.1f;
  scene.camera.farPlane = 2 * distance;
  scene.lights.push_back({glm::vec3(0), glm::vec3(1), glm::vec4(0, 1, 0, 0)});  // directional, straight down
  auto plane = std::make_unique<Object>();
  plane->name = "board";
  plane->geometry = std::make_shared<SurfaceGeometry>(std::make_shared<Plane>(), 1, 1, false);
  plane->material = {glm::vec3(0), glm::vec3(1), glm::vec3(0), 1.0f};
  plane->texture = texture ? texture : makeCheckerboard(cells, cells);
  plane->transform.axis = {1, 0, 0};
  plane->transform.angle = -1.5707963f;
  scene.add(std::move(plane));
  return scene;
}

class Textures : public GpuTest {};

TEST_F(Textures, CheckerboardIsSampledNearest) {
  const int cells = 8;
  const uint32_t w = 256, h = 256;
  Scene scene = checkerboardScene(cells, nullptr, 2.0f);
  Image8 image = renderer().render(scene, w, h);
  std::vector<DrawItem> draws = scene.collectDraws();
  size_t checked = 0, wrong = 0;
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      auto hit = reference::intersect(draws, reference::pixelRay(scene.camera, w, h, x, y));
      if (!hit) continue;
      glm::dvec3 local(glm::dmat4(draws[0].Minv) * glm::dvec4(hit->position, 1.0));
      double u = (local.x + 1) / 2 * cells, v = (local.y + 1) / 2 * cells;
      if (std::abs(u - std::round(u)) < 0.1 || std::abs(v - std::round(v)) < 0.1) continue;  // cell edges
      bool yellow = ((int(u) ^ int(v)) & 1) == 0;
      auto expected = yellow ? std::array<uint8_t, 4>{255, 255, 0, 255} : std::array<uint8_t, 4>{0, 0, 255, 255};
      ++checked;
      wrong += image.at(x, y) != expected;
    }
  }
  EXPECT_GT(checked, 10000u);
  EXPECT_EQ(wrong, 0u);
}

TEST_F(Textures, MipmapsAverageAMinifiedCheckerboard) {
  // 64 x 64 cells squeezed into about 20 x 20 pixels: with trilinear mipmaps every pixel is close
  // to the cells' mean (127, 127, 127); nearest sampling without mipmaps aliases to pure colours.
  auto fine = makeCheckerboard(64, 64);
  auto mipmapped = std::make_shared<Texture>(*fine);
  mipmapped->filter = TextureFilter::Trilinear;
  mipmapped->mipmaps = true;
  const uint32_t w = 64, h = 64;
  for (bool mip : {true, false}) {
    Scene scene = checkerboardScene(64, mip ? mipmapped : fine, 6.5f);
    Image8 image = renderer().render(scene, w, h);
    size_t board = 0, grey = 0;
    for (uint32_t y = 0; y < h; ++y) {
      for (uint32_t x = 0; x < w; ++x) {
        auto p = image.at(x, y);
        if (p == std::array<uint8_t, 4>{0, 0, 0, 255}) continue;
        ++board;
        grey += std::abs(p[0] - 128) <= 24 && std::abs(p[1] - 128) <= 24 && std::abs(p[2] - 128) <= 24;
      }
    }
    ASSERT_GT(board, 200u);
    if (mip) {
      EXPECT_GT(double(grey), 0.8 * double(board));
    } else {
      EXPECT_LT(double(grey), 0.05 * double(board));
    }
  }
}

// The depth pass draws each caster as coarse as its view's texels allow (geometry/coarse_grids.hpp,
// within a quarter texel). LuxoGrandpa's closed cylinders (the base and both rods) are straight
// along their axis and flat across their caps, and its spheres and shade are small enough in the
// map for half their rows: the casters need well under half their triangles, and the frame
// changes in a few pixels on the shadows' edges.
class CoarseCasters : public GpuTest {};

TEST_F(CoarseCasters, LuxoGrandpaCastsTheSameShadowsWithFewerTriangles) {
  const uint32_t w = 640, h = 480;
  for (double t : {0.0, 3.0, 6.0}) {
    Scene scene = makeLuxoScene({32, t});
    scene.camera.aspect = float(w) / float(h);
    render::RenderOptions whole;
    whole.coarseCasters = false;
    Image8 full = renderer().render(scene, w, h, whole);
    const render::FrameStats fullStats = renderer().lastFrame();
    Image8 coarse = renderer().render(scene, w, h);
    const render::FrameStats coarseStats = renderer().lastFrame();
    ASSERT_EQ(coarseStats.shadowDraws, fullStats.shadowDraws) << "t = " << t;
    ASSERT_EQ(fullStats.shadowDraws, 7u) << "t = " << t << ": every part of the lamp casts";
    // At least the cylinders' saving: 32 around and 8 along, 1024 triangles, cast with 192.
    EXPECT_LE(coarseStats.shadowTriangles + 3 * (1024 - 192), fullStats.shadowTriangles) << "t = " << t;
    EXPECT_LT(coarseStats.shadowTriangles, fullStats.shadowTriangles / 2) << "t = " << t;
    const size_t differing = differingPixels(full, coarse);
    std::printf("t = %.1f: caster triangles %zu -> %zu, %zu pixels differ\n", t, fullStats.shadowTriangles,
                coarseStats.shadowTriangles, differing);
    EXPECT_LE(differing, size_t(w) * h / 10000) << "t = " << t;  // 0.01% of the frame
    EXPECT_EQ(differingPixels(coarse, renderer().render(scene, w, h)), 0u) << "t = " << t << ": not deterministic";
  }
}

}  // namespace
}  // namespace motorka::test
