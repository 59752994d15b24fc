// Instanced draws (render/draw_batches.cpp): objects that share a mesh, a pipeline and a material
// are drawn by one command, and the frame is the frame of one draw per object, pixel for pixel,
// in every shading mode, with shadows, mirrored objects and blended ones.
#include "gpu/scene_builders.hpp"
#include "support/gpu_fixture.hpp"

#include <gtest/gtest.h>

namespace motorka {
namespace {

class Instancing : public test::GpuTest {};

// 36 spheres of one mesh: most alike, some of another material, some mirrored (a pipeline of
// their own), some translucent (the blended pass, back to front), over a ground.
Scene sharedSpheres(ShadowTechnique shadows, ShadingMode mode) {
  Material white{glm::vec3(0.1f), glm::vec3(0.7f), glm::vec3(0.3f), 30.0f};
  Material red = white;
  red.kd = {0.8f, 0.2f, 0.1f};
  Material glass = white;
  glass.alpha = 0.5f;
  Scene scene;
  scene.add(test::groundPlane(8.0f, white));
  auto sphere = std::make_shared<SurfaceGeometry>(std::make_shared<Sphere>(), 10, 10, true);
  for (int i = 0; i < 36; ++i) {
    const Material& m = i % 7 == 3 ? red : i % 11 == 5 ? glass : white;
    auto ball = test::sphereAt({-5.0f + 2.0f * float(i % 6), 0.6f, -5.0f + 2.0f * float(i / 6)}, 0.5f, m);
    ball->geometry = sphere;
    if (i % 5 == 1) ball->transform.scale.x = -0.5f;  // mirrored
    scene.add(std::move(ball));
  }
  Light sun;
  sun.La = glm::vec3(0.2f);
  sun.Le = glm::vec3(0.8f);
  sun.position = {2.0f, 9.0f, 4.0f, 1.0f};
  sun.shadow = shadows;
  if (shadows == ShadowTechnique::Map) {
    sun.coneAxis = glm::normalize(glm::vec3(-0.2f, -1.0f, -0.4f));
    sun.coneCos = std::cos(0.9f);
  }
  scene.lights.push_back(sun);
  scene.camera.eye = {0.0f, 9.0f, 10.0f};
  scene.camera.lookat = {0.0f, 0.0f, 0.0f};
  scene.camera.aspect = 4.0f / 3.0f;
  scene.setShading(mode);
  return scene;
}

TEST_F(Instancing, DrawsTheFrameOfOneDrawPerObject) {
  for (ShadowTechnique shadows : {ShadowTechnique::None, ShadowTechnique::Map, ShadowTechnique::Planar}) {
    for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong, ShadingMode::Npr}) {
      Scene scene = sharedSpheres(shadows, mode);
      render::RenderOptions single;
      single.instancing = false;
      const Image8 each = renderer().render(scene, 160, 120, single);
      const render::FrameStats one = renderer().lastFrame();
      const Image8 shared = renderer().render(scene, 160, 120);
      const render::FrameStats many = renderer().lastFrame();
      const std::string what = "shadows " + std::to_string(int(shadows)) + ", mode " + std::to_string(int(mode));
      EXPECT_EQ(test::differingPixels(each, shared), 0u) << what;
      EXPECT_EQ(one.instancedObjects, 0u) << what;
      EXPECT_GT(many.instancedObjects, 20u) << what;
      EXPECT_LT(many.drawCalls, one.drawCalls / 3) << what;  // 37 objects drawn by a handful of commands
      EXPECT_EQ(many.triangles, one.triangles) << what;
      EXPECT_EQ(many.transparentDraws, one.transparentDraws) << what;
    }
  }
}

}  // namespace
}  // namespace motorka
