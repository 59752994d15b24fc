// Scene files on the device: the file and the built-in LuxoGrandpa give the same pixels, the
// orrery (a scene no C++ knows) renders validation-clean and moves, and a scene builds only the
// passes it needs.
#include "image/flip.hpp"
#include "reference/reference_renderer.hpp"
#include "scene_file/luxo_scene.hpp"
#include "scene_file/scene_builder.hpp"
#include "scene_file/scene_reader.hpp"
#include "support/gpu_fixture.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

namespace motorka {
namespace {

const std::string kSource = MOTORKA_SOURCE_DIR;

class SceneFileRender : public test::GpuTest {};

TEST_F(SceneFileRender, LuxoFromItsFileIsTheBuiltInPixelForPixel) {
  Scene fromFile = scenefile::loadSceneFile(kSource + "/scenes/luxo.json");
  Scene builtIn = makeLuxoScene({});
  for (Scene* s : {&fromFile, &builtIn}) s->camera.aspect = 4.0f / 3.0f;
  for (double t : {0.0, 2.5, 7.0, 13.3}) {
    fromFile.animate(0.0, t);
    builtIn.animate(0.0, t);
    Image8 a = renderer().render(fromFile, 160, 120);
    Image8 b = renderer().render(builtIn, 160, 120);
    EXPECT_EQ(test::differingPixels(a, b), 0u) << "t = " << t;
  }
}

TEST_F(SceneFileRender, TheOrreryRendersAndMoves) {
  Scene orrery = scenefile::loadSceneFile(kSource + "/scenes/orrery.json");
  orrery.camera.aspect = 4.0f / 3.0f;
  orrery.animate(0.0, 0.0);
  Image8 first = renderer().render(orrery, 200, 150);
  const render::FrameStats stats = renderer().lastFrame();
  EXPECT_GE(stats.drawCalls, 10u);
  EXPECT_GE(stats.texturedDraws, 3u);  // the table, the planet, the flag
  EXPECT_GE(stats.shadowViews, 1u);    // the lamp's map
  orrery.animate(0.0, 1.5);
  Image8 later = renderer().render(orrery, 200, 150);
  // The arm, the planet, the moon, the flag and the camera all move: much of the frame changes.
  EXPECT_GT(double(test::differingPixels(first, later)) / (200.0 * 150.0), 0.05);
  // Each level of the hierarchy moved its child (the moon's world position follows all four).
  auto moonAt = [&](double t) {
    orrery.animate(0.0, t);
    for (const DrawItem& d : orrery.collectDraws())
      if (d.name == "moon") return glm::dvec3(d.M[3]);
    return glm::dvec3(0.0);
  };
  EXPECT_GT(glm::length(moonAt(0.0) - moonAt(0.5)), 0.1);
}

// The same small scene with and without shadows, transparency and a texture.
Scene smallScene(bool shadows, bool glass, bool textured) {
  std::string text = std::string(R"({"camera": {"eye": [0, 2, 5], "lookat": [0, 0.5, 0]},
    "lights": [{"ambient": 0.2, "position": [2, 5, 3, 1], "shadow": ")") + (shadows ? "map" : "none") + R"("}],
    "objects": [
      {"name": "ground", "geometry": {"surface": "plane", "n": 2}, "transform": {"scale": 2, "axis": [1, 0, 0], "angle": -90})" +
                     (textured ? R"(, "texture": {"checkerboard": 4})" : "") + R"(},
      {"name": "ball", "geometry": {"surface": "sphere", "n": 16}, "transform": {"translation": [0, 1, 0], "scale": 0.5}},
      {"name": "pane", "geometry": {"surface": "plane", "n": 1}, "transform": {"translation": [0, 0.5, 1]},
       "material": {"alpha": )" + (glass ? "0.5" : "1") + R"(}}]})";
  Scene scene = scenefile::buildScene(scenefile::readSceneText(text, "small.json"), "");
  scene.camera.aspect = 4.0f / 3.0f;
  return scene;
}

TEST_F(SceneFileRender, ASceneBuildsOnlyThePassesItUses) {
  renderer().render(smallScene(false, false, false), 160, 120);
  render::FrameStats plain = renderer().lastFrame();
  EXPECT_EQ(plain.shadowViews, 0u);
  EXPECT_EQ(plain.shadowViewsSkipped, 0u);
  EXPECT_EQ(plain.shadowMapSize, 0u);
  EXPECT_EQ(plain.planarShadows, 0u);
  EXPECT_EQ(plain.transparentDraws, 0u);
  EXPECT_EQ(plain.texturedDraws, 0u);
  EXPECT_EQ(plain.drawCalls, 3u);

  renderer().render(smallScene(true, true, true), 160, 120);
  render::FrameStats full = renderer().lastFrame();
  EXPECT_GE(full.shadowViews, 1u);
  EXPECT_EQ(full.transparentDraws, 1u);
  EXPECT_EQ(full.texturedDraws, 1u);
}

}  // namespace
}  // namespace motorka

namespace motorka {
namespace {

// `--scene model.obj`: an OBJ of two squares with a red and a blue MTL material renders framed and
// lit, each square in its colour where it lies, and as the reference draws it.
TEST_F(SceneFileRender, AnObjIsASceneWithItsMtlColours) {
  const auto dir = std::filesystem::temp_directory_path() / ("motorka_obj_scene_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "two.obj") << "mtllib two.mtl\nv -1 -1 0\nv 0 -1 0\nv 0 1 0\nv -1 1 0\nv 1 -1 0\nv 1 1 0\n"
                                     "usemtl red\nf 1 2 3 4\nusemtl blue\nf 2 5 6 3\n";
  std::ofstream(dir / "two.mtl") << "newmtl red\nKd 0.9 0.1 0.1\nKs 0.3 0.3 0.3\nNs 30\nnewmtl blue\nKd 0.1 0.2 0.9\n";
  Scene scene = scenefile::loadSceneFile((dir / "two.obj").string());
  std::filesystem::remove_all(dir);
  ASSERT_EQ(scene.collectDraws().size(), 2u);
  ASSERT_EQ(scene.lights.size(), 1u);
  scene.camera.aspect = 4.0f / 3.0f;
  const Image8 image = renderer().render(scene, 160, 120);
  // The squares' centres, (-0.5, 0, 0) and (0.5, 0, 0), where the camera puts them.
  const glm::dmat4 VP = glm::dmat4(scene.camera.projection()) * scene.camera.viewDouble();
  for (const auto& [x, red] : {std::pair{-0.5, true}, std::pair{0.5, false}}) {
    const glm::dvec4 clip = VP * glm::dvec4(x, 0.0, 0.0, 1.0);
    const uint32_t px = uint32_t((clip.x / clip.w * 0.5 + 0.5) * 160), py = uint32_t((clip.y / clip.w * 0.5 + 0.5) * 120);
    const auto p = image.at(px, py);
    if (red) EXPECT_GT(int(p[0]), int(p[2]) + 60) << px << "," << py;
    else EXPECT_GT(int(p[2]), int(p[0]) + 60) << px << "," << py;
  }
  const Image8 exact = reference::toImage(reference::render(scene, 160, 120));
  EXPECT_LT(flip(exact, image).mean, 0.002);
}

}  // namespace
}  // namespace motorka
