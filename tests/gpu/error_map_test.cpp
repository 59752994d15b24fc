// FLIP error maps on the device: the highlight sphere drawn per-vertex at a fine tessellation loses
// its highlight, and its error map is brightest there; Phong at N = 256 has less error than
// Gouraud at N = 4; the map's colours are magma's.
#include "image/error_map.hpp"
#include "reference/ray_caster.hpp"
#include "support/gpu_fixture.hpp"

#include <algorithm>
#include <gtest/gtest.h>
#include <numeric>

namespace motorka {
namespace {

class ErrorMap : public test::GpuTest {};

struct Mapped {
  FlipResult flip;
  Image8 truth, frame, map;
};

Mapped mapOf(ShadingMode mode, int n, uint32_t w, uint32_t h, render::Renderer& renderer) {
  Scene scene = makeHighlightSphereScene(n);
  scene.setShading(mode);
  scene.camera.aspect = float(w) / float(h);
  Mapped m;
  m.truth = reference::toImage(reference::render(scene, w, h));
  m.frame = renderer.render(scene, w, h);
  m.flip = flip(m.truth, m.frame);
  m.map = errorMap(m.flip, w, h);
  return m;
}

int brightness(const Image8& image, size_t p) { return image.rgba[p * 4] + image.rgba[p * 4 + 1] + image.rgba[p * 4 + 2]; }

// The share of the `count` largest-error pixels that lie on the reference's highlight (its
// pixels brighter than halfway between the sphere's median and its peak, widened by 2 px).
double shareOnHighlight(const Mapped& m, size_t count) {
  const uint32_t w = m.truth.width, h = m.truth.height;
  std::vector<int> sphere;
  for (size_t p = 0; p < size_t(w) * h; ++p)
    if (brightness(m.truth, p) > 30) sphere.push_back(brightness(m.truth, p));
  std::nth_element(sphere.begin(), sphere.begin() + long(sphere.size() / 2), sphere.end());
  const int median = sphere[sphere.size() / 2], peak = *std::max_element(sphere.begin(), sphere.end());
  const int threshold = (median + peak) / 2;
  std::vector<bool> highlight(size_t(w) * h, false);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      if (brightness(m.truth, size_t(y) * w + x) <= threshold) continue;
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
          int xx = int(x) + dx, yy = int(y) + dy;
          if (xx >= 0 && yy >= 0 && xx < int(w) && yy < int(h)) highlight[size_t(yy) * w + size_t(xx)] = true;
        }
    }
  std::vector<size_t> order(m.flip.perPixel.size());
  std::iota(order.begin(), order.end(), 0);
  std::partial_sort(order.begin(), order.begin() + long(count), order.end(),
                    [&](size_t a, size_t b) { return m.flip.perPixel[a] > m.flip.perPixel[b]; });
  size_t on = 0;
  for (size_t i = 0; i < count; ++i) on += highlight[order[i]];
  return double(on) / double(count);
}

TEST_F(ErrorMap, GouraudLosesTheHighlightAndTheMapShowsItThere) {
  const Mapped gouraud = mapOf(ShadingMode::Gouraud, 24, 240, 180, renderer());
  const double share = shareOnHighlight(gouraud, 100);
  std::printf("Gouraud N = 24: mean FLIP %.5f, %.0f%% of the 100 largest errors on the highlight\n", gouraud.flip.mean, 100 * share);
  EXPECT_GE(share, 0.8);
  writePng(test::testOutputPath("error_map_gouraud_24.png"), gouraud.map);
}

TEST_F(ErrorMap, PhongAt256HasLessErrorThanGouraudAt4) {
  const Mapped fine = mapOf(ShadingMode::Phong, 256, 240, 180, renderer());
  const Mapped coarse = mapOf(ShadingMode::Gouraud, 4, 240, 180, renderer());
  std::printf("mean FLIP: Phong N = 256 %.5f, Gouraud N = 4 %.5f\n", fine.flip.mean, coarse.flip.mean);
  EXPECT_LT(fine.flip.mean * 10, coarse.flip.mean);
  // Each map pixel is magma at that pixel's FLIP: black-purple where the frames agree.
  size_t p = 0;
  while (p + 1 < fine.flip.perPixel.size() && fine.flip.perPixel[p] != 0.0f) ++p;
  ASSERT_EQ(fine.flip.perPixel[p], 0.0f) << "some pixel agrees exactly";
  EXPECT_EQ(fine.map.at(uint32_t(p % 240), uint32_t(p / 240)), (std::array<uint8_t, 4>{0, 0, 4, 255}));  // magma(0) * 255
}

}  // namespace
}  // namespace motorka
