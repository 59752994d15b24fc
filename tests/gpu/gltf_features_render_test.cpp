// glTF's material and vertex features on the device, one small file each, written here: vertex
// colours, an alpha mask with its cut-out shadow, emission, KHR_materials_unlit, and a texture read
// through KHR_texture_transform, TEXCOORD_1 and a clamping sampler. Each shows the colours it must
// where it must, in every shading mode, and its Phong image matches the CPU reference (mean FLIP
// below 0.002), validation clean. A Draco-compressed cube (.glb) and a meshopt-compressed one
// render as the same cubes uncompressed; an animated cube's frame at t is the frame of the pose
// its keys give at t; a skinned cylinder bends on the GPU as the CPU skins it.
#include "image/flip.hpp"
#include "reference/reference_renderer.hpp"
#include "scene_file/scene_builder.hpp"
#include "support/draco_encode.hpp"
#include "support/meshopt_encode.hpp"
#include "support/skinned_cylinder.hpp"
#include "scene/skin.hpp"
#include "support/gltf_builder.hpp"
#include "support/gpu_fixture.hpp"

#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <glm/gtx/quaternion.hpp>
#include <gtest/gtest.h>

namespace motorka {
namespace {

using nlohmann::json;

class GltfFeatures : public test::GpuTest {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("motorka_gltf_features_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::filesystem::remove_all(dir_);
    GpuTest::TearDown();
  }
  // A camera at z = 6 looking down -z (yfov 0.8) and a white directional light shining down -z
  // (or along `lightDirection`; with `pointAt`, a point light there), around `nodes`; written and
  // loaded as a scene.
  Scene scene(test::GltfBuilder& b, std::vector<int> nodes, const std::string& name, glm::dvec3 lightDirection = {0, 0, -1},
              std::optional<glm::dvec3> pointAt = std::nullopt, const std::function<std::string()>& text = nullptr) {
    b.json["extensionsUsed"].push_back("KHR_lights_punctual");
    b.json["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"type", pointAt ? "point" : "directional"}, {"color", {1, 1, 1}}, {"intensity", 0.9}}};
    b.add("cameras", {{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.5}, {"zfar", 30}}}});
    nodes.push_back(b.add("nodes", {{"camera", 0}, {"translation", {0, 0, 6}}}));
    // The light shines down its node's -z: turn -z onto the direction.
    const glm::dquat turn = glm::rotation(glm::dvec3(0, 0, -1), glm::normalize(lightDirection));
    nodes.push_back(b.add("nodes", {{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}, {"rotation", {turn.x, turn.y, turn.z, turn.w}}}));
    if (pointAt) b.json["nodes"].back()["translation"] = {pointAt->x, pointAt->y, pointAt->z};
    b.scene(nodes);
    const std::string path = (dir_ / (name + ".gltf")).string();
    std::ofstream(path) << (text ? text() : b.embedded());
    Scene s = scenefile::loadSceneFile(path);
    s.camera.aspect = 4.0f / 3.0f;
    return s;
  }
  int texture(test::GltfBuilder& b, const Image8& image, const std::string& name, int wrap = 10497) {
    writePng((dir_ / (name + ".png")).string(), image);
    b.add("images", {{"uri", name + ".png"}});
    b.add("samplers", {{"magFilter", 9728}, {"minFilter", 9728}, {"wrapS", wrap}, {"wrapT", wrap}});
    return b.add("textures", {{"source", int(b.json["images"].size() - 1)}, {"sampler", int(b.json["samplers"].size() - 1)}});
  }
  // The Phong frame against the reference.
  void expectReferenceAgrees(Scene& s, const Image8& phong, const std::string& what) {
    const Image8 exact = reference::toImage(reference::render(s, 160, 120));
    writePng(test::testOutputPath("gltf_" + what + "_reference.png"), exact);
    EXPECT_LT(flip(exact, phong).mean, 0.002) << what;
  }
  std::filesystem::path dir_;
};

int mesh(test::GltfBuilder& b, json primitive) { return b.add("meshes", {{"primitives", {std::move(primitive)}}}); }

// The loaded glTF said as a scene file: each draw an OBJ of its mesh in world space with the
// material's numbers (every key), its texture by `textures` (the file beside it, nearest), the
// lights where they shine from and the camera. Loaded back from `dir`.
Scene sayAsSceneFile(const Scene& gltf, const std::filesystem::path& dir, const std::vector<std::string>& textures) {
  json objects = json::array();
  const std::vector<DrawItem> draws = gltf.collectDraws();
  for (size_t i = 0; i < draws.size(); ++i) {
    const DrawItem& d = draws[i];
    const MeshData m = skinnedMesh(d.geometry->mesh(), d.jointMatrices);  // posed, if skinned
    std::ofstream obj(dir / ("part" + std::to_string(i) + ".obj"));
    obj.precision(9);
    for (const Vertex& v : m.vertices) {
      const glm::dvec3 p(d.M * glm::dvec4(glm::dvec3(v.position), 1.0));
      const glm::dvec3 n = glm::normalize(normalMatrix(d.M) * glm::dvec3(v.normal));
      obj << "v " << p.x << ' ' << p.y << ' ' << p.z;
      if (!m.colours.empty()) {  // the vertex colour extension (alpha is not in it)
        const glm::vec4& c = m.colours[size_t(&v - m.vertices.data())];
        obj << ' ' << c.r << ' ' << c.g << ' ' << c.b;
      }
      obj << "\nvn " << n.x << ' ' << n.y << ' ' << n.z << "\nvt " << v.texcoord.x << ' '
          << v.texcoord.y << '\n';
    }
    for (size_t t = 0; t < m.indices.size(); t += 3) {
      obj << 'f';
      for (size_t k = 0; k < 3; ++k) obj << ' ' << m.indices[t + k] + 1 << '/' << m.indices[t + k] + 1 << '/' << m.indices[t + k] + 1;
      obj << '\n';
    }
    const Material& q = d.material;
    auto rgb = [](const glm::vec3& c) { return json::array({c.r, c.g, c.b}); };
    json object = {{"name", "part" + std::to_string(i)},
                   {"geometry", {{"surface", "mesh"}, {"path", "part" + std::to_string(i) + ".obj"}, {"closed", d.geometry->closed()}}},
                   {"material", {{"ka", rgb(q.ka)}, {"kd", rgb(q.kd)}, {"ks", rgb(q.ks)}, {"shininess", q.shininess}, {"alpha", q.alpha},
                                 {"specularTint", q.specularTint}, {"emission", rgb(q.emission)}, {"alphaCutoff", q.alphaCutoff},
                                 {"blended", q.blended}, {"unlit", q.unlit}}}};
    if (i < textures.size() && !textures[i].empty()) object["texture"] = {{"image", textures[i]}, {"filter", "nearest"}};
    objects.push_back(object);
  }
  json lights = json::array();
  for (const Light& l : gltf.resolveLights()) {
    lights.push_back({{"ambient", {l.La.r, l.La.g, l.La.b}}, {"emission", {l.Le.r, l.Le.g, l.Le.b}},
                      {"position", {l.position.x, l.position.y, l.position.z, l.position.w}}});
  }
  const Camera& c = gltf.camera;
  const json scene = {{"clearColor", {gltf.clearColor.r, gltf.clearColor.g, gltf.clearColor.b}},
                      {"camera", {{"eye", {c.eye.x, c.eye.y, c.eye.z}}, {"lookat", {c.lookat.x, c.lookat.y, c.lookat.z}},
                                  {"up", {c.up.x, c.up.y, c.up.z}}, {"fov", double(c.fov) * 180.0 / 3.14159265358979323846},
                                  {"near", c.nearPlane}, {"far", c.farPlane}}},
                      {"lights", lights}, {"objects", objects}};
  std::ofstream(dir / "said.json") << scene.dump(1);
  Scene out = scenefile::loadSceneFile((dir / "said.json").string());
  out.camera.aspect = gltf.camera.aspect;
  return out;
}

// Facing the camera: a square from (-1.5, -1.5) to (1.5, 1.5) fills the image's middle 0.45 x 0.6.
// Image pixel of world point (x, y) on the plane z = 0, seen from z = 6 with yfov 0.8.
std::pair<uint32_t, uint32_t> pixelOf(double x, double y, double z = 0.0) {
  const double f = 60.0 / std::tan(0.4) / (6.0 - z);
  return {uint32_t(80.0 + x * f), uint32_t(60.0 - y * f)};
}

TEST_F(GltfFeatures, VertexColoursMultiplyTheBaseColourInEveryMode) {
  test::GltfBuilder b;
  // Left square: float RGB corners; right: normalized unsigned byte RGBA.
  json left = test::quadPrimitive(b, -2.2f, -1.0f, -0.2f, 1.0f);
  left["attributes"]["COLOR_0"] = b.vec3s({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}});
  json right = test::quadPrimitive(b, 0.2f, -1.0f, 2.2f, 1.0f);
  const uint8_t bytes[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  right["attributes"]["COLOR_0"] = b.accessor(bytes, 16, 5121, "VEC4", 4);
  b.json["accessors"].back()["normalized"] = true;
  const int material = b.add("materials", {{"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 0.7}}}});
  left["material"] = right["material"] = material;
  Scene s = scene(b, {b.add("nodes", {{"mesh", mesh(b, left)}}), b.add("nodes", {{"mesh", mesh(b, right)}})}, "colours");
  ASSERT_FALSE(s.collectDraws().at(0).geometry->mesh().colours.empty());
  for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong, ShadingMode::Npr}) {
    s.setShading(mode);
    const Image8 image = renderer().render(s, 160, 120);
    writePng(test::testOutputPath("gltf_colours_" + std::to_string(int(mode)) + ".png"), image);
    for (double x0 : {-2.2, 0.2}) {
      // Near each corner its colour dominates: lower left red, lower right green, upper right blue.
      const auto [rx, ry] = pixelOf(x0 + 0.15, -0.85);
      const auto [gx, gy] = pixelOf(x0 + 1.85, -0.85);
      const auto [bx, by] = pixelOf(x0 + 1.85, 0.85);
      const auto [wx, wy] = pixelOf(x0 + 0.15, 0.85);
      const auto r = image.at(rx, ry), g = image.at(gx, gy), bl = image.at(bx, by), w = image.at(wx, wy);
      EXPECT_GT(int(r[0]), int(r[1]) + 60) << "red corner, mode " << int(mode) << " x0 " << x0;
      EXPECT_GT(int(g[1]), int(g[0]) + 60) << "green corner, mode " << int(mode) << " x0 " << x0;
      EXPECT_GT(int(bl[2]), int(bl[1]) + 60) << "blue corner, mode " << int(mode) << " x0 " << x0;
      EXPECT_LT(std::abs(int(w[0]) - int(w[2])), 40) << "white corner, mode " << int(mode) << " x0 " << x0;
    }
    if (mode == ShadingMode::Phong) expectReferenceAgrees(s, image, "colours");
    // Said as a scene file, the colours as an OBJ's "v x y z r g b" (opaque: alpha does not count).
    Scene said = sayAsSceneFile(s, dir_, {});
    said.setShading(mode);
    EXPECT_EQ(test::differingPixels(renderer().render(said, 160, 120), image), 0u) << "mode " << int(mode);
  }
}

TEST_F(GltfFeatures, AnAlphaMaskCutsTheSurfaceAndItsShadow) {
  test::GltfBuilder b;
  // The front square's texture: its left half kept (alpha 1), its right half cut (alpha 0.2).
  Image8 halves(2, 1);
  halves.set(0, 0, {240, 220, 40, 255});
  halves.set(1, 0, {240, 220, 40, 51});
  const int tex = texture(b, halves, "halves");
  json front = test::quadPrimitive(b, -1.0f, -1.0f, 1.0f, 1.0f);
  front["material"] = b.add("materials", {{"alphaMode", "MASK"}, {"alphaCutoff", 0.5}, {"doubleSided", true},
                                          {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", tex}}}, {"metallicFactor", 0.0}}}});
  json back = test::quadPrimitive(b, -3.0f, -2.0f, 3.0f, 2.0f, -1.0f);
  back["material"] = b.add("materials", {{"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.3, 0.9, 1}}, {"metallicFactor", 0.0}}}});
  // A point light at (-5, 0, 5): the front square's point (x, y, 0) casts onto the back square at
  // (1.2 x + 1, 1.2 y, -1), so its kept half shadows x in (-0.2, 1) there, its cut half x in (1, 2.2).
  Scene s = scene(b, {b.add("nodes", {{"mesh", mesh(b, front)}}), b.add("nodes", {{"mesh", mesh(b, back)}})}, "mask",
                  glm::dvec3(0, 0, -1), glm::dvec3(-5, 0, 5));
  const Material m = s.collectDraws().at(0).material;
  EXPECT_FLOAT_EQ(m.alphaCutoff, 0.5f);
  for (Light& l : s.lights) l.shadow = ShadowTechnique::Map;
  for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong, ShadingMode::Npr}) {
    s.setShading(mode);
    const Image8 image = renderer().render(s, 160, 120);
    writePng(test::testOutputPath("gltf_mask_" + std::to_string(int(mode)) + ".png"), image);
    const auto kept = pixelOf(-0.5, 0.0);
    const auto cut = pixelOf(0.5, 0.0);
    EXPECT_GT(int(image.at(kept.first, kept.second)[0]), 150) << "the kept half is yellow, mode " << int(mode);
    const auto through = image.at(cut.first, cut.second);
    EXPECT_LT(int(through[0]), 100) << "the cut half is not drawn, mode " << int(mode);
    EXPECT_GE(int(through[2]), int(through[0])) << "the back square (or its shadow) shows through, mode " << int(mode);
    if (mode == ShadingMode::Gouraud) continue;  // shadows per vertex: the back square has four
    // On the back square (z = -1) at y = -1.1: x = 0.6, seen through the cut half, is in the kept
    // half's shadow; x = 1.5, beside the front square, would be in the cut half's and is lit.
    const auto shadowed = pixelOf(0.6, -1.1, -1.0), lit = pixelOf(1.5, -1.1, -1.0);
    EXPECT_GT(int(image.at(lit.first, lit.second)[2]), int(image.at(shadowed.first, shadowed.second)[2]) + 40) << "mode " << int(mode);
    if (mode == ShadingMode::Phong) expectReferenceAgrees(s, image, "mask");
    // The same scene said as a scene file (alphaCutoff, the texture's alpha) draws the same pixels.
    Scene said = sayAsSceneFile(s, dir_, {"halves.png", ""});
    for (Light& l : said.lights) l.shadow = ShadowTechnique::Map;
    said.setShading(mode);
    EXPECT_EQ(test::differingPixels(renderer().render(said, 160, 120), image), 0u) << "mode " << int(mode);
  }
}

TEST_F(GltfFeatures, EmissionAndUnlitMaterialsShowTheirColoursWhateverTheLight) {
  test::GltfBuilder b;
  json glow = test::quadPrimitive(b, -2.2f, -1.0f, -0.2f, 1.0f);
  glow["material"] = b.add("materials", {{"emissiveFactor", {0.8, 0.4, 0.0}},
                                         {"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 0, 1}}, {"metallicFactor", 0.0}}}});
  json flat = test::quadPrimitive(b, 0.2f, -1.0f, 2.2f, 1.0f);
  b.json["extensionsUsed"] = {"KHR_materials_unlit"};
  flat["material"] = b.add("materials", {{"extensions", {{"KHR_materials_unlit", json::object()}}},
                                         {"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.6, 0.25, 1}}}}});
  // The light shines away from the squares' fronts: neither is lit.
  Scene s = scene(b, {b.add("nodes", {{"mesh", mesh(b, glow)}}), b.add("nodes", {{"mesh", mesh(b, flat)}})}, "emission",
                  glm::dvec3(0, 0, 1));
  for (Light& l : s.lights) l.La = glm::vec3(0.0f);
  for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong}) {
    s.setShading(mode);
    const Image8 image = renderer().render(s, 160, 120);
    writePng(test::testOutputPath("gltf_emission_" + std::to_string(int(mode)) + ".png"), image);
    const auto g = pixelOf(-1.2, 0.0), f = pixelOf(1.2, 0.0);
    const auto glowing = image.at(g.first, g.second), unlit = image.at(f.first, f.second);
    EXPECT_NEAR(int(glowing[0]), 204, 2);
    EXPECT_NEAR(int(glowing[1]), 102, 2);
    EXPECT_NEAR(int(glowing[2]), 0, 2);
    EXPECT_NEAR(int(unlit[0]), 51, 2);
    EXPECT_NEAR(int(unlit[1]), 153, 2);
    EXPECT_NEAR(int(unlit[2]), 64, 2);
    if (mode == ShadingMode::Phong) expectReferenceAgrees(s, image, "emission");
    Scene said = sayAsSceneFile(s, dir_, {});  // emission and unlit as scene-file keys
    said.setShading(mode);
    EXPECT_EQ(test::differingPixels(renderer().render(said, 160, 120), image), 0u) << "mode " << int(mode);
  }
}

TEST_F(GltfFeatures, AnEmissiveTextureMultipliesTheEmissionWhereItIs) {
  test::GltfBuilder b;
  Image8 halves(2, 1);
  halves.set(0, 0, {255, 0, 0, 255});
  halves.set(1, 0, {0, 255, 0, 255});
  const int tex = texture(b, halves, "glow");
  json quad = test::quadPrimitive(b, -1.5f, -1.0f, 1.5f, 1.0f);
  quad["material"] = b.add("materials", {{"emissiveFactor", {1.0, 0.5, 1.0}}, {"emissiveTexture", {{"index", tex}}},
                                         {"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 0, 1}}, {"metallicFactor", 0.0}}}});
  Scene s = scene(b, {b.add("nodes", {{"mesh", mesh(b, quad)}})}, "glow", glm::dvec3(0, 0, 1));  // unlit from the front
  for (Light& l : s.lights) l.La = glm::vec3(0.0f);
  ASSERT_NE(s.collectDraws().at(0).material.emissionMap, nullptr);
  for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong}) {
    s.setShading(mode);
    const Image8 image = renderer().render(s, 160, 120);
    writePng(test::testOutputPath("gltf_glow_" + std::to_string(int(mode)) + ".png"), image);
    const auto l = pixelOf(-0.75, 0.0), r = pixelOf(0.75, 0.0);
    const auto left = image.at(l.first, l.second), right = image.at(r.first, r.second);
    EXPECT_EQ(int(left[0]), 255) << "mode " << int(mode);
    EXPECT_EQ(int(left[1]), 0) << "mode " << int(mode);
    EXPECT_EQ(int(right[0]), 0) << "mode " << int(mode);
    EXPECT_NEAR(int(right[1]), 128, 1) << "mode " << int(mode);  // the factor's 0.5 times the texel's 1
    if (mode == ShadingMode::Phong) expectReferenceAgrees(s, image, "glow");
  }
}

TEST_F(GltfFeatures, TextureTransformSecondCoordinateSetAndClampingAreApplied) {
  test::GltfBuilder b;
  // Four texels, red green / blue white; the square reads TEXCOORD_1, scaled by 0.5 in u and
  // offset by 0.5: only the right column (green over white). Beyond v = 1 the clamp repeats the
  // last row.
  Image8 four(2, 2);
  four.set(0, 0, {220, 30, 30, 255});
  four.set(1, 0, {30, 220, 30, 255});
  four.set(0, 1, {30, 30, 220, 255});
  four.set(1, 1, {240, 240, 240, 255});
  const int tex = texture(b, four, "four", 33071);
  json quad = test::quadPrimitive(b, -1.5f, -1.5f, 1.5f, 1.5f);
  quad["attributes"]["TEXCOORD_1"] = b.vec2s({{0, 1.5f}, {1, 1.5f}, {1, 0}, {0, 0}});
  b.json["extensionsUsed"] = {"KHR_texture_transform"};
  json transform = {{"offset", {0.5, 0}}, {"scale", {0.5, 1}}};
  json info = {{"index", tex}, {"texCoord", 1}, {"extensions", {{"KHR_texture_transform", transform}}}};
  quad["material"] = b.add("materials", {{"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"baseColorTexture", info}}}});
  Scene s = scene(b, {b.add("nodes", {{"mesh", mesh(b, quad)}})}, "transform");
  for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong, ShadingMode::Npr}) {
    s.setShading(mode);
    const Image8 image = renderer().render(s, 160, 120);
    writePng(test::testOutputPath("gltf_transform_" + std::to_string(int(mode)) + ".png"), image);
    // v runs from 0 at the top to 1.5 at the bottom: the top third green (row 0), the rest white.
    for (double x : {-1.2, 0.0, 1.2}) {
      const auto top = pixelOf(x, 1.2), bottom = pixelOf(x, -1.2);
      const auto t = image.at(top.first, top.second), bt = image.at(bottom.first, bottom.second);
      EXPECT_GT(int(t[1]), int(t[0]) + 60) << "green at the top, mode " << int(mode) << " x " << x;
      EXPECT_LT(std::abs(int(bt[0]) - int(bt[1])), 20) << "white at the bottom, mode " << int(mode) << " x " << x;
      EXPECT_LT(std::abs(int(bt[1]) - int(bt[2])), 20) << "white at the bottom, mode " << int(mode) << " x " << x;
    }
    if (mode == ShadingMode::Phong) expectReferenceAgrees(s, image, "transform");
  }
}

TEST_F(GltfFeatures, DracoAndMeshoptCompressedCubesRenderAsTheCubesTheyWereMadeFrom) {
  const test::CubeArrays cube = test::cubeArrays();
  std::vector<glm::vec4> colours;
  for (const glm::vec3& p : cube.p) colours.emplace_back(glm::vec3(0.5f) + 0.4f * p, 1.0f);
  const glm::dquat turn = glm::angleAxis(0.7, glm::normalize(glm::dvec3(1, 2, 0)));
  Image8 images[2];
  for (int compressed = 0; compressed < 2; ++compressed) {
    test::GltfBuilder b;
    json p;
    if (compressed) {
      p = test::dracoPrimitive(b, cube.p, cube.n, cube.uv, cube.idx, colours);
    } else {
      p = test::cubePrimitive(b);
      p["attributes"]["COLOR_0"] = b.vec4s(colours);
    }
    p["material"] = b.add("materials", {{"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 0.5}}}});
    std::vector<int> nodes{b.add("nodes", {{"mesh", mesh(b, p)}, {"rotation", {turn.x, turn.y, turn.z, turn.w}}})};
    Scene s = scene(b, nodes, compressed ? "draco" : "plain");
    if (compressed) {  // the same file as a .glb
      const std::string glb = (dir_ / "draco.glb").string();
      std::ofstream(glb, std::ios::binary) << b.glb();
      s = scenefile::loadSceneFile(glb);
      s.camera.aspect = 4.0f / 3.0f;
    }
    s.setShading(ShadingMode::Phong);
    images[compressed] = renderer().render(s, 160, 120);
    EXPECT_EQ(renderer().lastFrame().triangles, 12u);
  }
  writePng(test::testOutputPath("gltf_draco.png"), images[1]);
  EXPECT_EQ(test::differingPixels(images[0], images[1]), 0u);
  // The same cube without colours, plain and meshopt-compressed (its fallback buffer has no bytes).
  Image8 plainAndMeshopt[2];
  for (int compressed = 0; compressed < 2; ++compressed) {
    test::MeshoptFile f = test::meshoptCube(cube);
    test::GltfBuilder& b = f.builder;
    json p = compressed ? f.primitive : test::cubePrimitive(b);
    p["material"] = b.add("materials", {{"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 0.5}}}});
    const int node = b.add("nodes", {{"mesh", mesh(b, p)}, {"rotation", {turn.x, turn.y, turn.z, turn.w}}});
    Scene s = scene(b, {node}, "meshopt", {0, 0, -1}, std::nullopt, [&] { return f.embedded(); });
    s.setShading(ShadingMode::Phong);
    plainAndMeshopt[compressed] = renderer().render(s, 160, 120);
    EXPECT_EQ(renderer().lastFrame().triangles, 12u);
  }
  EXPECT_EQ(test::differingPixels(plainAndMeshopt[0], plainAndMeshopt[1]), 0u);
  EXPECT_GT(test::differingPixels(plainAndMeshopt[0], images[0]), 100u) << "without colours the cube differs";
}

TEST_F(GltfFeatures, AnAnimatedCubesFrameAtTIsItsHandComputedPose) {
  // Translation LINEAR from (-1, 0, 0) to (1, 0.5, 0) over 2 s; rotation LINEAR a half turn about z.
  auto file = [&](bool animated, glm::dvec3 at, double angle) {
    test::GltfBuilder b;
    json p = test::cubePrimitive(b);
    p["material"] = b.add("materials", {{"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.5, 0.2, 1}}, {"metallicFactor", 0.0}}}});
    const glm::dquat q = glm::angleAxis(angle, glm::dvec3(0, 0, 1));
    json node = {{"mesh", mesh(b, p)}, {"translation", {at.x, at.y, at.z}}, {"rotation", {q.x, q.y, q.z, q.w}}};
    if (animated) {
      const std::vector<float> times{0, 2};
      const int t = b.accessor(times.data(), 8, 5126, "SCALAR", 2);
      const int moves = b.vec3s({{-1, 0, 0}, {1, 0.5f, 0}});
      const int turns = b.vec4s({{0, 0, 0, 1}, {0, 0, 1, 0}});
      b.add("animations", {{"samplers", {{{"input", t}, {"output", moves}}, {{"input", t}, {"output", turns}}}},
                           {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}},
                                         {{"sampler", 1}, {"target", {{"node", 0}, {"path", "rotation"}}}}}}});
    }
    return scene(b, {b.add("nodes", node)}, animated ? "animated" : "posed", glm::dvec3(-0.3, -0.4, -1));
  };
  Scene animated = file(true, glm::dvec3(0), 0.0);
  animated.setShading(ShadingMode::Phong);  // against the course's reference below
  EXPECT_DOUBLE_EQ(animated.animationSpan(), 2.0);
  animated.animate(0.0, 0.0);
  const Image8 first = renderer().render(animated, 160, 120);
  animated.animate(0.0, 0.5);
  const Image8 later = renderer().render(animated, 160, 120);
  writePng(test::testOutputPath("gltf_animated.png"), later);
  EXPECT_GT(test::differingPixels(first, later), 500u);
  // At t = 0.5: a quarter of the way, (-0.5, 0.125, 0), and a quarter of the half turn.
  Scene posed = file(false, glm::dvec3(-0.5, 0.125, 0), 0.25 * 3.14159265358979);
  posed.setShading(ShadingMode::Phong);
  const Image8 expected = renderer().render(posed, 160, 120);
  EXPECT_LE(test::differingPixels(expected, later), 8u);  // the rotation reaches float by two routes
  expectReferenceAgrees(animated, later, "animated");
  // Past its length the animation starts again.
  animated.animate(0.0, 2.5);
  EXPECT_EQ(test::differingPixels(renderer().render(animated, 160, 120), later), 0u);
}

TEST_F(GltfFeatures, ASkinnedCylinderBendsOnTheGpuAsTheCpuSkinsIt) {
  test::GltfBuilder b;
  const int node = test::skinnedCylinder(b, 3.14159265358979 / 2, {{"pbrMetallicRoughness", {{"baseColorFactor", {0.9, 0.6, 0.3, 1}}, {"metallicFactor", 0.0}}}});
  Scene s = scene(b, {node, 1}, "skinned", glm::dvec3(-0.3, -0.5, -1), glm::dvec3(2, 3, 4));
  s.camera.eye = {0, 1, 5};
  s.camera.lookat = {0, 1, 0};
  for (Light& l : s.lights) l.shadow = ShadowTechnique::Map;  // the depth pass is skinned too
  for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong}) {
    s.setShading(mode);
    const Image8 image = renderer().render(s, 160, 120);
    writePng(test::testOutputPath("gltf_skinned_" + std::to_string(int(mode)) + ".png"), image);
    EXPECT_EQ(renderer().lastFrame().drawCalls, 2u);  // the colour pass and the light's map
    // The bent tip, at (-1, 1.3, 0), is drawn; where the unbent tip would be, (0, 1.9, 0), is not.
    auto at = [&](double x, double y) {
      const double f = 60.0 / std::tan(0.4) / 5.0;
      return image.at(uint32_t(80.0 + x * f), uint32_t(60.0 - (y - 1.0) * f));
    };
    EXPECT_GT(int(at(-0.8, 1.3)[0]), 40) << "mode " << int(mode);
    EXPECT_LT(int(at(0.0, 1.9)[0]), 30) << "mode " << int(mode);
    // The same mesh posed on the CPU, said as a scene file, draws the same picture: the two routes
    // round in float differently, by a level or two of 255 on a few pixels along the bend.
    Scene said = sayAsSceneFile(s, dir_, {});
    for (Light& l : said.lights) l.shadow = ShadowTechnique::Map;
    said.setShading(mode);
    const Image8 cpu = renderer().render(said, 160, 120);
    writePng(test::testOutputPath("gltf_skinned_cpu_" + std::to_string(int(mode)) + ".png"), cpu);
    EXPECT_LE(test::differingPixels(cpu, image), 300u) << "mode " << int(mode);
    EXPECT_LT(flip(cpu, image).mean, 0.0005) << "mode " << int(mode);
    if (mode == ShadingMode::Phong) expectReferenceAgrees(s, image, "skinned");
  }
}

}  // namespace
}  // namespace motorka
