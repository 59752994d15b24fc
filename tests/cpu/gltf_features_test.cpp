// glTF accessors and material features as read: sparse accessors, normalized and quantized integer
// attributes (KHR_mesh_quantization), COLOR_0, emission, the alpha modes, KHR_materials_unlit,
// KHR_texture_transform with TEXCOORD_1, sampler wrap modes, morph targets (warned of), the
// extensions a file may require, and one clear line for a bad sparse accessor.
#include "image/image.hpp"
#include "scene_file/gltf_loader.hpp"
#include "support/draco_encode.hpp"
#include "support/meshopt_encode.hpp"
#include "support/gltf_builder.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace motorka {
namespace {

using nlohmann::json;
using test::GltfBuilder;

class GltfFeatures : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("motorka_gltf_read_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // One node with `primitive`, written embedded and loaded.
  scenefile::GltfContent load(GltfBuilder& b, json primitive, const std::string& name = "f.gltf") {
    b.scene({b.add("nodes", {{"mesh", b.add("meshes", {{"primitives", {std::move(primitive)}}})}})});
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << b.embedded();
    return scenefile::loadGltf(path);
  }
  static const Object& part(const scenefile::GltfContent& c) { return *c.roots.at(0)->children.at(0); }
  static MeshData meshOf(const scenefile::GltfContent& c) { return part(c).geometry->mesh(); }
  std::filesystem::path dir_;
};

TEST_F(GltfFeatures, QuantizedAndNormalizedIntegerAttributesAreDecodedAsTheSpecificationSays) {
  GltfBuilder b;
  // POSITION as plain shorts (KHR_mesh_quantization: the node's scale would undo the step),
  // NORMAL as normalized bytes (-127 is -1), TEXCOORD_0 as normalized unsigned shorts.
  const int16_t positions[9] = {0, 0, 0, 1000, 0, 0, 0, -1000, 0};
  const int8_t normals[12] = {0, 0, 127, 0, 0, 0, -127, 0, 127, 0, 0, 0};  // padded to 4-byte elements
  const uint16_t uvs[6] = {0, 65535, 65535, 0, 32768, 65535};
  json p = {{"attributes", {{"POSITION", b.accessor(positions, sizeof positions, 5122, "VEC3", 3)},
                            {"NORMAL", b.accessor(normals, sizeof normals, 5120, "VEC3", 3)},
                            {"TEXCOORD_0", b.accessor(uvs, sizeof uvs, 5123, "VEC2", 3)}}}};
  b.json["bufferViews"][1]["byteStride"] = 4;
  b.json["accessors"][1]["normalized"] = true;
  b.json["accessors"][2]["normalized"] = true;
  b.json["extensionsUsed"] = b.json["extensionsRequired"] = {"KHR_mesh_quantization"};
  const MeshData mesh = meshOf(load(b, p));
  ASSERT_EQ(mesh.vertices.size(), 3u);
  EXPECT_EQ(mesh.vertices[1].position, glm::vec3(1000, 0, 0));
  EXPECT_EQ(mesh.vertices[2].position, glm::vec3(0, -1000, 0));
  EXPECT_EQ(mesh.vertices[0].normal, glm::vec3(0, 0, 1));
  EXPECT_EQ(mesh.vertices[1].normal, glm::vec3(0, 0, -1));
  EXPECT_EQ(mesh.vertices[2].normal, glm::vec3(1, 0, 0));
  EXPECT_EQ(mesh.vertices[1].texcoord, glm::vec2(1, 0));
  EXPECT_NEAR(mesh.vertices[2].texcoord.x, 32768.0f / 65535.0f, 1e-7);
}

TEST_F(GltfFeatures, SparseAccessorsSubstituteTheirValuesOverTheBaseOrOverZeros) {
  GltfBuilder b;
  json p = test::cubePrimitive(b);
  // Vertices 3 and 17 of the cube moved out along x; the indices as unsigned bytes.
  const uint8_t which[2] = {3, 17};
  const std::vector<glm::vec3> moved{{5, 0, 0}, {-5, 1, 2}};
  b.accessor(which, 2, 5121, "SCALAR", 2);
  b.vec3s(moved);
  json& position = b.json["accessors"][int(p["attributes"]["POSITION"])];
  const int n = int(b.json["bufferViews"].size());
  position["sparse"] = {{"count", 2}, {"indices", {{"bufferView", n - 2}, {"componentType", 5121}}}, {"values", {{"bufferView", n - 1}}}};
  const MeshData mesh = meshOf(load(b, p));
  ASSERT_EQ(mesh.vertices.size(), 24u);
  EXPECT_EQ(mesh.vertices[3].position, glm::vec3(5, 0, 0));
  EXPECT_EQ(mesh.vertices[17].position, glm::vec3(-5, 1, 2));
  EXPECT_EQ(glm::abs(mesh.vertices[4].position), glm::vec3(1));  // the others as they were

  // Without a buffer view the base is zeros (SimpleSparseAccessor's way).
  GltfBuilder z;
  json q = test::cubePrimitive(z);
  z.accessor(which, 2, 5121, "SCALAR", 2);
  z.vec3s(moved);
  json& zero = z.json["accessors"][int(q["attributes"]["POSITION"])];
  zero.erase("bufferView");
  const int m = int(z.json["bufferViews"].size());
  zero["sparse"] = {{"count", 2}, {"indices", {{"bufferView", m - 2}, {"componentType", 5121}}}, {"values", {{"bufferView", m - 1}}}};
  const MeshData zeros = meshOf(load(z, q, "zeros.gltf"));
  EXPECT_EQ(zeros.vertices[0].position, glm::vec3(0));
  EXPECT_EQ(zeros.vertices[17].position, glm::vec3(-5, 1, 2));

  // Out of order or past the count: one line.
  GltfBuilder bad;
  json r = test::cubePrimitive(bad);
  const uint8_t backwards[2] = {17, 3};
  bad.accessor(backwards, 2, 5121, "SCALAR", 2);
  bad.vec3s(moved);
  const int k = int(bad.json["bufferViews"].size());
  bad.json["accessors"][int(r["attributes"]["POSITION"])]["sparse"] = {
      {"count", 2}, {"indices", {{"bufferView", k - 2}, {"componentType", 5121}}}, {"values", {{"bufferView", k - 1}}}};
  try {
    load(bad, r, "backwards.gltf");
    ADD_FAILURE() << "no error";
  } catch (const scenefile::GltfError& e) {
    EXPECT_NE(std::string(e.what()).find("backwards.gltf: mesh 0 primitive 0 POSITION (accessor 0): sparse index 3 is out of order"), std::string::npos)
        << e.what();
  }
}

TEST_F(GltfFeatures, VertexColoursAreReadAsRgbaInEveryEncoding) {
  for (int encoding = 0; encoding < 3; ++encoding) {
    GltfBuilder b;
    json p = test::quadPrimitive(b, -1, -1, 1, 1);
    const std::vector<glm::vec4> rgba{{1, 0, 0, 1}, {0, 1, 0, 0.5f}, {0, 0, 1, 1}, {1, 1, 1, 0}};
    if (encoding == 0) {
      p["attributes"]["COLOR_0"] = b.vec4s(rgba);
    } else if (encoding == 1) {  // normalized unsigned shorts, RGB: alpha 1
      const uint16_t rgb[16] = {65535, 0, 0, 0, 0, 65535, 0, 0, 0, 0, 65535, 0, 65535, 65535, 65535, 0};
      p["attributes"]["COLOR_0"] = b.accessor(rgb, sizeof rgb, 5123, "VEC3", 4);
      b.json["bufferViews"].back()["byteStride"] = 8;  // elements padded to 4 bytes
      b.json["accessors"].back()["normalized"] = true;
    } else {
      const uint8_t bytes[16] = {255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 255, 255, 255, 255, 0};
      p["attributes"]["COLOR_0"] = b.accessor(bytes, 16, 5121, "VEC4", 4);
      b.json["accessors"].back()["normalized"] = true;
    }
    const MeshData mesh = meshOf(load(b, p, "c" + std::to_string(encoding) + ".gltf"));
    ASSERT_EQ(mesh.colours.size(), 4u) << encoding;
    EXPECT_EQ(mesh.colours[0], glm::vec4(1, 0, 0, 1)) << encoding;
    EXPECT_EQ(glm::vec3(mesh.colours[1]), glm::vec3(0, 1, 0)) << encoding;
    EXPECT_NEAR(mesh.colours[1].a, encoding == 1 ? 1.0f : encoding == 2 ? 128.0f / 255.0f : 0.5f, 1e-7) << encoding;
    EXPECT_NEAR(mesh.colours[3].a, encoding == 1 ? 1.0f : 0.0f, 1e-7) << encoding;
  }
  // Without normals each triangle gets its own vertices, and its colours follow them.
  GltfBuilder flat;
  json p = {{"attributes", {{"POSITION", flat.vec3s({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}})},
                            {"COLOR_0", flat.vec3s({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}})}}}};
  const MeshData mesh = meshOf(load(flat, p, "flat.gltf"));
  ASSERT_EQ(mesh.colours.size(), 3u);
  EXPECT_EQ(mesh.colours[2], glm::vec4(0, 0, 1, 1));
}

TEST_F(GltfFeatures, EmissionAlphaModesUnlitAndTheTextureTransformAreTaken) {
  GltfBuilder b;
  Image8 white(1, 1);
  white.set(0, 0, {255, 255, 255, 255});
  writePng((dir_ / "w.png").string(), white);
  b.add("images", {{"uri", "w.png"}});
  b.add("samplers", {{"wrapS", 33071}, {"wrapT", 33648}});
  b.add("textures", {{"source", 0}, {"sampler", 0}});
  json p = test::quadPrimitive(b, -1, -1, 1, 1);
  p["attributes"]["TEXCOORD_1"] = b.vec2s({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  json transform = {{"offset", {0.5, 0.25}}, {"rotation", 1.5707963267948966}, {"scale", {2, 3}}};
  b.json["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_unlit"};
  b.json["extensionsRequired"] = {"KHR_texture_transform"};
  p["material"] = b.add("materials", {{"alphaMode", "MASK"}, {"alphaCutoff", 0.3}, {"emissiveFactor", {0.5, 0.25, 2}},
                                      {"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 0.6}},
                                      {"baseColorTexture", {{"index", 0}, {"texCoord", 1}, {"extensions", {{"KHR_texture_transform", transform}}}}}}}});
  const scenefile::GltfContent c = load(b, p);
  const Object& o = part(c);
  EXPECT_FLOAT_EQ(o.material.alphaCutoff, 0.3f);
  EXPECT_FLOAT_EQ(o.material.alpha, 0.6f);
  EXPECT_FALSE(o.material.blended);
  EXPECT_EQ(o.material.emission, glm::vec3(0.5f, 0.25f, 2.0f));
  EXPECT_TRUE(o.castsShadow);
  ASSERT_TRUE(o.texture);
  EXPECT_EQ(o.texture->wrapU, TextureWrap::ClampToEdge);
  EXPECT_EQ(o.texture->wrapV, TextureWrap::MirroredRepeat);
  // TEXCOORD_1 through T * R * S: (u, v) -> (2u, 3v) -> (3v, -2u) -> (3v + 0.5, -2u + 0.25).
  const MeshData mesh = o.geometry->mesh();
  const std::vector<glm::vec2> expected{{0.5f, 0.25f}, {0.5f, -1.75f}, {3.5f, -1.75f}, {3.5f, 0.25f}};
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(mesh.vertices[k].texcoord.x, expected[k].x, 1e-6) << k;
    EXPECT_NEAR(mesh.vertices[k].texcoord.y, expected[k].y, 1e-6) << k;
  }

  GltfBuilder u;
  json q = test::quadPrimitive(u, -1, -1, 1, 1);
  u.json["extensionsRequired"] = u.json["extensionsUsed"] = {"KHR_materials_unlit"};
  q["material"] = u.add("materials", {{"alphaMode", "BLEND"}, {"extensions", {{"KHR_materials_unlit", json::object()}}},
                                      {"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.4, 0.6, 1}}}}});
  const scenefile::GltfContent cu = load(u, q, "unlit.gltf");
  const Object& flat = part(cu);
  EXPECT_TRUE(flat.material.unlit);
  EXPECT_TRUE(flat.material.blended);  // blended at alpha 1: the texture or vertices may say less
  EXPECT_FALSE(flat.castsShadow);
  EXPECT_NEAR(flat.material.ka.b, 0.6f, 1e-6);
}

TEST_F(GltfFeatures, MorphTargetsAreReadAndUnknownRequiredExtensionsRefused) {
  GltfBuilder b;
  json p = test::quadPrimitive(b, -1, -1, 1, 1);
  p["targets"] = {{{"POSITION", b.vec3s(std::vector<glm::vec3>(4, glm::vec3(0, 0, 1)))}}};
  const scenefile::GltfContent c = load(b, p);
  EXPECT_TRUE(c.warnings.empty());
  EXPECT_EQ(meshOf(c).vertices[0].position.z, 0.0f);  // the base shape, its target beside it
  ASSERT_EQ(meshOf(c).targets.size(), 1u);
  EXPECT_EQ(meshOf(c).targets[0].positions.at(2), glm::vec3(0, 0, 1));

  GltfBuilder r;
  r.json["extensionsRequired"] = r.json["extensionsUsed"] = {"EXT_unheard_of"};
  try {
    load(r, test::quadPrimitive(r, -1, -1, 1, 1), "unheard.gltf");
    ADD_FAILURE() << "no error";
  } catch (const scenefile::GltfError& e) {
    EXPECT_STREQ(e.what(), (dir_ / "unheard.gltf").string().append(": requires the extension EXT_unheard_of, which motorka does not support").c_str());
  }
}

TEST_F(GltfFeatures, MeshoptCompressedViewsDecodeToTheSameBytesWithAFallbackBufferWithoutData) {
  const test::CubeArrays cube = test::cubeArrays();
  test::MeshoptFile f = test::meshoptCube(cube);
  f.builder.scene({f.builder.add("nodes", {{"mesh", f.builder.add("meshes", {{"primitives", {f.primitive}}})}})});
  const std::string path = (dir_ / "meshopt.gltf").string();
  std::ofstream(path) << f.embedded();
  const scenefile::GltfContent c = scenefile::loadGltf(path);
  const MeshData mesh = meshOf(c);
  ASSERT_EQ(mesh.vertices.size(), cube.p.size());
  for (size_t i = 0; i < cube.p.size(); ++i) {
    EXPECT_EQ(mesh.vertices[i].position, cube.p[i]) << i;
    EXPECT_EQ(mesh.vertices[i].normal, cube.n[i]) << i;
    EXPECT_EQ(mesh.vertices[i].texcoord, cube.uv[i]) << i;
  }
  EXPECT_EQ(mesh.indices, cube.idx);

  // Bytes that are not the codec's, and a count the bytes cannot hold: one line each.
  auto fails = [&](auto&& edit, const std::string& says) {
    test::MeshoptFile g = test::meshoptCube(cube);
    g.builder.scene({g.builder.add("nodes", {{"mesh", g.builder.add("meshes", {{"primitives", {g.primitive}}})}})});
    edit(g.builder.json["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]);
    std::ofstream(dir_ / "bad.gltf") << g.embedded();
    try {
      scenefile::loadGltf((dir_ / "bad.gltf").string());
      ADD_FAILURE() << "no error; expected " << says;
    } catch (const scenefile::GltfError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  fails([](json& e) { e["byteLength"] = 7; }, "buffer view 0 (meshopt): the compressed bytes do not decode");
  fails([](json& e) { e["count"] = 100000000; }, "elements are more than its compressed bytes can hold");
  fails([](json& e) { e["byteOffset"] = 1 << 20; }, "its compressed bytes reach past buffer 0");
  fails([](json& e) { e["filter"] = "QUATERNION"; }, "filter QUATERNION with byteStride 12 is not in the extension");
}

TEST_F(GltfFeatures, DracoCompressedPrimitivesDecodeToTheSameTriangles) {
  const test::CubeArrays cube = test::cubeArrays();
  std::vector<glm::vec4> colours;
  for (const glm::vec3& p : cube.p) colours.emplace_back(glm::vec3(0.5f) + 0.25f * p, 1.0f);
  GltfBuilder b;
  const scenefile::GltfContent c = load(b, test::dracoPrimitive(b, cube.p, cube.n, cube.uv, cube.idx, colours));
  const MeshData mesh = meshOf(c);
  ASSERT_EQ(mesh.triangleCount(), 12u);
  ASSERT_EQ(mesh.colours.size(), mesh.vertices.size());
  // Every decoded corner is one of the cube's corners with its normal, coordinate and colour.
  for (size_t t = 0; t < mesh.indices.size(); ++t) {
    const uint32_t k = mesh.indices[t];
    const Vertex& v = mesh.vertices[k];
    bool found = false;
    for (size_t i = 0; i < cube.p.size() && !found; ++i) {
      found = v.position == cube.p[i] && v.normal == cube.n[i] && v.texcoord == cube.uv[i] && mesh.colours[k] == colours[i];
    }
    EXPECT_TRUE(found) << "corner " << t;
  }
  // Triangles keep their winding: each one's face normal is its vertices' normal.
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Vertex &a = mesh.vertices[mesh.indices[t]], &d = mesh.vertices[mesh.indices[t + 1]], &e = mesh.vertices[mesh.indices[t + 2]];
    EXPECT_GT(glm::dot(glm::cross(d.position - a.position, e.position - a.position), a.normal), 0.0f) << t / 3;
  }

  // Bytes that are not Draco, and an attribute id that is not there: one line each.
  auto fails = [&](auto&& edit, const std::string& says) {
    GltfBuilder bad;
    json p = test::dracoPrimitive(bad, cube.p, cube.n, cube.uv, cube.idx);
    edit(bad, p);
    try {
      load(bad, p, "bad.gltf");
      ADD_FAILURE() << "no error; expected " << says;
    } catch (const scenefile::GltfError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  fails([](GltfBuilder& g, json&) { g.json["bufferViews"][0]["byteLength"] = 5; }, "mesh 0 primitive 0: the Draco data does not decode");
  fails([](GltfBuilder&, json& p) { p["extensions"]["KHR_draco_mesh_compression"]["attributes"]["NORMAL"] = 77; },
        "NORMAL: Draco attribute 77 does not exist");
  fails([](GltfBuilder&, json& p) { p["extensions"]["KHR_draco_mesh_compression"]["bufferView"] = 9; }, "buffer view 9 does not exist");
}

// A meshopt fallback buffer whose "fallback" is a string, not a boolean (found by fuzz_gltf; its
// input is in the gltf corpus): the edit before tinygltf let a JSON type error escape. The file is
// read as it is, either loaded or refused in one GltfError line.
TEST(GltfMeshopt, AFallbackOfAnotherTypeIsNotATypeError) {
  std::ifstream in(std::string(MOTORKA_SOURCE_DIR) + "/tests/fuzz/corpus/gltf/meshopt_fallback_string.gltf", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 1000u);
  try {
    (void)scenefile::parseGltf(bytes, "f.gltf", "", {.externalFiles = false});
  } catch (const scenefile::GltfError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("f.gltf: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace motorka
