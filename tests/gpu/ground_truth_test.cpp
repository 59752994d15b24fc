// Convergence is the test of both sides: on every bundled scene Phong's mean FLIP against the
// reference (exact geometry, exact shadows) falls strictly as the tessellation grows and is small
// at N = 512; a scene of meshes only (table.gltf) is within FLIP 0.001 at any N, since the
// reference traces the very triangles the GPU draws and only silhouette pixels can differ.
#include "image/flip.hpp"
#include "reference/reference_renderer.hpp"
#include "scene_file/gallery_scene.hpp"
#include "scene_file/luxo_scene.hpp"
#include "scene_file/gltf_loader.hpp"
#include "scene_file/scene_builder.hpp"
#include "support/gpu_fixture.hpp"

#include <cstdio>
#include <functional>
#include <gtest/gtest.h>

namespace motorka {
namespace {

const std::string kSource = MOTORKA_SOURCE_DIR;
constexpr uint32_t kW = 320, kH = 240;

class GroundTruth : public test::GpuTest {
 protected:
  double meanFlip(Scene scene) {
    scene.setShading(ShadingMode::Phong);
    scene.camera.aspect = float(kW) / float(kH);
    const Image8 truth = reference::toImage(reference::render(scene, kW, kH));
    return flip(truth, renderer().render(scene, kW, kH)).mean;
  }
};

struct Bundled {
  const char* name;
  std::function<Scene(int)> make;
};

const std::vector<Bundled>& bundledScenes() {
  static const std::vector<Bundled> scenes{
      {"luxo", [](int n) { LuxoOptions o; o.tessellation = n; return makeLuxoScene(o); }},
      {"gallery", [](int n) { GalleryOptions o; o.tessellation = n; return makeGalleryScene(o); }},
      {"slice", [](int n) { return makeSliceScene(n); }},
      {"orrery", [](int n) { return scenefile::loadSceneFile(kSource + "/scenes/orrery.json", {n}); }},
  };
  return scenes;
}

TEST_F(GroundTruth, PhongConvergesOnEveryBundledScene) {
  for (const Bundled& b : bundledScenes()) {
    std::vector<double> error;
    for (int n : {8, 32, 128, 512}) error.push_back(meanFlip(b.make(n)));
    std::printf("%-8s mean FLIP at N = 8, 32, 128, 512: %.5f %.5f %.5f %.5f\n", b.name, error[0], error[1], error[2], error[3]);
    EXPECT_LT(error[1], error[0]) << b.name;
    EXPECT_LT(error[2], error[1]) << b.name;
    EXPECT_LT(error[3], 0.002) << b.name;
  }
}

TEST_F(GroundTruth, AMeshOnlySceneMatchesItsReferenceButForSilhouettes) {
  const double error = meanFlip(scenefile::gltfScene(scenefile::loadGltf(kSource + "/scenes/table.gltf")));
  std::printf("table.gltf: mean FLIP %.6f\n", error);
  EXPECT_LT(error, 0.001);
  EXPECT_GT(error, 0.0);  // its silhouettes: a pixel centre is covered or not, so a few differ
}

}  // namespace
}  // namespace motorka
