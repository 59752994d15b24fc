// Visibility and blending: culling, the depth modes, and the blended pass against the analytic
// composite of overlapping transparent quads.
#include "gpu/scene_builders.hpp"
#include "scene_file/luxo_scene.hpp"
#include "reference/ray_caster.hpp"
#include "support/gpu_fixture.hpp"

#include <algorithm>
#include <cmath>

namespace motorka::test {
namespace {

class Visibility : public GpuTest {};

TEST_F(Visibility, CullingKeepsTheImageAndShadesFewerFragments) {
  ASSERT_TRUE(context().fragmentCounting()) << "lavapipe can count fragments";
  Scene scene = makeSliceScene(64);
  scene.objects.erase(scene.objects.begin());  // the closed sphere alone
  scene.camera.aspect = 4.0f / 3.0f;
  render::RenderOptions on, off;
  on.countFragments = off.countFragments = true;
  off.cullBackFaces = false;
  Image8 culled = renderer().render(scene, 320, 240, on);
  uint64_t culledFragments = renderer().lastFrame().fragmentInvocations;
  Image8 unculled = renderer().render(scene, 320, 240, off);
  uint64_t unculledFragments = renderer().lastFrame().fragmentInvocations;
  EXPECT_EQ(culled.rgba, unculled.rgba) << "a closed solid looks the same with and without culling";
  EXPECT_GT(culledFragments, 5000u);
  EXPECT_LT(culledFragments, unculledFragments);
  std::printf("fragments shaded: %llu culled, %llu unculled\n", static_cast<unsigned long long>(culledFragments),
              static_cast<unsigned long long>(unculledFragments));
}

TEST_F(Visibility, StandardAndReversedDepthAgreeOnAnOrdinaryScene) {
  Scene scene = makeLuxoScene({24, 1.0});
  scene.camera.aspect = 4.0f / 3.0f;
  Image8 reversed = renderer().render(scene, 200, 150);
  scene.camera.depth = DepthMode::Standard;
  Image8 standard = renderer().render(scene, 200, 150);
  Tolerance tolerance{2, 0.002, 0.2};
  Comparison c = compareImages(reversed, standard, tolerance);
  EXPECT_TRUE(c.passes(tolerance)) << c.describe();
}

// Unlit quads of known colour: ka = colour, La = 1, no Le, so each shows exactly its colour.
Material flat(glm::vec3 colour, float alpha) { return {colour, glm::vec3(0), glm::vec3(0), 1.0f, alpha}; }

struct Layer {
  glm::vec3 centre;
  glm::vec2 half;
  glm::vec3 colour;
  float alpha;
};

// The composite over the clear colour, far to near, rounded to 8 bits after each blend as the
// UNORM target does.
glm::dvec3 composite(const Scene& scene, const std::vector<std::pair<double, const Layer*>>& hits) {
  glm::dvec3 c(scene.clearColor);
  for (const auto& [t, layer] : hits) {
    c = double(layer->alpha) * glm::dvec3(layer->colour) + (1.0 - double(layer->alpha)) * c;
    c = glm::round(c * 255.0) / 255.0;
  }
  return c;
}


class Blending : public GpuTest {
 protected:
  void check(const std::vector<Layer>& layers, glm::vec3 eye) {
    Scene scene;
    scene.clearColor = {0.1f, 0.1f, 0.1f, 1.0f};
    scene.camera.eye = eye;
    scene.camera.lookat = {0, 0, -1};
    scene.camera.aspect = 1.0f;
    scene.lights.push_back({glm::vec3(1.0f), glm::vec3(0.0f), glm::vec4(0, 0, 1, 0)});
    for (const Layer& l : layers) scene.add(quadAt(l.centre, l.half, flat(l.colour, l.alpha)));
    const uint32_t size = 200;
    Image8 image = renderer().render(scene, size, size);
    EXPECT_EQ(renderer().lastFrame().transparentDraws, layers.size());

    std::vector<DrawItem> draws = scene.collectDraws();
    std::vector<int> regionAt(size_t(size) * size, -1);
    size_t checked = 0, wrong = 0, regions = 0;
    std::vector<unsigned> seenRegions;
    for (uint32_t y = 0; y < size; ++y) {
      for (uint32_t x = 0; x < size; ++x) {
        // Every quad this pixel's ray crosses, farthest first; skip pixels near any quad's edge.
        reference::Ray ray = reference::pixelRay(scene.camera, size, size, x, y);
        std::vector<std::pair<double, const Layer*>> hits;
        bool nearEdge = false;
        unsigned region = 0;
        for (size_t i = 0; i < layers.size(); ++i) {
          const Layer& l = layers[i];
          double t = (double(l.centre.z) - ray.origin.z) / ray.direction.z;
          glm::dvec3 p = ray.origin + t * ray.direction;
          double dx = std::abs(p.x - l.centre.x) - l.half.x, dy = std::abs(p.y - l.centre.y) - l.half.y;
          double pixel = 0.02;  // about two pixels at these distances
          if (std::abs(dx) < pixel || std::abs(dy) < pixel) nearEdge = true;
          if (t > 0 && dx < 0 && dy < 0) {
            hits.push_back({t, &l});
            region |= 1u << i;
          }
        }
        if (nearEdge) continue;
        std::sort(hits.begin(), hits.end(), [](auto& a, auto& b) { return a.first > b.first; });
        glm::dvec3 expected = composite(scene, hits);
        auto p = image.at(x, y);
        int error = 0;
        for (int k = 0; k < 3; ++k) error = std::max(error, std::abs(int(p[size_t(k)]) - int(std::lround(expected[k] * 255))));
        ++checked;
        wrong += error > 2;
        if (std::find(seenRegions.begin(), seenRegions.end(), region) == seenRegions.end()) seenRegions.push_back(region);
      }
    }
    regions = seenRegions.size();
    EXPECT_GT(checked, 20000u);
    EXPECT_EQ(regions, (1u << layers.size())) << "every overlap region (and the background) is in view";
    EXPECT_EQ(wrong, 0u) << "pixels off the analytic composite, eye z = " << eye.z;
    if (wrong) writePng(testOutputPath("blend_actual.png"), image);
  }
};

TEST_F(Blending, TwoQuadsGiveTheAnalyticCompositeFromEitherSide) {
  std::vector<Layer> layers{{{-0.3f, 0.0f, -0.5f}, {0.5f, 0.5f}, {0.9f, 0.1f, 0.1f}, 0.5f},
                            {{0.3f, 0.1f, -1.5f}, {0.5f, 0.5f}, {0.1f, 0.2f, 0.9f}, 0.7f}};
  check(layers, {0, 0, 2.5f});   // red in front
  check(layers, {0, 0, -4.5f});  // from behind: blue in front
}

TEST_F(Blending, ThreeQuadsGiveTheAnalyticCompositeFromEitherSide) {
  std::vector<Layer> layers{{{-0.3f, -0.2f, -0.5f}, {0.45f, 0.45f}, {0.9f, 0.2f, 0.1f}, 0.4f},
                            {{0.3f, -0.2f, -1.0f}, {0.45f, 0.45f}, {0.1f, 0.8f, 0.2f}, 0.6f},
                            {{0.0f, 0.3f, -1.5f}, {0.45f, 0.45f}, {0.2f, 0.3f, 0.95f}, 0.5f}};
  check(layers, {0, 0, 2.5f});
  check(layers, {0, 0, -4.5f});
}

TEST_F(Blending, OnlyScenesWithTransparencyGetTheBlendedPass) {
  Scene plain = makeLuxoScene({8, 0.0});
  renderer().render(plain, 64, 48);
  EXPECT_EQ(renderer().lastFrame().transparentDraws, 0u);
  LuxoOptions glass;
  glass.tessellation = 8;
  glass.glass = true;
  Scene withGlass = makeLuxoScene(glass);
  renderer().render(withGlass, 64, 48);
  EXPECT_EQ(renderer().lastFrame().transparentDraws, 1u);
}

}  // namespace
}  // namespace motorka::test
