// View culling (scene/view_culling.hpp): a frame drawn without what the camera cannot see is the
// frame drawn with everything, pixel for pixel, at several times of animations that carry
// objects across the view's edges, with shadows cast from outside the view.
#include "scene/view_culling.hpp"
#include "scene/animated_object.hpp"
#include "scene_file/luxo_scene.hpp"
#include "scene_file/scene_builder.hpp"
#include "gpu/scene_builders.hpp"
#include "support/gpu_fixture.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <numbers>

namespace motorka {
namespace {

const std::string kSource = MOTORKA_SOURCE_DIR;

class ViewCullingRender : public test::GpuTest {
 protected:
  // Renders `scene` with culling and without; the images must agree exactly. Returns the draws culled.
  size_t checkSame(Scene& scene, double t, uint32_t width, uint32_t height, const std::string& what) {
    scene.animate(0.0, t);
    render::RenderOptions all;
    all.viewCulling = false;
    const Image8 everything = renderer().render(scene, width, height, all);
    EXPECT_EQ(renderer().lastFrame().culledDraws, 0u);
    const Image8 culled = renderer().render(scene, width, height);
    const render::FrameStats stats = renderer().lastFrame();
    EXPECT_EQ(test::differingPixels(everything, culled), 0u) << what << " at t = " << t;
    if (test::differingPixels(everything, culled) != 0) {
      writePng(test::testOutputPath("view_culling_" + what + ".png"), culled);
      writePng(test::testOutputPath("view_culling_" + what + "_all.png"), everything);
    }
    return stats.culledDraws;
  }
};

// The orrery through a narrow lens: its arm, planet, moon and flag swing in and out of the
// picture, and the lamp's shadow map is drawn from casters the camera does not see.
TEST_F(ViewCullingRender, TheOrreryThroughANarrowLensIsUnchanged) {
  size_t culled = 0;
  for (bool shadows : {true, false}) {
    Scene orrery = scenefile::loadSceneFile(kSource + "/scenes/orrery.json");
    if (!shadows) {
      for (Light& l : orrery.lights) l.shadow = ShadowTechnique::None;  // nothing kept to cast
    }
    orrery.camera.aspect = 4.0f / 3.0f;
    orrery.camera.fov = 0.35f;
    for (double t : {0.0, 0.7, 1.9, 3.1, 4.4, 6.0}) culled += checkSame(orrery, t, 160, 120, shadows ? "orrery" : "orrery_unshadowed");
  }
  EXPECT_GT(culled, 0u) << "the narrow view left nothing out: the test shows nothing";
}

// LuxoGrandpa with each shadow technique and the glass, the camera close to the lamp so that
// the head, the base and the glass leave the picture as it moves.
TEST_F(ViewCullingRender, LuxoCloseUpIsUnchangedWithEveryShadow) {
  for (ShadowTechnique shadows : {ShadowTechnique::Map, ShadowTechnique::Planar, ShadowTechnique::None}) {
    Scene luxo = makeLuxoScene({24, 0.0, shadows, LampShadow::Cone, true});
    luxo.camera.aspect = 1.0f;
    luxo.camera.fov = 0.3f;
    size_t culled = 0;
    for (double t : {0.0, 1.5, 4.0, 9.0}) culled += checkSame(luxo, t, 120, 120, "luxo_" + std::to_string(int(shadows)));
    EXPECT_GT(culled, 0u) << "shadows " << int(shadows);
  }
}

// A row of spheres crossing the view's left edge, lit by a cone light with a map and by a
// planar-shadowed light: spheres outside the view still shadow the ground inside it.
TEST_F(ViewCullingRender, CastersOutsideTheViewStillShadow) {
  Material white{glm::vec3(0.1f), glm::vec3(0.7f), glm::vec3(0.2f), 20.0f};
  for (ShadowTechnique shadows : {ShadowTechnique::Map, ShadowTechnique::Planar}) {
    Scene scene;
    scene.add(test::groundPlane(20.0f, white));
    auto row = std::make_unique<AnimatedObject>();
    row->name = "row";
    row->tracks.translation = Track<glm::dvec3>{};
    row->tracks.translation->rate = glm::dvec3(1.5, 0.0, 0.0);
    for (int i = 0; i < 12; ++i) row->add(test::sphereAt({-10.0f + 2.0f * float(i), 1.0f, 0.0f}, 0.6f, white, 12));
    scene.add(std::move(row));
    Light sun;
    sun.La = glm::vec3(0.2f);
    sun.Le = glm::vec3(0.8f);
    sun.position = {-12.0f, 6.0f, 0.0f, 1.0f};  // low, from the left: shadows fall to the right
    sun.shadow = shadows;
    if (shadows == ShadowTechnique::Map) {
      sun.coneAxis = glm::normalize(glm::vec3(1.0f, -0.45f, 0.0f));
      sun.coneCos = std::cos(0.35f);
    }
    scene.lights.push_back(sun);
    scene.camera.eye = {3.0f, 6.0f, 6.0f};
    scene.camera.lookat = {3.0f, 0.0f, 0.0f};
    scene.camera.fov = 0.6f;
    scene.camera.aspect = 1.0f;
    size_t culled = 0;
    for (double t : {0.0, 1.0, 2.5, 4.0}) culled += checkSame(scene, t, 120, 120, "row_" + std::to_string(int(shadows)));
    EXPECT_GT(culled, 0u);
  }
}

}  // namespace
}  // namespace motorka
