// A soak test: 10,000 headless frames of LuxoGrandpa (shadow maps, the blended pane, planar shadows
// in turn) with the validation layer on. Resident memory and live Vulkan objects must not grow,
// and the layer must report nothing, leaked objects at device destruction included.
#include "gpu/unique.hpp"
#include "scene_file/luxo_scene.hpp"
#include "support/gpu_fixture.hpp"

#include <cstdio>
#include <fstream>
#include <unistd.h>

namespace motorka::test {
namespace {

long residentKiB() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

class Soak : public GpuTest {};

TEST_F(Soak, TenThousandFramesLeakNothing) {
  constexpr int kFrames = 10000, kWarmUp = 1000;  // the warm-up sees both scenes and every pipeline
  render::RenderOptions options;
  options.shadowMapSize = 64;  // the passes all run; the test is about leaks, not pixels
  LuxoOptions mapped, planar;
  mapped.tessellation = planar.tessellation = 8;
  mapped.glass = true;
  planar.shadows = ShadowTechnique::Planar;
  Scene scenes[2] = {makeLuxoScene(mapped), makeLuxoScene(planar)};
  long rssAfterWarmUp = 0;
  int64_t objectsAfterWarmUp = 0;
  for (int frame = 0; frame < kFrames; ++frame) {
    // The scene switches every 500 frames: targets and shadow maps are made anew each time.
    Scene& scene = scenes[(frame / 500) % 2];
    scene.animate(0.0, frame / 30.0);
    Image8 image = renderer().render(scene, 48, 36, options);
    ASSERT_EQ(image.width, 48u);
    if (frame == kWarmUp) {
      rssAfterWarmUp = residentKiB();
      objectsAfterWarmUp = gpu::liveObjects();
    }
  }
  long rssGrowth = residentKiB() - rssAfterWarmUp;
  int64_t objectGrowth = gpu::liveObjects() - objectsAfterWarmUp;
  std::printf("%d frames: resident memory grew by %ld KiB after warm-up; live Vulkan objects %lld -> %lld\n", kFrames,
              rssGrowth, static_cast<long long>(objectsAfterWarmUp), static_cast<long long>(gpu::liveObjects()));
#ifndef __SANITIZE_ADDRESS__  // ASan's quarantine holds freed memory: resident size says nothing there
  EXPECT_LT(rssGrowth, 4096) << "resident memory grows";
#endif
  EXPECT_EQ(objectGrowth, 0) << "live Vulkan objects grow";
  EXPECT_GT(objectsAfterWarmUp, 10);
}

}  // namespace
}  // namespace motorka::test
