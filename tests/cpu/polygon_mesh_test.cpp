// OBJ loading through tinyobjloader: data, smooth normals, and clear errors.
#include "geometry/polygon_mesh.hpp"

#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <unistd.h>

namespace motorka {
namespace {

const char* kQuadWithEverything = R"(# a unit quad in z = 0, two triangles
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
f 1/1/1 2/2/1 3/3/1
f 1/1/1 3/3/1 4/4/1
)";

TEST(PolygonMesh, ReadsPositionsTexcoordsAndNormals) {
  auto mesh = PolygonMesh::parse(kQuadWithEverything, "quad.obj");
  const MeshData& d = mesh->data();
  EXPECT_EQ(d.topology, Topology::Triangles);
  EXPECT_EQ(d.indices.size(), 6u);
  EXPECT_EQ(d.vertices.size(), 4u);  // shared between the two triangles
  EXPECT_EQ(d.triangleCount(), 2u);
  for (const Vertex& v : d.vertices) {
    EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
    EXPECT_EQ(v.texcoord, glm::vec2(v.position.x, v.position.y));
  }
}

TEST(PolygonMesh, TriangulatesPolygonsAndComputesSmoothNormals) {
  // A unit cube's six quads, no normals: each corner's normal is the normalized sum of its faces'.
  const char* cube = R"(
v -1 -1 -1
v 1 -1 -1
v 1 1 -1
v -1 1 -1
v -1 -1 1
v 1 -1 1
v 1 1 1
v -1 1 1
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 4 8 7 3
f 1 5 8 4
f 2 3 7 6
)";
  auto mesh = PolygonMesh::parse(cube, "cube.obj", true);
  const MeshData& d = mesh->data();
  EXPECT_EQ(d.triangleCount(), 12u);
  EXPECT_EQ(d.vertices.size(), 8u);
  EXPECT_TRUE(mesh->closed());
  for (const Vertex& v : d.vertices) {
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(v.normal, glm::normalize(v.position)), 1.0f, 1e-6f);  // corners point outward
  }
}

std::string errorOf(const std::string& text) {
  try {
    PolygonMesh::parse(text, "bad.obj");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(PolygonMesh, MissingFileNamesTheFile) {
  try {
    PolygonMesh::load("/nonexistent/dir/teapot.obj");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/teapot.obj"), std::string::npos) << e.what();
  }
}

TEST(PolygonMesh, MalformedFilesGiveOneClearError) {
  for (const char* bad : {"", "# nothing but a comment\n", "v 0 0 0\nv 1 0 0\n", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n",
                          "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
                          "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -14\n" /* found by fuzz_obj */}) {
    std::string error = errorOf(bad);
    EXPECT_FALSE(error.empty()) << "accepted: " << bad;
    EXPECT_NE(error.find("bad.obj"), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << "more than one line: " << error;
  }
}

// Found by fuzz_obj once tinyobjloader was instrumented: a skin-weight joint id beyond int's range,
// which tinyobjloader converts unchecked (undefined behaviour), is refused before it gets there.
TEST(PolygonMesh, ASkinWeightBeyondIntIsRefused) {
  std::string error = errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nvw 1 099999999999999999 0\nf 1 2 3\n");
  EXPECT_NE(error.find("bad.obj:4: '099999999999999999' is out of range for a vw line"), std::string::npos) << error;
  EXPECT_TRUE(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nvw 1 2 0.5\nf 1 2 3\n").empty());  // an ordinary one still loads
  // Exactly 0, but tinyobjloader makes it 0 x 10^999999 = NaN before the conversion (fuzz_obj).
  error = errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nvw 1 0E999999\nf 1 2 3\n");
  EXPECT_NE(error.find("bad.obj:4: '0E999999' has an exponent beyond 300"), std::string::npos) << error;
  EXPECT_TRUE(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nvw 1 2 5e-1\nf 1 2 3\n").empty());
  // tinyobjloader takes no '#' on a vw line as a comment: it read 9E9 as a joint id (fuzz_obj).
  error = errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nvw #1E0 9E9\nf 1 2 3\n");
  EXPECT_NE(error.find("bad.obj:4: '#1E0' is not a finite number"), std::string::npos) << error;
  error = errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nvw 1 9E9\nf 1 2 3\n");
  EXPECT_NE(error.find("bad.obj:4: '9E9' is out of range for a vw line"), std::string::npos) << error;
  // Below int's maximum, but tinyobjloader reads it as a float, which rounds it to 2^31 (fuzz_obj).
  error = errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nvw 1 000000000002147483645\nf 1 2 3\n");
  EXPECT_NE(error.find("bad.obj:4: '000000000002147483645' is out of range for a vw line"), std::string::npos) << error;
  EXPECT_TRUE(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nvw 1 2000000000 0.5\nf 1 2 3\n").empty());
}

// tinyobjloader keeps a number's exponent in an int: ten digits overflow it (undefined; fuzz_obj
// found "0e2147483649", a zero that from_chars takes), wherever it parses a number: coordinates,
// colours after a '#', tag lines.
TEST(PolygonMesh, AnExponentBeyond300IsRefusedWhereverTinyobjloaderReadsANumber) {
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  for (const char* line : {"vn 0e2147483649 0 1", "v 1 1 0e2147483649", "vt 0.5 0E+301", "v 1 1 1 # 0e2147483649",
                           "t crease 0/1/0 0e2147483649", "t crease 0/2/0 # 0e-2147483649"}) {
    const std::string error = errorOf(triangle + line + "\nf 1 2 3\n");
    EXPECT_NE(error.find("bad.obj:4: '"), std::string::npos) << line << ": " << error;
    EXPECT_NE(error.find("' has an exponent beyond 300"), std::string::npos) << line << ": " << error;
  }
  // Exponents up to 300, leading zeros, names with an e and comments past the parsed words still load.
  for (const char* line : {"vn 0 0 1e300", "vt 0.5 1e-0000000000300", "t crease 2/1/0 1 2 3.5e2", "t edge 0/0/1 hello",
                           "vn 0 0 1 # see e99999", "v 1 1 1 1 1 1 # e99999"}) {
    EXPECT_EQ(errorOf(triangle + line + "\nf 1 2 3\n"), "") << line;
  }
}

// tinyobjloader ends a line at "\n", "\r\n" or a lone "\r"; the checks cut lines the same way and
// count them as it does (fuzz_obj: a vw line after "\r\r" went unchecked, its '0E000E99' became NaN).
TEST(PolygonMesh, LinesEndAtCarriageReturnsAsTinyobjloaderCutsThem) {
  std::string error = errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\r\rvw 1 0E000E99\nf 1 2 3\n");
  EXPECT_NE(error.find("bad.obj:5: '0E000E99' is not a finite number"), std::string::npos) << error;
  error = errorOf("v 0 0 0\rv 1 0 0\rv 0 1 0\rvw 1 9E9\rf 1 2 3\r");
  EXPECT_NE(error.find("bad.obj:4: '9E9' is out of range for a vw line"), std::string::npos) << error;
  error = errorOf("v 0 0 0\r\nv 1 0 0\r\nv 0 nan 0\r\nf 1 2 3\r\n");
  EXPECT_NE(error.find("bad.obj:3: 'nan' is not a finite number"), std::string::npos) << error;
  // Files with old-Mac and Windows line ends still load, whole.
  for (const char* text : {"v 0 0 0\rv 1 0 0\rv 0 1 0\rvw 1 2 0.5\rf 1 2 3", "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n"}) {
    EXPECT_EQ(PolygonMesh::parse(text, "good.obj")->data().triangleCount(), 1u) << text;
  }
}

TEST(PolygonMesh, OutOfRangeIndexNamesTheLine) {
  std::string error = errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  EXPECT_NE(error.find("line"), std::string::npos) << error;
}

// A coordinate whose square overflows a float would make the bounding box and the framing camera
// infinite; it is refused with its line, and the largest allowed one still loads.
TEST(PolygonMesh, ACoordinateBeyond1e18IsRefused) {
  std::string error = errorOf("v 0 0 0\nv 1 0 0\nv 0 3e38 0\nf 1 2 3\n");
  EXPECT_NE(error.find("bad.obj:3: '3e38' is out of range (coordinates up to 1e18)"), std::string::npos) << error;
  EXPECT_NE(errorOf("v 0 0 0\nv -1.5e18 0 0\nv 0 1 0\nf 1 2 3\n").find("bad.obj:2:"), std::string::npos);
  EXPECT_TRUE(errorOf("v 0 0 0\nv 1e18 0 0\nv 0 -1e18 0\nf 1 2 3\n").empty());
}

TEST(PolygonMesh, LoadsFromAFile) {
  auto path = std::filesystem::temp_directory_path() / "motorka_quad_test.obj";
  std::ofstream(path) << kQuadWithEverything;
  auto mesh = PolygonMesh::load(path.string());
  EXPECT_EQ(mesh->data().triangleCount(), 2u);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace motorka


namespace motorka {
namespace {

// Two unit squares side by side, a material each from the library beside the file.
const char* kTwoMaterials = R"(mtllib two.mtl
v -1 -1 0
v 0 -1 0
v 0 1 0
v -1 1 0
v 1 -1 0
v 1 1 0
usemtl red
f 1 2 3 4
usemtl blue
f 2 5 6 3
)";

TEST(PolygonMesh, VertexColoursAfterThePositionAreKeptWhereSomeAreNotWhite) {
  const auto coloured = PolygonMesh::parse("v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 2\nf 1 2 3\n", "rgb.obj");
  const MeshData& d = coloured->data();
  ASSERT_EQ(d.colours.size(), 3u);
  EXPECT_EQ(d.colours[0], glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(d.colours[2], glm::vec4(0, 0, 1, 1));  // clamped to [0, 1]
  EXPECT_TRUE(PolygonMesh::parse("v 0 0 0 1 1 1\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "white.obj")->data().colours.empty());
  EXPECT_TRUE(PolygonMesh::parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "plain.obj")->data().colours.empty());
}

TEST(PolygonMesh, AnObjSplitsIntoAPartPerMtlMaterial) {
  const auto dir = std::filesystem::temp_directory_path() / ("motorka_obj_parts_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "two.obj") << kTwoMaterials;
  std::ofstream(dir / "two.mtl") << "newmtl red\nKd 0.9 0.1 0.1\nKs 0.2 0.3 0.4\nNs 20\nd 0.5\nmap_Kd bricks.png\n"
                                     "newmtl blue\nKd 0.1 0.2 0.9\n";
  const std::vector<ObjPart> parts = PolygonMesh::loadParts((dir / "two.obj").string());
  ASSERT_EQ(parts.size(), 2u);
  ASSERT_TRUE(parts[0].material && parts[1].material);
  EXPECT_EQ(parts[0].material->name, "red");
  EXPECT_EQ(parts[0].material->kd, glm::vec3(0.9f, 0.1f, 0.1f));
  EXPECT_EQ(parts[0].material->ks, glm::vec3(0.2f, 0.3f, 0.4f));
  EXPECT_FLOAT_EQ(parts[0].material->shininess, 20.0f);
  EXPECT_FLOAT_EQ(parts[0].material->dissolve, 0.5f);
  EXPECT_EQ(parts[0].material->diffuseMap, (dir / "bricks.png").string());
  EXPECT_EQ(parts[1].material->name, "blue");
  EXPECT_TRUE(parts[1].material->diffuseMap.empty());
  // Each part holds its own square: two triangles, all on its side of x = 0.
  for (size_t p = 0; p < 2; ++p) {
    const MeshData& d = parts[p].mesh->data();
    EXPECT_EQ(d.indices.size(), 6u);
    for (const Vertex& v : d.vertices) EXPECT_TRUE(p == 0 ? v.position.x <= 0.0f : v.position.x >= 0.0f);
  }
  // Without its library the faces keep no material: one part of every face.
  std::filesystem::remove(dir / "two.mtl");
  const std::vector<ObjPart> bare = PolygonMesh::loadParts((dir / "two.obj").string());
  ASSERT_EQ(bare.size(), 1u);
  EXPECT_FALSE(bare[0].material);
  EXPECT_EQ(bare[0].mesh->data().indices.size(), 12u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace motorka
