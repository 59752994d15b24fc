// Phong at a growing tessellation converges to the ray-cast reference of LuxoGrandpa (exact
// surfaces, exact shadows): the share of pixels off by more than 5/255 falls as N grows.
#include "scene_file/luxo_scene.hpp"
#include "support/gpu_fixture.hpp"
#include "support/reference_check.hpp"

#include <cstdio>

namespace motorka::test {
namespace {

class Convergence : public GpuTest {};

TEST_F(Convergence, PhongApproachesTheReferenceAsTessellationGrows) {
  const uint32_t w = 240, h = 180;
  double previous = 1.0;
  for (int n : {6, 24, 96}) {
    LuxoOptions options;
    options.tessellation = n;
    options.time = 2.5;
    options.shadows = ShadowTechnique::None;
    Scene scene = makeLuxoScene(options);
    scene.camera.aspect = float(w) / float(h);
    ReferenceAgreement a = compareWithReference(renderer().render(scene, w, h), scene, 5, "convergence_" + std::to_string(n));
    size_t checked = 0;
    for (const auto& [item, count] : a.checked) checked += count;
    double off = double(a.totalWrong()) / double(checked);
    std::printf("N = %3d: %.3f%% of %zu interior pixels off by more than 5/255\n", n, 100 * off, checked);
    EXPECT_LT(off, previous) << "N = " << n;
    previous = off;
  }
  EXPECT_LT(previous, 0.01) << "at N = 96 Phong is within 5/255 of the exact surfaces almost everywhere";
}

}  // namespace
}  // namespace motorka::test
