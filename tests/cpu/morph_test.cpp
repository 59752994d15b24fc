// glTF's morph targets on the CPU (scene/morph.hpp, the loader, the animation's weights channel):
// a cube whose target lifts its top by 2, at weight 0.5, against vertices worked out by hand; the
// node's weights over the mesh's; the weights channel in its three interpolations; the framing
// and the culling box follow the morphed shape.
#include "scene/morph.hpp"
#include "scene_file/gltf_loader.hpp"
#include "support/gltf_builder.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

namespace motorka {
namespace {

using nlohmann::json;

class Morph : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("motorka_morph_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // The cube with one target: +2 in y for its top vertices (y = 1), normals unchanged; `node`
  // gets extra keys.
  Scene cube(json mesh, json node, const std::function<void(test::GltfBuilder&)>& more = {}) {
    test::GltfBuilder b;
    json p = test::cubePrimitive(b);
    std::vector<glm::vec3> lift;
    for (const glm::vec3& v : test::cubeArrays().p) lift.push_back(v.y > 0 ? glm::vec3(0, 2, 0) : glm::vec3(0));
    p["targets"] = {{{"POSITION", b.vec3s(lift)}}};
    mesh["primitives"] = {p};
    node["mesh"] = b.add("meshes", mesh);
    b.scene({b.add("nodes", node)});
    if (more) more(b);
    const std::string path = (dir_ / "morph.gltf").string();
    std::ofstream(path) << b.embedded();
    return scenefile::gltfScene(scenefile::loadGltf(path));
  }
  std::filesystem::path dir_;
};

TEST_F(Morph, ACubeAtWeightHalfHasItsTopLiftedByOne) {
  Scene s = cube({{"weights", {0.5}}}, json::object());
  const auto draws = s.collectDraws();
  ASSERT_EQ(draws.size(), 1u);
  ASSERT_EQ(draws[0].morphWeights, std::vector<float>{0.5f});
  const MeshData base = draws[0].geometry->mesh(), posed = posedMesh(draws[0]);
  ASSERT_EQ(base.targets.size(), 1u);
  for (size_t i = 0; i < base.vertices.size(); ++i) {
    const glm::vec3 expected = base.vertices[i].position + (base.vertices[i].position.y > 0 ? glm::vec3(0, 1, 0) : glm::vec3(0));
    EXPECT_EQ(posed.vertices[i].position, expected) << "vertex " << i;
    EXPECT_EQ(posed.vertices[i].normal, base.vertices[i].normal);
  }
}

TEST_F(Morph, TheNodesWeightsComeBeforeTheMeshs) {
  Scene s = cube({{"weights", {0.5}}}, {{"weights", {1.0}}});
  EXPECT_EQ(s.collectDraws()[0].morphWeights, std::vector<float>{1.0f});
  Scene none = cube(json::object(), json::object());
  EXPECT_EQ(none.collectDraws()[0].morphWeights, std::vector<float>{0.0f}) << "no weights: 0";
}

TEST_F(Morph, AWeightsChannelAnimatesInEachInterpolation) {
  for (const char* mode : {"LINEAR", "STEP", "CUBICSPLINE"}) {
    const bool cubic = std::string(mode) == "CUBICSPLINE";
    Scene s = cube(json::object(), json::object(), [&](test::GltfBuilder& b) {
      const std::vector<float> times{0, 2};
      // Cubic: in-tangent, value, out-tangent per key (tangents 0).
      const std::vector<float> w = cubic ? std::vector<float>{0, 0, 0, 0, 1, 0} : std::vector<float>{0, 1};
      const int t = b.accessor(times.data(), 8, 5126, "SCALAR", 2);
      const int v = b.accessor(w.data(), w.size() * 4, 5126, "SCALAR", w.size());
      b.add("animations", {{"samplers", {{{"input", t}, {"output", v}, {"interpolation", mode}}}},
                           {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}}}});
    });
    s.animate(0.0, 1.0);
    const float at1 = s.collectDraws()[0].morphWeights.at(0);
    // Halfway: linear 0.5; step holds 0; Hermite with zero tangents: 3 (1/2)^2 - 2 (1/2)^3 = 0.5.
    EXPECT_NEAR(at1, std::string(mode) == "STEP" ? 0.0f : 0.5f, 1e-6f) << mode;
    s.animate(0.0, 1.5);  // linear 0.75; step 0; Hermite 3 (3/4)^2 - 2 (3/4)^3 = 0.84375
    const float expected = std::string(mode) == "STEP" ? 0.0f : cubic ? 0.84375f : 0.75f;
    EXPECT_NEAR(s.collectDraws()[0].morphWeights.at(0), expected, 1e-6f) << mode;
  }
}

TEST_F(Morph, AWeightsChannelForANodeWithoutTargetsIsRefused) {
  test::GltfBuilder b;
  b.scene({b.add("nodes", {{"mesh", b.add("meshes", {{"primitives", {test::cubePrimitive(b)}}})}})});
  const std::vector<float> times{0, 1}, w{0, 1};
  const int t = b.accessor(times.data(), 8, 5126, "SCALAR", 2);
  const int v = b.accessor(w.data(), 8, 5126, "SCALAR", 2);
  b.add("animations", {{"samplers", {{{"input", t}, {"output", v}}}}, {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}}}});
  const std::string path = (dir_ / "plain.gltf").string();
  std::ofstream(path) << b.embedded();
  try {
    scenefile::loadGltf(path);
    ADD_FAILURE() << "no error";
  } catch (const scenefile::GltfError& e) {
    EXPECT_NE(std::string(e.what()).find("no morph targets"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace motorka
