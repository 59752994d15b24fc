// glTF on the device: a textured, lit, turned cube seen by a glTF camera renders to the same
// pixels as the same scene said in a scene file (an OBJ of the loaded mesh, the material's
// numbers, the light, the camera), validation clean; and --shadows gives its light a shadow map.
#include "image/flip.hpp"
#include "reference/reference_renderer.hpp"
#include "scene_file/gltf_loader.hpp"
#include "scene_file/scene_builder.hpp"
#include "support/gltf_builder.hpp"
#include "support/gpu_fixture.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>
#include <sstream>

namespace motorka {
namespace {

using nlohmann::json;

class GltfRender : public test::GpuTest {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("motorka_gltf_gpu_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::filesystem::remove_all(dir_);
    GpuTest::TearDown();
  }
  std::filesystem::path dir_;
};

TEST_F(GltfRender, ACubeRendersAsTheSameSceneFromAFile) {
  Image8 checker(4, 4);
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x) checker.set(x, y, (x + y) % 2 ? std::array<uint8_t, 4>{250, 200, 40, 255} : std::array<uint8_t, 4>{30, 60, 200, 255});
  writePng((dir_ / "checker.png").string(), checker);

  test::GltfBuilder b;
  b.json["extensionsUsed"] = {"KHR_lights_punctual"};
  b.json["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}, {"color", {1, 0.9, 0.8}}, {"intensity", 0.9}}};
  b.add("images", {{"uri", "checker.png"}});
  b.add("samplers", {{"magFilter", 9728}, {"minFilter", 9728}});
  b.add("textures", {{"source", 0}, {"sampler", 0}});
  json cube = test::cubePrimitive(b);
  cube["material"] = b.add("materials", {{"pbrMetallicRoughness", {{"baseColorFactor", {0.9, 0.8, 0.7, 1}},
                                                                  {"baseColorTexture", {{"index", 0}}},
                                                                  {"metallicFactor", 0.25}, {"roughnessFactor", 0.5}}}});
  b.add("cameras", {{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.5}, {"zfar", 30}}}});
  const glm::dquat turn = glm::angleAxis(0.6, glm::normalize(glm::dvec3(1, 1, 0)));
  b.scene({b.add("nodes", {{"name", "cube"}, {"mesh", b.add("meshes", {{"primitives", {cube}}})},
                           {"rotation", {turn.x, turn.y, turn.z, turn.w}}, {"translation", {0, 0.5, 0}}}),
           b.add("nodes", {{"camera", 0}, {"translation", {0, 1, 6}}}),
           b.add("nodes", {{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}, {"translation", {2, 4, 3}}})});
  const std::string gltfPath = (dir_ / "cube.gltf").string();
  std::ofstream(gltfPath) << b.external("cube.bin");
  b.writeBin((dir_ / "cube.bin").string());

  // The same scene, said the other way: the mesh as an OBJ, the material's numbers as loaded.
  Scene fromGltf = scenefile::loadSceneFile(gltfPath);
  const DrawItem draw = fromGltf.collectDraws().at(0);
  std::ostringstream obj;
  const MeshData mesh = draw.geometry->mesh();
  for (const Vertex& v : mesh.vertices) {
    obj << "v " << v.position.x << ' ' << v.position.y << ' ' << v.position.z << "\nvn " << v.normal.x << ' ' << v.normal.y
        << ' ' << v.normal.z << "\nvt " << v.texcoord.x << ' ' << v.texcoord.y << '\n';
  }
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    obj << 'f';
    for (size_t k = 0; k < 3; ++k) obj << ' ' << mesh.indices[t + k] + 1 << '/' << mesh.indices[t + k] + 1 << '/' << mesh.indices[t + k] + 1;
    obj << '\n';
  }
  std::ofstream(dir_ / "cube.obj") << obj.str();
  const Material& m = draw.material;
  const Light& l = fromGltf.lights.at(0);
  const double angle = 2.0 * std::acos(turn.w) * 180.0 / glm::pi<double>();
  const glm::dvec3 axis = glm::normalize(glm::dvec3(turn.x, turn.y, turn.z));
  char text[2048];
  std::snprintf(text, sizeof text, R"({"clearColor": [0.05, 0.05, 0.07],
    "camera": {"eye": [0, 1, 6], "lookat": [0, 1, 5], "fov": %.17g, "near": 0.5, "far": 30},
    "lights": [{"ambient": [%.9g, %.9g, %.9g], "emission": [%.9g, %.9g, %.9g], "position": [2, 4, 3, 1]}],
    "objects": [{"name": "cube", "geometry": {"surface": "mesh", "path": "cube.obj", "closed": true},
      "material": {"ka": [%.9g, %.9g, %.9g], "kd": [%.9g, %.9g, %.9g], "ks": [%.9g, %.9g, %.9g], "shininess": %.9g,
                   "specularTint": %.9g},
      "texture": {"image": "checker.png", "filter": "nearest"},
      "transform": {"axis": [%.17g, %.17g, %.17g], "angle": %.17g, "translation": [0, 0.5, 0]}}]})",
                0.8 * 180.0 / glm::pi<double>(), l.La.r, l.La.g, l.La.b, l.Le.r, l.Le.g, l.Le.b, m.ka.r, m.ka.g, m.ka.b,
                m.kd.r, m.kd.g, m.kd.b, m.ks.r, m.ks.g, m.ks.b, m.shininess, m.specularTint, axis.x, axis.y, axis.z, angle);
  std::ofstream(dir_ / "cube.json") << text;
  Scene fromFile = scenefile::loadSceneFile((dir_ / "cube.json").string());

  for (Scene* s : {&fromGltf, &fromFile}) s->camera.aspect = 4.0f / 3.0f;
  fromGltf.setShading(ShadingMode::Phong);  // the course's model, as the scene file says it
  Image8 a = renderer().render(fromGltf, 160, 120);
  const render::FrameStats stats = renderer().lastFrame();
  Image8 c = renderer().render(fromFile, 160, 120);
  writePng(test::testOutputPath("gltf_cube.png"), a);
  EXPECT_EQ(stats.drawCalls, 1u);
  EXPECT_EQ(stats.texturedDraws, 1u);
  EXPECT_EQ(stats.triangles, 12u);
  // Both colours of the checkerboard show, lit: the texture and the light arrived.
  size_t yellowish = 0, bluish = 0;
  for (uint32_t y = 0; y < a.height; ++y)
    for (uint32_t x = 0; x < a.width; ++x) {
      auto p = a.at(x, y);
      yellowish += p[0] > 60 && p[0] > p[2] + 30;
      bluish += p[2] > 40 && p[2] > p[0] + 30;
    }
  EXPECT_GT(yellowish, 300u);
  EXPECT_GT(bluish, 300u);
  // Transforms are rounded to float through different routes (quaternion against axis-angle).
  EXPECT_LE(test::differingPixels(a, c), 16u);

  // Shadows asked for on the command line give the glTF's point light a map.
  fromGltf.lights[0].shadow = ShadowTechnique::Map;
  renderer().render(fromGltf, 160, 120);
  EXPECT_GE(renderer().lastFrame().shadowViews, 1u);
}

// A textured cube whose material gives no metallicFactor, as BoxTextured's does: by the
// specification it is a metal (factor 1). Its face must show the texture's colours where the
// texture puts them (a red texel left, a blue one right), in the ambient light and in the highlight,
// in every shading mode, and the reference must agree.
TEST_F(GltfRender, ATexturedMetalKeepsItsTexturesColours) {
  Image8 halves(2, 1);
  halves.set(0, 0, {220, 30, 30, 255});
  halves.set(1, 0, {30, 40, 220, 255});
  writePng((dir_ / "halves.png").string(), halves);
  test::GltfBuilder b;
  b.json["extensionsUsed"] = {"KHR_lights_punctual"};
  b.json["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}, {"color", {1, 1, 1}}, {"intensity", 1.0}}};
  b.add("images", {{"uri", "halves.png"}});
  b.add("samplers", {{"magFilter", 9728}, {"minFilter", 9728}});
  b.add("textures", {{"source", 0}, {"sampler", 0}});
  json cube = test::cubePrimitive(b);
  cube["material"] = b.add("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}, {"roughnessFactor", 0.4}}}});
  b.add("cameras", {{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.5}, {"zfar", 30}}}});
  b.scene({b.add("nodes", {{"name", "cube"}, {"mesh", b.add("meshes", {{"primitives", {cube}}})}}),
           b.add("nodes", {{"camera", 0}, {"translation", {0, 0, 6}}}),
           b.add("nodes", {{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}, {"translation", {0, 0, 4}}})});
  const std::string path = (dir_ / "metal.gltf").string();
  std::ofstream(path) << b.external("metal.bin");
  b.writeBin((dir_ / "metal.bin").string());
  Scene scene = scenefile::loadSceneFile(path);
  scene.camera.aspect = 4.0f / 3.0f;
  const Material m = scene.collectDraws().at(0).material;
  EXPECT_FLOAT_EQ(m.specularTint, 1.0f);
  EXPECT_EQ(m.kd, glm::vec3(0.0f));  // a metal has no diffuse
  EXPECT_EQ(m.ka, glm::vec3(1.0f));  // its base colour in the ambient light
  for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong, ShadingMode::Npr}) {
    scene.setShading(mode);
    const Image8 image = renderer().render(scene, 160, 120);
    writePng(test::testOutputPath("gltf_metal_" + std::to_string(int(mode)) + ".png"), image);
    // The front face spans x in [-1, 1] at distance 5: the left and right quarters of the image's
    // middle third are its red and blue halves, in the dim ambient light and in the highlight.
    for (uint32_t y : {50u, 60u, 70u}) {
      for (uint32_t x : {62u, 70u}) {
        const auto p = image.at(x, y);
        EXPECT_GT(int(p[0]), int(p[2]) + 8) << "left half, mode " << int(mode) << " at " << x << "," << y;
      }
      for (uint32_t x : {90u, 98u}) {
        const auto p = image.at(x, y);
        EXPECT_GT(int(p[2]), int(p[0]) + 8) << "right half, mode " << int(mode) << " at " << x << "," << y;
      }
    }
    if (mode == ShadingMode::Gouraud) continue;  // a face of four vertices has no highlight per vertex
    // The highlight (the light sits on the axis) takes the texture's colour: bright red left of
    // the centre, bright blue right of it (NPR: the lit tone, kd + specularTint ks).
    EXPECT_GT(int(image.at(75, 60)[0]), 120) << "mode " << int(mode);
    EXPECT_GT(int(image.at(85, 60)[2]), 120) << "mode " << int(mode);
    const Image8 exact = reference::toImage(reference::render(scene, 160, 120));
    EXPECT_LT(flip(exact, image).mean, 0.002) << "mode " << int(mode);
  }
}

}  // namespace
}  // namespace motorka
