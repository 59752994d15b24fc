// OBJ, MTL and glTF files as they are found in the wild: Windows path separators, a texture that is
// missing or cannot be decoded (one warning, the material drawn without it; --strict makes it an
// error), numbers with a '+' as strtod reads them, a UTF-8 byte order mark, UTF-16 named as such,
// and OBJ's lines and points (l, p) kept as unlit parts of their own.
#include "geometry/polygon_mesh.hpp"
#include "scene_file/gltf_loader.hpp"
#include "scene_file/obj_scene.hpp"
#include "scene_file/scene_builder.hpp"
#include "scene_file/scene_file_error.hpp"
#include "support/gltf_builder.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

namespace motorka {
namespace {

class WildFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("motorka_wild_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_ / "maps");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& bytes) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  void writeTexture(const std::string& name) {
    Image8 image;
    image.width = image.height = 2;
    image.rgba.assign(16, 200);
    writePng((dir_ / name).string(), image);
  }
  std::filesystem::path dir_;
};

const char* kTriangle = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl a\nf 1/1 2/2 3/3\n";

TEST_F(WildFiles, APlusSignedNumberIsANumber) {
  auto mesh = PolygonMesh::parse("v +1 0 0\nv 0 +1.5e0 0\nv 0 0 +0\nf 1 2 3\n", "plus.obj");
  ASSERT_EQ(mesh->data().vertices.size(), 3u);
  EXPECT_EQ(mesh->data().vertices[0].position.x, 1.0f);
  EXPECT_EQ(mesh->data().vertices[1].position.y, 1.5f);
  // What strtod refuses stays refused.
  for (const char* bad : {"v ++1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n", "v +-1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n"}) {
    try {
      PolygonMesh::parse(bad, "bad.obj");
      ADD_FAILURE() << bad;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("is not a finite number"), std::string::npos) << e.what();
    }
  }
}

TEST_F(WildFiles, BackslashSeparatedMapsAreFound) {
  writeTexture("maps/wall.png");
  write("m.obj", kTriangle);
  write("m.mtl", "newmtl a\nKd 1 1 1\nmap_Kd .\\maps\\wall.png\n");
  std::vector<std::string> warnings;
  auto parts = scenefile::objParts((dir_ / "m.obj").string(), false, "m", nullptr, &warnings);
  ASSERT_EQ(parts.size(), 1u);
  ASSERT_NE(parts[0]->texture, nullptr);
  EXPECT_EQ(parts[0]->texture->image.width, 2u);
  EXPECT_TRUE(warnings.empty());
}

TEST_F(WildFiles, AMissingOrBrokenTextureIsOneWarningAndStrictMakesItAnError) {
  write("m.obj", kTriangle);
  write("broken.png", "not a png at all");
  for (const char* map : {"missing.jpg", "broken.png"}) {
    write("m.mtl", std::string("newmtl a\nKd 0.5 0.2 0.1\nmap_Kd ") + map + "\n");
    std::vector<std::string> warnings;
    auto parts = scenefile::objParts((dir_ / "m.obj").string(), false, "m", nullptr, &warnings);
    ASSERT_EQ(parts.size(), 1u);
    EXPECT_EQ(parts[0]->texture, nullptr) << map;
    EXPECT_EQ(parts[0]->material.kd, glm::vec3(0.5f, 0.2f, 0.1f));
    ASSERT_EQ(warnings.size(), 1u) << map;
    EXPECT_NE(warnings[0].find(map), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[0].find("drawn without it"), std::string::npos) << warnings[0];
    // As a scene: drawn; with --strict: one line naming the file and the map.
    EXPECT_NO_THROW(scenefile::loadSceneFile((dir_ / "m.obj").string()));
    try {
      scenefile::loadSceneFile((dir_ / "m.obj").string(), {std::nullopt, "", std::nullopt, true});
      ADD_FAILURE() << "strict: no error for " << map;
    } catch (const scenefile::SceneFileError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(map), std::string::npos) << what;
      EXPECT_NE(what.find("--strict"), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}

TEST_F(WildFiles, AGltfImageThatCannotBeReadLeavesItsMaterialUntextured) {
  test::GltfBuilder b;
  nlohmann::json quad = test::quadPrimitive(b, -1, -1, 1, 1);
  b.add("images", {{"uri", "gone.png"}});
  b.add("images", {{"uri", "broken.png"}});
  b.add("textures", {{"source", 0}});
  b.add("textures", {{"source", 1}});
  quad["material"] = b.add("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}, {"baseColorFactor", {1, 0.5, 0.25, 1}}}},
                                         {"emissiveTexture", {{"index", 1}}}, {"emissiveFactor", {1, 1, 1}}});
  b.scene({b.add("nodes", {{"mesh", b.add("meshes", {{"primitives", {quad}}})}})});
  write("broken.png", "\x89PNG but not really");
  const std::string path = write("m.gltf", b.embedded());
  scenefile::GltfContent content = scenefile::loadGltf(path);
  ASSERT_EQ(content.warnings.size(), 2u);
  EXPECT_NE(content.warnings[0].find("image 0 cannot be read: drawn without it"), std::string::npos) << content.warnings[0];
  EXPECT_NE(content.warnings[1].find("image 1 cannot be decoded"), std::string::npos) << content.warnings[1];
  Scene scene = scenefile::gltfScene(std::move(content));
  const auto draws = scene.collectDraws();
  ASSERT_EQ(draws.size(), 1u);
  EXPECT_EQ(draws[0].texture, nullptr);
  EXPECT_EQ(draws[0].material.emissionMap, nullptr);
  ASSERT_TRUE(draws[0].material.metalRough);
  EXPECT_EQ(draws[0].material.metalRough->baseColor, glm::vec3(1, 0.5f, 0.25f));
  EXPECT_THROW(scenefile::loadSceneFile(path, {std::nullopt, "", std::nullopt, true}), scenefile::SceneFileError);
}

TEST_F(WildFiles, Utf16IsNamedAndAByteOrderMarkIsSkipped) {
  const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::string utf16 = "\xff\xfe";
  for (char c : text) utf16 += std::string{c, '\0'};
  for (const std::string& wide : {utf16, utf16.substr(2)}) {
    try {
      PolygonMesh::parse(wide, "wide.obj");
      ADD_FAILURE() << "UTF-16 read";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("wide.obj: it is UTF-16 text"), std::string::npos) << e.what();
    }
  }
  auto mesh = PolygonMesh::parse("\xef\xbb\xbf" + text, "bom.obj");
  EXPECT_EQ(mesh->data().vertices.size(), 3u);
}

TEST_F(WildFiles, ObjLinesAndPointsArePartsOfTheirOwnDrawnUnlit) {
  write("shapes.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 2 2\nf 1 2 3\nl 1 2 3\np 4\np 1\n");
  auto parts = scenefile::objParts((dir_ / "shapes.obj").string(), false, "shapes");
  ASSERT_EQ(parts.size(), 3u);
  size_t faces = 0;
  for (const auto& part : parts) {
    const MeshData mesh = part->geometry->mesh();
    if (mesh.topology == Topology::Lines) {
      EXPECT_EQ(mesh.indices.size(), 4u) << "a polyline of three vertices is two segments";
      EXPECT_EQ(mesh.vertices[mesh.indices[3]].position, glm::vec3(0, 1, 0));
    } else if (mesh.topology == Topology::Points) {
      ASSERT_EQ(mesh.indices.size(), 2u);
      EXPECT_EQ(mesh.vertices[mesh.indices[0]].position, glm::vec3(2, 2, 2));
    } else {
      ++faces;
      EXPECT_FALSE(part->material.unlit);
      continue;
    }
    EXPECT_TRUE(part->material.unlit);
    EXPECT_FALSE(part->castsShadow);
    EXPECT_EQ(part->geometry->size().triangles, 0u);
  }
  EXPECT_EQ(faces, 1u);
  // An OBJ of lines alone is a scene too, no longer "no faces".
  write("wire.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n");
  Scene wire = scenefile::loadSceneFile((dir_ / "wire.obj").string());
  ASSERT_EQ(wire.collectDraws().size(), 1u);
  EXPECT_EQ(wire.collectDraws()[0].geometry->mesh().topology, Topology::Lines);
}

}  // namespace
}  // namespace motorka
