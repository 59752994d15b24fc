// glTF scenes in: the node tree, TRS and matrices, meshes, materials, textures, lights and the
// camera, the three ways a buffer is stored, a scene file including a glTF subtree, and one clear
// line for each kind of bad file. The files are written here (support/gltf_builder.hpp).
#include "image/image.hpp"
#include "scene_file/gltf_loader.hpp"
#include "scene_file/scene_builder.hpp"
#include "scene_file/scene_file_error.hpp"
#include "scene_file/scene_reader.hpp"
#include "support/gltf_builder.hpp"

#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

namespace motorka {
namespace {

using scenefile::GltfError;
using test::GltfBuilder;
using nlohmann::json;

class Gltf : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("motorka_gltf_" + std::to_string(::getpid()) + "_" +
                                                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& bytes) {
    std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  scenefile::GltfContent load(const std::string& name, const std::string& bytes) { return scenefile::loadGltf(write(name, bytes)); }
  std::filesystem::path dir_;
};

Scene sceneOf(scenefile::GltfContent content) { return scenefile::gltfScene(std::move(content)); }

void expectNear(const glm::dmat4& a, const glm::dmat4& b, double tolerance = 1e-6) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], tolerance) << "column " << c << " row " << r;
}

// The error names the file, says what is wrong, and is one line.
void expectError(const std::function<void()>& f, const std::string& file, const std::string& says) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one saying '" << says << "'";
  } catch (const std::runtime_error& e) {
    std::string what = e.what();
    EXPECT_NE(what.find(file), std::string::npos) << what;
    EXPECT_NE(what.find(says), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST_F(Gltf, NodeTreeMeshAndTrsBecomeObjectsAndTheirMatrices) {
  GltfBuilder b;
  int mesh = b.add("meshes", {{"primitives", {test::cubePrimitive(b)}}});
  const glm::dquat q = glm::angleAxis(0.7, glm::normalize(glm::dvec3(1, 2, 3)));
  int child = b.add("nodes", {{"name", "box"}, {"mesh", mesh}, {"translation", {0, 2, 0}},
                              {"rotation", {q.x, q.y, q.z, q.w}}, {"scale", {0.5, 2, 1}}});
  int root = b.add("nodes", {{"name", "root"}, {"translation", {1, 0, -3}}, {"children", {child}}});
  b.scene({root});
  Scene scene = sceneOf(load("tree.gltf", b.embedded()));
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(scene.objects[0]->name, "root");
  ASSERT_EQ(scene.objects[0]->children.size(), 1u);
  EXPECT_EQ(scene.objects[0]->children[0]->name, "box");
  auto draws = scene.collectDraws();
  ASSERT_EQ(draws.size(), 1u);
  const glm::dmat4 expected = glm::translate(glm::dmat4(1), glm::dvec3(1, 0, -3)) * glm::translate(glm::dmat4(1), glm::dvec3(0, 2, 0)) *
                              glm::mat4_cast(q) * glm::scale(glm::dmat4(1), glm::dvec3(0.5, 2, 1));
  expectNear(draws[0].M, expected);
  expectNear(draws[0].M * draws[0].Minv, glm::dmat4(1.0), 1e-9);
  MeshData mesh0 = draws[0].geometry->mesh();
  EXPECT_EQ(mesh0.vertices.size(), 24u);
  EXPECT_EQ(mesh0.triangleCount(), 12u);
  EXPECT_TRUE(draws[0].geometry->closed());  // single-sided material: back faces culled
  EXPECT_EQ(mesh0.vertices[0].normal, glm::vec3(1, 0, 0));
}

TEST_F(Gltf, AMatrixIsDecomposedIntoTheSameMap) {
  const glm::dquat q = glm::angleAxis(2.5, glm::normalize(glm::dvec3(-1, 0.3, 0.2)));
  for (glm::dvec3 s : {glm::dvec3(1, 2, 3), glm::dvec3(-1, 2, 0.5), glm::dvec3(0.25)}) {
    GltfBuilder b;
    int mesh = b.add("meshes", {{"primitives", {test::cubePrimitive(b)}}});
    const glm::dmat4 M = glm::translate(glm::dmat4(1), glm::dvec3(4, -5, 6)) * glm::mat4_cast(q) * glm::scale(glm::dmat4(1), s);
    std::vector<double> columnMajor(&M[0][0], &M[0][0] + 16);
    b.scene({b.add("nodes", {{"mesh", mesh}, {"matrix", columnMajor}})});
    Scene scene = sceneOf(load("matrix.gltf", b.embedded()));
    auto draws = scene.collectDraws();
    ASSERT_EQ(draws.size(), 1u);
    expectNear(draws[0].M, M);
  }
}

TEST_F(Gltf, MissingNormalsAreFlatAndMissingIndicesAreSequential) {
  GltfBuilder b;
  std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 0, 1}, {1, 0, 0}};
  json primitive = {{"attributes", {{"POSITION", b.vec3s(p)}}}};
  b.scene({b.add("nodes", {{"mesh", b.add("meshes", {{"primitives", {primitive}}})}})});
  Scene scene = sceneOf(load("flat.gltf", b.embedded()));
  MeshData mesh = scene.collectDraws().at(0).geometry->mesh();
  ASSERT_EQ(mesh.vertices.size(), 6u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(mesh.vertices[size_t(k)].normal, glm::vec3(0, 0, 1));
  for (int k = 3; k < 6; ++k) EXPECT_EQ(mesh.vertices[size_t(k)].normal, glm::vec3(0, 1, 0));
}

TEST_F(Gltf, StripsAndFansBecomeListsWithTheirWinding) {
  GltfBuilder b;
  std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 2, 0}};
  json strip = {{"attributes", {{"POSITION", b.vec3s(p)}}}, {"mode", 5}};
  std::vector<glm::vec3> around = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 1, 0}};
  json fan = {{"attributes", {{"POSITION", b.vec3s(around)}}}, {"mode", 6}};
  json lines = {{"attributes", {{"POSITION", b.vec3s(p)}}}, {"mode", 3}};  // a line strip: 4 segments
  b.scene({b.add("nodes", {{"mesh", b.add("meshes", {{"primitives", {strip, fan, lines}}})}})});
  scenefile::GltfContent content = load("modes.gltf", b.embedded());
  EXPECT_TRUE(content.warnings.empty());
  Scene scene = sceneOf(std::move(content));
  auto draws = scene.collectDraws();
  ASSERT_EQ(draws.size(), 3u);
  const MeshData strokes = draws[2].geometry->mesh();
  EXPECT_EQ(strokes.topology, Topology::Lines);
  EXPECT_EQ(strokes.indices, (std::vector<uint32_t>{0, 1, 1, 2, 2, 3, 3, 4}));
  EXPECT_TRUE(draws[2].material.unlit);
  draws.pop_back();
  for (const DrawItem& d : draws) {
    MeshData mesh = d.geometry->mesh();
    EXPECT_EQ(mesh.triangleCount(), 3u);
    for (const Vertex& v : mesh.vertices) EXPECT_EQ(v.normal, glm::vec3(0, 0, 1)) << "every triangle counter-clockwise";
  }
}

TEST_F(Gltf, MaterialsMapOntoTheCoursesModel) {
  GltfBuilder b;
  json dielectric = {{"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.4, 0.2, 1}}, {"metallicFactor", 0}, {"roughnessFactor", 0.5}}}};
  json metal = {{"pbrMetallicRoughness", {{"baseColorFactor", {0.9, 0.8, 0.1, 1}}, {"metallicFactor", 1}, {"roughnessFactor", 1}}}};
  json glass = {{"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.3, 0.9, 0.25}}}}, {"alphaMode", "BLEND"}, {"doubleSided", true}};
  std::vector<json> primitives;
  for (json m : {dielectric, metal, glass}) {
    json p = test::cubePrimitive(b);
    p["material"] = b.add("materials", m);
    primitives.push_back(p);
  }
  b.scene({b.add("nodes", {{"mesh", b.add("meshes", {{"primitives", primitives}})}})});
  Scene scene = sceneOf(load("materials.gltf", b.embedded()));
  auto& parts = scene.objects.at(0)->children;
  ASSERT_EQ(parts.size(), 3u);
  const Material& d = parts[0]->material;
  EXPECT_NEAR(d.kd.r, 0.8f, 1e-6);
  EXPECT_NEAR(d.kd.g, 0.4f, 1e-6);
  EXPECT_NEAR(d.ks.r, 0.04f, 1e-6);
  EXPECT_NEAR(d.shininess, 2.0f / 0.0625f - 2.0f, 1e-3);  // roughness 0.5: 2 / r^4 - 2
  EXPECT_EQ(d.alpha, 1.0f);
  const Material& m = parts[1]->material;
  EXPECT_NEAR(m.kd.r, 0.0f, 1e-6);  // a metal has no diffuse reflection
  EXPECT_NEAR(m.ks.g, 0.8f, 1e-6);
  EXPECT_EQ(m.shininess, 1.0f);
  const Material& g = parts[2]->material;
  EXPECT_NEAR(g.alpha, 0.25f, 1e-6);
  EXPECT_FALSE(parts[2]->geometry->closed());
  EXPECT_FALSE(parts[2]->castsShadow);
  EXPECT_TRUE(parts[0]->geometry->closed());
}

TEST_F(Gltf, BaseColourTextureIsDecodedFromAnEmbeddedPng) {
  Image8 image(3, 2);
  for (uint32_t y = 0; y < 2; ++y)
    for (uint32_t x = 0; x < 3; ++x) image.set(x, y, {uint8_t(80 * x), uint8_t(200 * y), 7, 255});
  const std::string png = (dir_ / "t.png").string();
  writePng(png, image);
  std::ifstream in(png, std::ios::binary);
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  GltfBuilder b;
  b.add("images", {{"uri", "data:image/png;base64," + GltfBuilder::base64(bytes)}});
  b.add("samplers", {{"magFilter", 9728}, {"minFilter", 9728}});
  b.add("textures", {{"source", 0}, {"sampler", 0}});
  json p = test::cubePrimitive(b);
  p["material"] = b.add("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}});
  b.scene({b.add("nodes", {{"mesh", b.add("meshes", {{"primitives", {p}}})}})});
  Scene scene = sceneOf(load("textured.gltf", b.embedded()));
  auto draws = scene.collectDraws();
  ASSERT_TRUE(draws.at(0).texture);
  EXPECT_EQ(draws[0].texture->image.rgba, image.rgba);
  EXPECT_EQ(draws[0].texture->filter, TextureFilter::Nearest);
  EXPECT_EQ(draws[0].geometry->mesh().vertices[2].texcoord, glm::vec2(1, 1));
}

TEST_F(Gltf, PunctualLightsFollowTheirNodes) {
  GltfBuilder b;
  b.json["extensionsUsed"] = {"KHR_lights_punctual"};
  b.json["extensions"]["KHR_lights_punctual"]["lights"] = {
      {{"type", "point"}, {"color", {1, 0.5, 0.25}}, {"intensity", 0.8}},
      {{"type", "spot"}, {"spot", {{"outerConeAngle", 0.5}}}},
      {{"type", "directional"}, {"intensity", 0.5}}};
  int mesh = b.add("meshes", {{"primitives", {test::cubePrimitive(b)}}});
  auto lightNode = [&](int light, json extra) {
    extra["extensions"] = {{"KHR_lights_punctual", {{"light", light}}}};
    return b.add("nodes", extra);
  };
  const glm::dquat down = glm::angleAxis(-glm::half_pi<double>(), glm::dvec3(1, 0, 0));  // -z turned to -y
  int point = lightNode(0, {{"translation", {1, 2, 3}}});
  int spot = lightNode(1, {{"translation", {0, 4, 0}}, {"rotation", {down.x, down.y, down.z, down.w}}});
  int sun = lightNode(2, {{"rotation", {down.x, down.y, down.z, down.w}}});
  int parent = b.add("nodes", {{"translation", {10, 0, 0}}, {"children", {point}}});
  b.scene({b.add("nodes", {{"mesh", mesh}}), parent, spot, sun});
  Scene scene = sceneOf(load("lights.gltf", b.embedded()));
  ASSERT_EQ(scene.lights.size(), 3u);
  std::vector<Light> world = scene.resolveLights();
  EXPECT_NEAR(world[0].position.x, 11.0f, 1e-5);
  EXPECT_NEAR(world[0].position.z, 3.0f, 1e-5);
  EXPECT_EQ(world[0].position.w, 1.0f);
  EXPECT_NEAR(world[0].Le.g, 0.4f, 1e-6);
  EXPECT_NEAR(world[1].coneCos, std::cos(0.5f), 1e-5);
  EXPECT_NEAR(world[1].coneAxis.y, -1.0f, 1e-5);
  EXPECT_EQ(world[2].position.w, 0.0f);  // directional: the direction it comes from, up
  EXPECT_NEAR(world[2].position.y, 1.0f, 1e-5);
}

TEST_F(Gltf, TheFirstCameraIsTakenAndWithoutOneTheContentIsFramed) {
  GltfBuilder b;
  b.add("cameras", {{"type", "perspective"}, {"perspective", {{"yfov", 0.6}, {"znear", 0.5}, {"zfar", 50}}}});
  int mesh = b.add("meshes", {{"primitives", {test::cubePrimitive(b)}}});
  const glm::dquat turn = glm::angleAxis(glm::half_pi<double>(), glm::dvec3(0, 1, 0));  // looks down -x
  b.scene({b.add("nodes", {{"mesh", mesh}}), b.add("nodes", {{"camera", 0}, {"translation", {8, 0, 0}},
                                                             {"rotation", {turn.x, turn.y, turn.z, turn.w}}})});
  Scene withCamera = sceneOf(load("camera.gltf", b.embedded()));
  EXPECT_NEAR(withCamera.camera.eye.x, 8.0, 1e-9);
  EXPECT_NEAR(withCamera.camera.lookat.x, 7.0, 1e-9);
  EXPECT_NEAR(withCamera.camera.fov, 0.6f, 1e-6);
  EXPECT_EQ(withCamera.camera.farPlane, 50.0f);

  b.json.erase("cameras");
  b.json["nodes"][1].erase("camera");
  Scene framed = sceneOf(load("nocamera.gltf", b.embedded()));
  framed.camera.aspect = 1.0f;
  const glm::dmat4 VP = glm::dmat4(framed.camera.projection()) * framed.camera.viewDouble();
  for (const Vertex& v : framed.collectDraws().at(0).geometry->mesh().vertices) {
    glm::dvec4 clip = VP * glm::dvec4(glm::dvec3(v.position), 1.0);
    EXPECT_LT(std::abs(clip.x / clip.w), 1.0);
    EXPECT_LT(std::abs(clip.y / clip.w), 1.0);
    EXPECT_GT(clip.z / clip.w, 0.0);
    EXPECT_LT(clip.z / clip.w, 1.0);
  }
  EXPECT_EQ(framed.lights.size(), 1u);  // no lights in the file: one directional light
  // Seen from above and to the side: a box shows its +x, +y and +z faces.
  const glm::dvec3 toEye = framed.camera.eye - framed.camera.lookat;
  EXPECT_GT(toEye.x, 0.3 * glm::length(toEye));
  EXPECT_GT(toEye.y, 0.3 * glm::length(toEye));
  EXPECT_GT(toEye.z, 0.3 * glm::length(toEye));
}

TEST_F(Gltf, EmbeddedExternalAndBinaryBuffersGiveTheSameScene) {
  GltfBuilder b;
  b.scene({b.add("nodes", {{"mesh", b.add("meshes", {{"primitives", {test::cubePrimitive(b)}}})}, {"translation", {1, 2, 3}}})});
  b.writeBin((dir_ / "cube.bin").string());
  std::vector<MeshData> meshes;
  for (auto [name, bytes] : {std::pair{"embedded.gltf", b.embedded()}, {"external.gltf", b.external("cube.bin")}, {"binary.glb", b.glb()}}) {
    Scene scene = sceneOf(load(name, bytes));
    auto draws = scene.collectDraws();
    ASSERT_EQ(draws.size(), 1u) << name;
    EXPECT_NEAR(draws[0].M[3][2], 3.0, 1e-12) << name;
    meshes.push_back(draws[0].geometry->mesh());
  }
  for (size_t i = 1; i < meshes.size(); ++i) {
    EXPECT_EQ(meshes[i].indices, meshes[0].indices);
    ASSERT_EQ(meshes[i].vertices.size(), meshes[0].vertices.size());
    for (size_t k = 0; k < meshes[0].vertices.size(); ++k) EXPECT_EQ(meshes[i].vertices[k].position, meshes[0].vertices[k].position);
  }
}

TEST_F(Gltf, BadFilesAreOneClearLine) {
  auto cube = [](auto&& edit) {
    GltfBuilder b;
    json p = test::cubePrimitive(b);
    b.scene({b.add("nodes", {{"mesh", b.add("meshes", {{"primitives", {p}}})}})});
    edit(b);
    return b;
  };
  auto fails = [&](const std::string& name, GltfBuilder b, const std::string& says) {
    const std::string path = write(name, b.embedded());
    expectError([&] { scenefile::loadGltf(path); }, name, says);
  };
  fails("past.gltf", cube([](GltfBuilder& b) { b.json["accessors"][0]["count"] = 25; }), "reach past its buffer view");
  fails("huge.gltf", cube([](GltfBuilder& b) { b.json["accessors"][0]["count"] = 4611686018427387904ull; }), "reach past");
  fails("offset.gltf", cube([](GltfBuilder& b) { b.json["bufferViews"][0]["byteOffset"] = 1 << 20; }), "past the buffer");
  fails("stride.gltf", cube([](GltfBuilder& b) { b.json["bufferViews"][0]["byteStride"] = 8; }), "byteStride");
  fails("index.gltf", cube([](GltfBuilder& b) {
          std::vector<uint32_t> bad = {0, 1, 99};
          b.json["meshes"][0]["primitives"][0]["indices"] = b.indices(bad);
        }), "index 99 is past the 24 vertices");
  fails("whole.gltf", cube([](GltfBuilder& b) {
          std::vector<uint16_t> two = {0, 1};
          b.json["meshes"][0]["primitives"][0]["indices"] = b.indices16(two);
        }), "not whole triangles");
  fails("cycle.gltf", cube([](GltfBuilder& b) { b.json["nodes"][0]["children"] = {0}; }), "reached twice");
  fails("required.gltf", cube([](GltfBuilder& b) { b.json["extensionsRequired"] = {"EXT_unheard_of"}; }), "EXT_unheard_of");
  fails("odd_lines.gltf", cube([](GltfBuilder& b) {
          std::vector<uint16_t> three = {0, 1, 2};
          b.json["meshes"][0]["primitives"][0]["indices"] = b.indices16(three);
          b.json["meshes"][0]["primitives"][0]["mode"] = 1;
        }), "not whole lines");
  fails("nothing.gltf", cube([](GltfBuilder& b) { b.json["nodes"][0].erase("mesh"); }), "nothing to draw");
  fails("nan.gltf", cube([](GltfBuilder& b) {
          std::vector<glm::vec3> p(24, glm::vec3(std::numeric_limits<float>::quiet_NaN()));
          b.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = b.vec3s(p);
        }), "not finite");
  fails("far.gltf", cube([](GltfBuilder& b) {
          std::vector<glm::vec3> p(24, glm::vec3(0.5f));
          p[7] = glm::vec3(0, 3e38f, 0);  // finite, but its square is not
          b.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = b.vec3s(p);
        }), "POSITION: vertex 7 is out of range (coordinates up to 1e18)");
  fails("light.gltf", cube([](GltfBuilder& b) { b.json["nodes"][0]["extensions"] = {{"KHR_lights_punctual", {{"light", 3}}}}; }),
        "light 3 does not exist");
  fails("control.gltf", cube([](GltfBuilder& b) { b.json["extensionsRequired"] = {"EXT_a\nb\x7f"}; }), "EXT_a\\nb\\x7f,");
  expectError([&] { scenefile::loadGltf(write("text.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [")); }, "text.gltf", "");
  expectError([&] { scenefile::loadGltf(write("short.glb", "glTF\x02")); }, "short.glb", "");
  std::string glb = cube([](GltfBuilder&) {}).glb();
  const size_t bin = 20 + size_t(uint8_t(glb[12])) + 256 * size_t(uint8_t(glb[13]));  // the BIN chunk's length field
  glb[bin] = char(uint8_t(glb[bin]) + 4);  // claims 4 bytes more than the file has
  expectError([&] { scenefile::loadGltf(write("long_bin.glb", glb)); }, "long_bin.glb", "the GLB's BIN chunk reaches past its end");
  expectError([&] { scenefile::loadGltf(write("missing.gltf", cube([](GltfBuilder&) {}).external("nowhere.bin"))); }, "missing.gltf", "");
  expectError([&] { scenefile::loadGltf((dir_ / "absent.gltf").string()); }, "absent.gltf", "cannot read");
}

// Shared geometry: a glTF included by many objects, an OBJ named by many and a glTF mesh used by
// many nodes are each one geometry (read once, uploaded once), whatever the path's spelling.
TEST_F(Gltf, MeshesUsedManyTimesAreOneGeometry) {
  GltfBuilder b;
  const int mesh = b.add("meshes", {{"primitives", {test::cubePrimitive(b)}}});
  b.scene({b.add("nodes", {{"mesh", mesh}}), b.add("nodes", {{"mesh", mesh}, {"translation", {3, 0, 0}}})});
  write("twice.glb", b.glb());
  write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string file = write("many.json", R"({"objects": [
    {"gltf": "twice.glb"}, {"gltf": "./twice.glb", "transform": {"translation": [0, 5, 0]}},
    {"geometry": {"surface": "mesh", "path": "tri.obj"}, "material": {"kd": 0.5}},
    {"geometry": {"surface": "mesh", "path": "./tri.obj"}, "material": {"kd": 0.7}}]})");
  Scene scene = scenefile::loadSceneFile(file);
  const auto draws = scene.collectDraws();
  ASSERT_EQ(draws.size(), 6u);  // two nodes in each of two includes, two triangles
  for (size_t i = 1; i < 4; ++i) EXPECT_EQ(draws[i].geometry.get(), draws[0].geometry.get()) << i;
  EXPECT_EQ(draws[5].geometry.get(), draws[4].geometry.get());
  EXPECT_NE(draws[4].geometry.get(), draws[0].geometry.get());
}

TEST_F(Gltf, ASceneFileIncludesAGltfSubtree) {
  GltfBuilder b;
  b.json["extensionsUsed"] = {"KHR_lights_punctual"};
  b.json["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}, {"color", {1, 0.5, 0.25}}}};
  const int lamp = b.add("nodes", {{"translation", {0, 2, 0}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  b.scene({b.add("nodes", {{"name", "box"}, {"mesh", b.add("meshes", {{"primitives", {test::cubePrimitive(b)}}})}, {"translation", {0, 1, 0}}}),
           lamp});
  write("box.glb", b.glb());
  const std::string file = write("scene.json", R"({
  "lights": [{"position": [1, 2, 3, 1]}],
  "objects": [{"name": "holder", "shading": "gouraud", "castsShadow": false,
               "transform": {"translation": [5, 0, 0]}, "gltf": "box.glb"}]
})");
  Scene scene = scenefile::loadSceneFile(file);
  auto draws = scene.collectDraws();
  ASSERT_EQ(draws.size(), 1u);  // the lamp's node draws nothing
  EXPECT_EQ(draws[0].name, "box/0");
  EXPECT_NEAR(draws[0].M[3][0], 5.0, 1e-12);
  EXPECT_NEAR(draws[0].M[3][1], 1.0, 1e-12);
  EXPECT_EQ(draws[0].shading, ShadingMode::Gouraud);
  EXPECT_FALSE(draws[0].castsShadow);
  // The file's own light, then the glTF's, mounted on its node under the holder.
  ASSERT_EQ(scene.lights.size(), 2u);
  const std::vector<Light> world = scene.resolveLights();
  EXPECT_NEAR(world[0].position.x, 1.0f, 1e-6);
  EXPECT_NEAR(world[1].position.x, 5.0f, 1e-5);
  EXPECT_NEAR(world[1].position.y, 2.0f, 1e-5);
  EXPECT_EQ(world[1].position.w, 1.0f);
  EXPECT_NEAR(world[1].Le.g, 0.5f, 1e-6);
  // With eight lights of the file's own, the glTF's one is a ninth: refused at the include.
  std::string eight;
  for (int i = 0; i < 8; ++i) eight += std::string(i ? ", " : "") + R"({"position": [0, 1, 0, 0]})";
  expectError([&] { scenefile::loadSceneFile(write("crowded.json", R"({"lights": [)" + eight + R"(], "objects": [{"gltf": "box.glb"}]})")); },
              "crowded.json:1:", "more than 8 lights");

  // Round trip, and the errors: a missing file and a file that is not glTF at their place.
  scenefile::SceneDescription d = scenefile::readSceneFile(file);
  EXPECT_EQ(d.objects[0].gltf, "box.glb");
  write("bad.gltf", "{}");
  expectError([&] { scenefile::readSceneFile(write("missing.json", R"({"objects": [{"gltf": "nowhere.gltf"}]})")); },
              "missing.json:1:23: objects[0].gltf", "no such file");
  expectError([&] { scenefile::readSceneFile(write("kind.json", R"({"objects": [{"gltf": "scene.json"}]})")); },
              "kind.json:1:23: objects[0].gltf", "expected a .gltf or .glb file");
  expectError([&] { scenefile::loadSceneFile(write("broken.json", R"({"objects": [{"gltf": "bad.gltf"}]})")); },
              "broken.json:1:23: objects[0].gltf", "bad.gltf");
}

TEST_F(Gltf, AGltfFileIsASceneOfItsOwn) {
  GltfBuilder b;
  b.scene({b.add("nodes", {{"mesh", b.add("meshes", {{"primitives", {test::cubePrimitive(b)}}})}})});
  const std::string path = write("whole.glb", b.glb());
  scenefile::SceneDescription d = scenefile::readSceneFile(path);
  EXPECT_EQ(d.gltf, "whole.glb");
  Scene scene = scenefile::loadSceneFile(path);
  EXPECT_EQ(scene.collectDraws().size(), 1u);
  EXPECT_EQ(scene.lights.size(), 1u);
}

}  // namespace
}  // namespace motorka
