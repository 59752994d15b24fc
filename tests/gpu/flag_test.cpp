// The flag waved by the vertex stage equals the flag tessellated on the CPU at the same phase:
// the GLSL equation and Flag::eval agree.
#include "geometry/surfaces.hpp"
#include "scene_file/gallery_scene.hpp"
#include "support/gpu_fixture.hpp"

namespace motorka::test {
namespace {

Scene flagScene(bool onGpu, double phase) {
  Scene scene;
  scene.clearColor = {0, 0, 0, 1};
  scene.camera.eye = {1.0f, 1.5f, 3.0f};
  scene.camera.lookat = {1.0f, 0.6f, 0.0f};
  scene.camera.aspect = 4.0f / 3.0f;
  scene.lights.push_back({glm::vec3(0.1f), glm::vec3(0.9f), glm::vec4(2, 3, 4, 1)});
  FlagShape shape{2.0, 1.2, 0.15, 7.0};
  std::unique_ptr<Object> flag;
  if (onGpu) {
    flag = std::make_unique<FlagObject>(shape, 1.0);
    flag->geometry = std::make_shared<SurfaceGeometry>(std::make_shared<Flag>(shape, 0.0), 24, 64, false);
    flag->animate(0.0, phase);  // speed 1: phase = t
  } else {
    flag = std::make_unique<Object>();
    flag->geometry = std::make_shared<SurfaceGeometry>(std::make_shared<Flag>(shape, phase), 24, 64, false);
  }
  flag->name = "flag";
  flag->material = {glm::vec3(0.1f), glm::vec3(0.6f, 0.5f, 0.3f), glm::vec3(0.5f), 30.0f};
  scene.add(std::move(flag));
  return scene;
}

class FlagWave : public GpuTest {};

TEST_F(FlagWave, VertexStageMatchesCpuTessellation) {
  for (double phase : {0.0, 1.3, 4.0}) {
    Image8 gpu = renderer().render(flagScene(true, phase), 160, 120);
    Image8 cpu = renderer().render(flagScene(false, phase), 160, 120);
    Tolerance tolerance{3, 0.005, 0.3};
    Comparison c = compareImages(gpu, cpu, tolerance);
    EXPECT_TRUE(c.passes(tolerance)) << "phase " << phase << ": " << c.describe();
  }
  // And the phase matters: different phases give different pictures.
  Tolerance strict{2, 0.0, 0.0};
  EXPECT_FALSE(compareImages(renderer().render(flagScene(true, 0.0), 160, 120),
                             renderer().render(flagScene(true, 1.3), 160, 120), strict)
                   .passes(strict));
}

}  // namespace
}  // namespace motorka::test
