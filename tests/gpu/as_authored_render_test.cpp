// glTF drawn as authored, on the device. --shading pbr, glTF's metallic-roughness BRDF
// (scene/metal_rough.hpp): a white dielectric under a photometric spot light, at the spot's centre
// and through its smooth edge; an occlusion texture darkening its texels' ambient only; a
// metallic-roughness texture the same as the factors it holds; the metallic x roughness spheres
// against the exact reference (mean FLIP below 0.002); a split view's pbr part as the frame drawn
// alone. Normal maps: a plane lit from one side is bright where its map tilts toward the light, with
// the file's tangents or generated ones, and with its texture coordinates mirrored. Points, lines,
// line loops and strips drawn where their vertices say, in their material's colour, as the
// reference rasterizes them. A morphed cube (weights from the mesh, the node and an animation) drawn
// as the cube of its hand-computed vertices. Validation clean (the fixture).
#include "image/flip.hpp"
#include "reference/reference_renderer.hpp"
#include "scene/metal_rough.hpp"
#include "scene_file/scene_builder.hpp"
#include "support/gltf_builder.hpp"
#include "support/gpu_fixture.hpp"

#include <filesystem>
#include <fstream>
#include <glm/gtx/quaternion.hpp>
#include <gtest/gtest.h>
#include <numbers>
#include <unistd.h>

namespace motorka {
namespace {

using nlohmann::json;

constexpr uint32_t kWidth = 160, kHeight = 120;

class AsAuthored : public test::GpuTest {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("motorka_as_authored_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::filesystem::remove_all(dir_);
    GpuTest::TearDown();
  }
  // A camera at z = 6 looking down -z (yfov 0.8) around `nodes` and `lights` (KHR_lights_punctual,
  // each on a node of its own given by `lightNodes`), loaded as the glTF scene a user opens.
  Scene load(test::GltfBuilder& b, std::vector<int> nodes, const std::string& name) {
    b.add("cameras", {{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.5}, {"zfar", 30}}}});
    nodes.push_back(b.add("nodes", {{"camera", 0}, {"translation", {0, 0, 6}}}));
    b.scene(nodes);
    const std::string path = (dir_ / (name + ".gltf")).string();
    std::ofstream(path) << b.embedded();
    Scene s = scenefile::loadSceneFile(path);
    s.camera.aspect = float(kWidth) / float(kHeight);
    return s;
  }
  int texture(test::GltfBuilder& b, const Image8& image, const std::string& name) {
    writePng((dir_ / (name + ".png")).string(), image);
    b.add("images", {{"uri", name + ".png"}});
    b.add("samplers", {{"magFilter", 9728}, {"minFilter", 9728}});
    return b.add("textures", {{"source", int(b.json["images"].size() - 1)}, {"sampler", int(b.json["samplers"].size() - 1)}});
  }
  // The pixel where the camera sees the point (x, y, 0) of the z = 0 plane.
  static std::pair<uint32_t, uint32_t> pixelOf(double x, double y) {
    const double t = std::tan(0.4);
    return {uint32_t((x / (6.0 * t * kWidth / kHeight) * 0.5 + 0.5) * kWidth), uint32_t((0.5 - y / (6.0 * t) * 0.5) * kHeight)};
  }
  // The point of the z = 0 plane at that pixel's centre.
  static glm::dvec3 pointAt(std::pair<uint32_t, uint32_t> pixel) {
    const double t = std::tan(0.4);
    return {((pixel.first + 0.5) / kWidth * 2.0 - 1.0) * 6.0 * t * kWidth / kHeight, (1.0 - (pixel.second + 0.5) / kHeight * 2.0) * 6.0 * t, 0.0};
  }
  std::filesystem::path dir_;
};

int mesh(test::GltfBuilder& b, json primitive) { return b.add("meshes", {{"primitives", {std::move(primitive)}}}); }

json whiteDielectric() { return {{"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 1}}, {"metallicFactor", 0.0}, {"roughnessFactor", 1.0}}}}; }

TEST_F(AsAuthored, AGltfIsDrawnInPbrAndASpotLightFallsOffAsKhrLightsPunctualSays) {
  test::GltfBuilder b;
  json quad = test::quadPrimitive(b, -3.0f, -3.0f, 3.0f, 3.0f);
  quad["material"] = b.add("materials", whiteDielectric());
  // At the spot's centre N = L = V: F = 0.04, D = 1 / pi, V = 1 / 4 at roughness 1, so the BRDF times
  // N.L is (0.96 + 0.01) / pi; the spot 2 from the plane delivers I / 4. I makes it 0.5, linear.
  const double intensity = 0.5 * 4.0 * std::numbers::pi / 0.97;
  b.json["extensionsUsed"] = {"KHR_lights_punctual"};
  b.json["extensions"]["KHR_lights_punctual"]["lights"] = {
      {{"type", "spot"}, {"intensity", intensity}, {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.5}}}}};
  const int light = b.add("nodes", {{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}, {"translation", {0, 0, 2}}});
  Scene s = load(b, {b.add("nodes", {{"mesh", mesh(b, quad)}}), light}, "spot");
  ASSERT_EQ(s.lights.size(), 1u);
  s.lights[0].La = glm::vec3(0.0f);
  bool allPbr = true;
  for (const DrawItem& d : s.collectDraws()) allPbr &= d.shading == ShadingMode::Pbr;
  EXPECT_TRUE(allPbr) << "a glTF is drawn with the BRDF it was authored for";
  const Image8 image = renderer().render(s, kWidth, kHeight);
  writePng(test::testOutputPath("pbr_spot.png"), image);
  const auto centre = pixelOf(0.0, 0.0);
  EXPECT_NEAR(int(image.at(centre.first, centre.second)[0]), int(std::lround(255.0 * linearToSrgb(0.5))), 2);
  // Through the smooth edge (tan 0.2 = 0.41 to tan 0.5 = 1.09 from the centre, 2 below the spot):
  // each pixel as the formulas give it at the point it sees; past the outer cone, black.
  const std::vector<Light> lights = s.resolveLights();
  MetalRoughPoint white;
  white.base = glm::dvec3(1.0);
  for (double x : {0.3, 0.6, 0.8, 1.0, 1.4}) {
    const auto at = pixelOf(x, 0.0);
    const glm::dvec3 p = pointAt(at);
    const glm::dvec3 V = glm::normalize(glm::dvec3(0, 0, 6) - p);
    const double expected = linearToSrgb(metalRough(glm::dvec3(0, 0, 1), V, p, white, lights).r);
    EXPECT_NEAR(double(image.at(at.first, at.second)[0]), 255.0 * expected, 3.0) << "x = " << x;
  }
  const auto outside = pixelOf(1.4, 0.0);
  EXPECT_EQ(int(image.at(outside.first, outside.second)[0]), 0);
  // The course's Phong is another model: no falloff, no Fresnel, no 1 / pi (here: saturated).
  s.setShading(ShadingMode::Phong);
  const Image8 phong = renderer().render(s, kWidth, kHeight);
  EXPECT_GT(int(phong.at(centre.first, centre.second)[0]) - int(image.at(centre.first, centre.second)[0]), 20);
}

TEST_F(AsAuthored, AnOcclusionTextureDarkensTheAmbientOfItsTexelsOnly) {
  for (double strength : {1.0, 0.5}) {
    test::GltfBuilder b;
    json quad = test::quadPrimitive(b, -2.0f, -1.0f, 2.0f, 1.0f);
    Image8 occlusion;  // left texel occluded (red 0), right open (red 255)
    occlusion.width = 2;
    occlusion.height = 1;
    occlusion.rgba = {0, 255, 255, 255, 255, 0, 0, 255};
    json material = whiteDielectric();
    material["occlusionTexture"] = {{"index", texture(b, occlusion, "occlusion")}, {"strength", strength}};
    quad["material"] = b.add("materials", material);
    b.json["extensionsUsed"] = {"KHR_lights_punctual"};
    // A light behind the quad: only the ambient term reaches its front.
    b.json["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "directional"}, {"intensity", 1.0}}};
    const int light = b.add("nodes", {{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}, {"rotation", {0, 1, 0, 0}}});
    Scene s = load(b, {b.add("nodes", {{"mesh", mesh(b, quad)}}), light}, "occlusion");
    s.lights[0].La = glm::vec3(0.25f);
    const Image8 image = renderer().render(s, kWidth, kHeight);
    writePng(test::testOutputPath("pbr_occlusion.png"), image);
    const auto left = pixelOf(-1.0, 0.0), right = pixelOf(1.0, 0.0);
    // La 0.25 is shown as 0.25 where nothing occludes it (decoded, lit, encoded).
    const double ambient = srgbToLinear(0.25);
    EXPECT_NEAR(int(image.at(left.first, left.second)[0]), int(std::lround(255.0 * linearToSrgb(ambient * (1.0 - strength)))), 2);
    EXPECT_NEAR(int(image.at(right.first, right.second)[0]), 64, 2);
    const Image8 exact = reference::toImage(reference::render(s, kWidth, kHeight));
    EXPECT_LT(flip(exact, image).mean, 0.002) << "strength " << strength;
    // Phong has no occlusion: both halves alike.
    s.setShading(ShadingMode::Phong);
    const Image8 phong = renderer().render(s, kWidth, kHeight);
    EXPECT_EQ(phong.at(left.first, left.second), phong.at(right.first, right.second));
  }
}

TEST_F(AsAuthored, AMetallicRoughnessTextureIsTheFactorsItHolds) {
  auto draw = [&](bool textured) {
    test::GltfBuilder b;
    json quad = test::quadPrimitive(b, -2.0f, -1.5f, 2.0f, 1.5f);
    json material = {{"pbrMetallicRoughness", {{"baseColorFactor", {0.9, 0.3, 0.2, 1}}, {"metallicFactor", textured ? 1.0 : 0.6},
                                               {"roughnessFactor", textured ? 1.0 : 0.4}}}};
    if (textured) {
      Image8 mr;  // green: roughness 0.4 (102), blue: metallic 0.6 (153)
      mr.width = mr.height = 1;
      mr.rgba = {0, 102, 153, 255};
      material["pbrMetallicRoughness"]["metallicRoughnessTexture"] = {{"index", texture(b, mr, "mr")}};
    }
    quad["material"] = b.add("materials", material);
    b.json["extensionsUsed"] = {"KHR_lights_punctual"};
    b.json["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}, {"intensity", 20.0}}};
    const int light = b.add("nodes", {{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}, {"translation", {0.5, 0.5, 2.5}}});
    Scene s = load(b, {b.add("nodes", {{"mesh", mesh(b, quad)}}), light}, textured ? "mr_textured" : "mr_factors");
    return renderer().render(s, kWidth, kHeight);
  };
  const Image8 factors = draw(false), textured = draw(true);
  writePng(test::testOutputPath("pbr_metallic_roughness_texture.png"), textured);
  int worst = 0;
  for (uint32_t y = 0; y < kHeight; ++y)
    for (uint32_t x = 0; x < kWidth; ++x)
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(factors.at(x, y)[c]) - int(textured.at(x, y)[c])));
  EXPECT_LE(worst, 2) << "texel values 102 / 255 and 153 / 255 against the factors 0.4 and 0.6";
  const auto centre = pixelOf(0.5, 0.5);
  EXPECT_GT(int(factors.at(centre.first, centre.second)[0]), 100) << "lit where the light is";
}

TEST_F(AsAuthored, TheMetallicRoughnessSpheresMatchTheirReferenceAndPhongDoesNot) {
  Scene s = scenefile::loadSceneFile(std::string(MOTORKA_SOURCE_DIR) + "/scenes/metal_rough.gltf");
  s.camera.aspect = float(kWidth) / float(kHeight);
  const Image8 image = renderer().render(s, 2 * kWidth, 2 * kHeight);
  writePng(test::testOutputPath("pbr_metal_rough.png"), image);
  const Image8 exact = reference::toImage(reference::render(s, 2 * kWidth, 2 * kHeight));
  writePng(test::testOutputPath("pbr_metal_rough_reference.png"), exact);
  const double pbr = flip(exact, image).mean;
  EXPECT_LT(pbr, 0.002);
  s.setShading(ShadingMode::Phong);
  const double phong = flip(exact, renderer().render(s, 2 * kWidth, 2 * kHeight)).mean;
  EXPECT_GT(phong, 10.0 * pbr) << "the course's model is measurably another: " << phong << " against " << pbr;
}

TEST_F(AsAuthored, ASplitViewsPbrPartIsThePbrFrameAlone) {
  constexpr uint32_t kPart = 120, kDivider = 2;
  Scene s = scenefile::loadSceneFile(std::string(MOTORKA_SOURCE_DIR) + "/scenes/metal_rough.gltf");
  s.camera.aspect = float(kPart) / float(kHeight);
  s.setShading(ShadingMode::Phong);
  render::RenderOptions split;
  split.splitWidth = kPart;
  split.split = {{0, ShadingMode::Phong}, {kPart + kDivider, ShadingMode::Pbr}};
  const Image8 whole = renderer().render(s, 2 * kPart + kDivider, kHeight, split);
  for (ShadingMode mode : {ShadingMode::Phong, ShadingMode::Pbr}) {
    s.setShading(mode);
    const Image8 alone = renderer().render(s, kPart, kHeight);
    const uint32_t x0 = mode == ShadingMode::Pbr ? kPart + kDivider : 0;
    int worst = 0;
    for (uint32_t y = 0; y < kHeight; ++y)
      for (uint32_t x = 0; x < kPart; ++x)
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(whole.at(x0 + x, y)[c]) - int(alone.at(x, y)[c])));
    EXPECT_LE(worst, 1) << shadingModeName(mode);
  }
}

// A 2x1 normal map: the left texel tilted toward +x in tangent space, the right toward -x; and a
// 1x1 one tilted toward +y (up the image).
Image8 normalMap(bool sideways) {
  Image8 map;
  map.width = sideways ? 2 : 1;
  map.height = 1;
  map.rgba = sideways ? std::vector<uint8_t>{204, 128, 230, 255, 51, 128, 230, 255} : std::vector<uint8_t>{128, 204, 230, 255};
  return map;
}

TEST_F(AsAuthored, ANormalMappedPlaneIsBrightWhereItsMapTiltsTowardTheLight) {
  for (bool mirrored : {false, true})
    for (bool fileTangents : {false, true}) {
      const std::string what = std::string(mirrored ? "mirrored" : "plain") + (fileTangents ? ", the file's tangents" : ", generated tangents");
      for (bool sideways : {true, false}) {
        test::GltfBuilder b;
        json quad = test::quadPrimitive(b, -2.0f, -1.5f, 2.0f, 1.5f);
        if (mirrored) quad["attributes"]["TEXCOORD_0"] = b.vec2s({{1, 1}, {0, 1}, {0, 0}, {1, 0}});  // u runs right to left
        if (fileTangents) quad["attributes"]["TANGENT"] = b.vec4s(std::vector<glm::vec4>(4, mirrored ? glm::vec4(-1, 0, 0, -1) : glm::vec4(1, 0, 0, 1)));
        json material = {{"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 1}}, {"metallicFactor", 0.0}}},
                         {"normalTexture", {{"index", texture(b, normalMap(sideways), "normal")}}}};
        quad["material"] = b.add("materials", material);
        b.json["extensionsUsed"] = {"KHR_lights_punctual"};
        b.json["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "directional"}, {"intensity", 3.0}}};
        // The light comes from +x (sideways) or +y, 53 degrees from the plane's normal.
        const glm::dquat turn = glm::rotation(glm::dvec3(0, 0, -1), sideways ? glm::dvec3(-0.8, 0, -0.6) : glm::dvec3(0, -0.8, -0.6));
        const int light = b.add("nodes", {{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}, {"rotation", {turn.x, turn.y, turn.z, turn.w}}});
        Scene s = load(b, {b.add("nodes", {{"mesh", mesh(b, quad)}}), light}, "normal");
        s.lights[0].La = glm::vec3(0.0f);
        for (ShadingMode mode : {ShadingMode::Phong, ShadingMode::Pbr, ShadingMode::Gouraud}) {
          s.setShading(mode);
          const Image8 image = renderer().render(s, kWidth, kHeight);
          writePng(test::testOutputPath("normal_map_" + std::to_string(int(mode)) + ".png"), image);
          const auto left = pixelOf(-1.0, 0.0), right = pixelOf(1.0, 0.0);
          const int l = image.at(left.first, left.second)[0], r = image.at(right.first, right.second)[0];
          if (!sideways) {  // tilted up the image toward the light above: lit as if facing it (the handedness)
            if (mode != ShadingMode::Gouraud) EXPECT_GT(l, 150) << what << ", mode " << int(mode);
            continue;
          }
          if (mode == ShadingMode::Gouraud) {  // lit with the vertices' normals: no map
            EXPECT_EQ(l, r) << what;
            continue;
          }
          // Left: N.L = 0.6 x 0.8 + 0.8 x 0.6 = 0.96; right: 0.
          EXPECT_GT(l, 150) << what << ", mode " << int(mode);
          EXPECT_LT(r, 40) << what << ", mode " << int(mode);  // Phong's highlight ignores N.L
          const Image8 exact = reference::toImage(reference::render(s, kWidth, kHeight));
          EXPECT_LT(flip(exact, image).mean, 0.002) << what << ", mode " << int(mode);
        }
      }
    }
}

TEST_F(AsAuthored, PointsLinesLoopsAndStripsAreDrawnWhereTheirVerticesSay) {
  test::GltfBuilder b;
  // World positions of pixel centres on the z = 0 plane, so that a vertex lands in a known pixel.
  auto at = [](uint32_t x, uint32_t y) { return glm::vec3(pointAt({x, y})); };
  auto primitive = [&](int mode, std::vector<glm::vec3> p, std::vector<float> rgb) {
    json prim = {{"attributes", {{"POSITION", b.vec3s(p)}}}, {"mode", mode}};
    prim["material"] = b.add("materials", {{"pbrMetallicRoughness", {{"baseColorFactor", {rgb[0], rgb[1], rgb[2], 1}}, {"metallicFactor", 0.0}}}});
    return prim;
  };
  const std::vector<json> prims{
      primitive(0, {at(10, 10), at(20, 10), at(30, 12)}, {1, 0, 0}),            // points
      primitive(1, {at(10, 30), at(60, 30), at(10, 40), at(10, 80)}, {0, 1, 0}),  // two lines
      primitive(2, {at(80, 20), at(140, 20), at(140, 60)}, {0, 0, 1}),           // a loop: a triangle's outline
      primitive(3, {at(80, 90), at(110, 90), at(110, 110)}, {1, 1, 0})};         // a strip
  json primitives = json::array();
  for (const json& p : prims) primitives.push_back(p);
  const int m = b.add("meshes", {{"primitives", primitives}});
  Scene s = load(b, {b.add("nodes", {{"mesh", m}})}, "primitives");
  for (ShadingMode mode : {ShadingMode::Pbr, ShadingMode::Phong, ShadingMode::Npr, ShadingMode::Gouraud}) {
    s.setShading(mode);
    const Image8 image = renderer().render(s, kWidth, kHeight);
    writePng(test::testOutputPath("primitives_" + std::string(shadingModeName(mode)) + ".png"), image);
    auto colour = [&](uint32_t x, uint32_t y) { return std::array<int, 3>{image.at(x, y)[0], image.at(x, y)[1], image.at(x, y)[2]}; };
    const std::array<int, 3> red{255, 0, 0}, green{0, 255, 0}, blue{0, 0, 255}, yellow{255, 255, 0};
    for (auto [x, y] : {std::pair{10u, 10u}, {20u, 10u}, {30u, 12u}}) EXPECT_EQ(colour(x, y), red) << x << "," << y;
    EXPECT_NE(colour(11, 10), red);
    for (uint32_t x : {15u, 35u, 55u}) EXPECT_EQ(colour(x, 30), green) << "the first line, x " << x;
    for (uint32_t y : {45u, 60u, 75u}) EXPECT_EQ(colour(10, y), green) << "the second line, y " << y;
    EXPECT_NE(colour(35, 33), green);
    EXPECT_NE(colour(35, 50), green) << "no line from the first pair to the second";
    for (auto [x, y] : {std::pair{110u, 20u}, {140u, 40u}, {110u, 40u}}) EXPECT_EQ(colour(x, y), blue) << "the loop at " << x << "," << y;
    for (auto [x, y] : {std::pair{95u, 90u}, {110u, 100u}}) EXPECT_EQ(colour(x, y), yellow) << "the strip at " << x << "," << y;
    EXPECT_NE(colour(95, 100), yellow) << "a strip is not closed";
    const render::FrameStats stats = renderer().lastFrame();
    EXPECT_EQ(stats.triangles, 0u);
    // The reference rasterizes them by Vulkan's rule: the same pixels, bar a rare tie.
    const Image8 exact = reference::toImage(reference::render(s, kWidth, kHeight));
    writePng(test::testOutputPath("primitives_" + std::string(shadingModeName(mode)) + "_reference.png"), exact);
    EXPECT_LE(test::differingPixels(exact, image), 6u) << shadingModeName(mode);
  }
}

TEST_F(AsAuthored, AMorphedCubeIsDrawnAsTheCubeOfItsHandComputedVertices) {
  // The target lifts the top (y = 1) by 2 and turns its normals; at weight 0.5 the top is at y = 2.
  auto file = [&](bool morphed, bool animated, const std::string& name) {
    test::GltfBuilder b;
    test::CubeArrays c = test::cubeArrays();
    json p = test::cubePrimitive(b);
    if (morphed) {
      std::vector<glm::vec3> lift;
      for (const glm::vec3& v : c.p) lift.push_back(v.y > 0 ? glm::vec3(0, 2, 0) : glm::vec3(0));
      p["targets"] = {{{"POSITION", b.vec3s(lift)}}};
    } else {
      for (glm::vec3& v : c.p) v.y += v.y > 0 ? 1.0f : 0.0f;
      p["attributes"]["POSITION"] = b.vec3s(c.p);
    }
    p["material"] = b.add("materials", {{"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.5, 0.2, 1}}, {"metallicFactor", 0.0}}}});
    json mesh = {{"primitives", {p}}};
    if (morphed && !animated) mesh["weights"] = {0.5};
    const glm::dquat q = glm::angleAxis(0.6, glm::normalize(glm::dvec3(1, 1, 0)));
    const int node = b.add("nodes", {{"mesh", b.add("meshes", mesh)}, {"rotation", {q.x, q.y, q.z, q.w}}, {"scale", {0.6, 0.6, 0.6}}});
    if (animated) {
      const std::vector<float> times{0, 2}, w{0, 1};
      const int t = b.accessor(times.data(), 8, 5126, "SCALAR", 2);
      const int v = b.accessor(w.data(), 8, 5126, "SCALAR", 2);
      b.add("animations", {{"samplers", {{{"input", t}, {"output", v}}}}, {"channels", {{{"sampler", 0}, {"target", {{"node", node}, {"path", "weights"}}}}}}});
    }
    b.json["extensionsUsed"] = {"KHR_lights_punctual"};
    b.json["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "directional"}, {"intensity", 3.0}}};
    const glm::dquat turn = glm::rotation(glm::dvec3(0, 0, -1), glm::normalize(glm::dvec3(-0.3, -0.5, -1)));
    const int light = b.add("nodes", {{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}, {"rotation", {turn.x, turn.y, turn.z, turn.w}}});
    return load(b, {node, light}, name);
  };
  Scene expected = file(false, false, "expected"), morphed = file(true, false, "morphed"), animated = file(true, true, "animated");
  animated.animate(0.0, 1.0);  // halfway: weight 0.5
  for (ShadingMode mode : {ShadingMode::Pbr, ShadingMode::Gouraud}) {
    for (Scene* s : {&expected, &morphed, &animated}) s->setShading(mode);
    const Image8 want = renderer().render(expected, kWidth, kHeight);
    const Image8 got = renderer().render(morphed, kWidth, kHeight);
    writePng(test::testOutputPath("morph_" + std::string(shadingModeName(mode)) + ".png"), got);
    EXPECT_LE(test::differingPixels(want, got), 8u) << shadingModeName(mode);
    EXPECT_LE(test::differingPixels(want, renderer().render(animated, kWidth, kHeight)), 8u) << shadingModeName(mode);
  }
  // The reference morphs on the CPU as the vertex stage does.
  const Image8 exact = reference::toImage(reference::render(morphed, kWidth, kHeight));
  EXPECT_LT(flip(exact, renderer().render(morphed, kWidth, kHeight)).mean, 0.002);
  // Weight 0: the base cube, another picture.
  animated.animate(0.0, 0.0);
  EXPECT_GT(test::differingPixels(renderer().render(expected, kWidth, kHeight), renderer().render(animated, kWidth, kHeight)), 200u);
}

}  // namespace
}  // namespace motorka
