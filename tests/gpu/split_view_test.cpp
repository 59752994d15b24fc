// The split view as the renderer draws it: one frame, one shadow pass, a colour pass per part at
// its viewport. Each part must be the frame rendered alone at the part's size in that mode, the
// dividers the divider's colour, and each part timed.
#include "scene_file/luxo_scene.hpp"
#include "support/gpu_fixture.hpp"

#include <cstdlib>
#include <stdexcept>

namespace motorka::test {
namespace {

class SplitView : public GpuTest {};

TEST_F(SplitView, EachPartIsItsModesFrameAloneAndTheDividersStayGrey) {
  constexpr uint32_t kPart = 120, kDivider = 2, kHeight = 90;
  const std::vector<ShadingMode> modes{ShadingMode::Gouraud, ShadingMode::Phong, ShadingMode::Npr};
  Scene scene = makeLuxoScene({12, 1.5});  // shadow maps and the lamp's cone light
  scene.camera.aspect = float(kPart) / float(kHeight);
  render::RenderOptions split;
  split.measureGpuTime = true;
  split.splitWidth = kPart;
  for (uint32_t i = 0; i < modes.size(); ++i) split.split.push_back({i * (kPart + kDivider), modes[i]});
  const uint32_t width = 3 * kPart + 2 * kDivider;
  const Image8 whole = renderer().render(scene, width, kHeight, split);
  const render::FrameStats stats = renderer().lastFrame();
  ASSERT_EQ(stats.splitGpuMilliseconds.size(), 3u);
  for (double ms : stats.splitGpuMilliseconds) {
    EXPECT_GT(ms, 0.0);
    EXPECT_LE(ms, stats.gpuMilliseconds + 1e-9);
  }
  EXPECT_GT(stats.shadowViews, 0u);
  for (uint32_t i = 0; i < modes.size(); ++i) {
    Scene alone = makeLuxoScene({12, 1.5});
    alone.camera.aspect = scene.camera.aspect;
    alone.setShading(modes[i]);
    const Image8 part = renderer().render(alone, kPart, kHeight);
    size_t off = 0;
    int worst = 0;
    for (uint32_t y = 0; y < kHeight; ++y) {
      for (uint32_t x = 0; x < kPart; ++x) {
        const auto a = whole.at(split.split[i].x + x, y), b = part.at(x, y);
        int d = 0;
        for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
        off += d > 0;
        worst = std::max(worst, d);
      }
    }
    EXPECT_LE(worst, 1) << "part " << i;
    EXPECT_LE(off, size_t(kPart) * kHeight / 1000) << "part " << i << ": " << off << " pixels differ";
  }
  for (uint32_t y = 0; y < kHeight; ++y) {
    for (uint32_t x : {kPart, kPart + 1, 2 * kPart + kDivider, 2 * kPart + kDivider + 1}) {
      EXPECT_EQ(whole.at(x, y), (std::array<uint8_t, 4>{230, 230, 230, 255})) << x << "," << y;
    }
  }
}

TEST_F(SplitView, PartsOutsideTheImageOrTooManyAreRefused) {
  Scene scene = makeLuxoScene({6, 0.0});
  render::RenderOptions options;
  options.splitWidth = 50;
  options.split = {{0, ShadingMode::Gouraud}, {60, ShadingMode::Phong}};
  EXPECT_THROW(renderer().render(scene, 100, 40, options), std::invalid_argument);  // 60 + 50 > 100
  options.split = {{0, ShadingMode::Gouraud}, {0, ShadingMode::Phong}, {0, ShadingMode::Npr}, {0, ShadingMode::Phong}};
  EXPECT_THROW(renderer().render(scene, 100, 40, options), std::invalid_argument);
  options.split = {{0, ShadingMode::Gouraud}, {50, ShadingMode::Phong}};
  EXPECT_NO_THROW(renderer().render(scene, 100, 40, options));
}

}  // namespace
}  // namespace motorka::test
