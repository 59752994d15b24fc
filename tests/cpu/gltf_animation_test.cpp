// glTF animations as the engine's tracks: LINEAR translation, STEP scale and CUBICSPLINE and
// LINEAR (spherical) rotation, each at hand-computed times; every track loops with the
// animation's whole length; one animation of several chosen by index or name; the time span the
// overlay's slider shows; a bad sampler is one line. A skinned two-bone cylinder bends as
// linear-blend skinning says, within 1e-5.
#include "scene/animated_object.hpp"
#include "scene_file/gltf_loader.hpp"
#include "support/gltf_builder.hpp"
#include "support/skinned_cylinder.hpp"
#include "scene/skin.hpp"
#include "scene_file/gltf_loader.hpp"

#include <filesystem>
#include <fstream>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

namespace motorka {
namespace {

using nlohmann::json;
using test::GltfBuilder;

class GltfAnimation : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("motorka_gltf_anim_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  scenefile::GltfContent load(const GltfBuilder& b, const std::string& animation = "") {
    const std::string path = (dir_ / "a.gltf").string();
    std::ofstream(path) << b.embedded();
    return scenefile::loadGltf(path, {true, animation});
  }
  std::filesystem::path dir_;
};

int scalars(GltfBuilder& b, const std::vector<float>& v) { return b.accessor(v.data(), v.size() * 4, 5126, "SCALAR", v.size()); }

// A cube node and a second one, with animations: "move" (translation LINEAR over 0..2 s, scale
// STEP over 0..1 s, rotation CUBICSPLINE over 0..4 s on the cube) and "turn" (a LINEAR rotation
// of the second node).
GltfBuilder animatedFile() {
  GltfBuilder b;
  const int mesh = b.add("meshes", {{"primitives", {test::cubePrimitive(b)}}});
  b.scene({b.add("nodes", {{"name", "cube"}, {"mesh", mesh}}), b.add("nodes", {{"name", "other"}, {"mesh", mesh}})});
  const int t2 = scalars(b, {0, 2}), t1 = scalars(b, {0, 1}), t4 = scalars(b, {0, 4});
  const int moves = b.vec3s({{0, 0, 0}, {4, 2, 0}});
  const int scales = b.vec3s({{1, 1, 1}, {2, 2, 2}});
  // CUBICSPLINE: in-tangent, value, out-tangent per key (quaternions x, y, z, w).
  const glm::vec4 q0(0, 0, 0, 1), q1(0, 0, std::sin(0.5f), std::cos(0.5f));
  const std::vector<glm::vec4> spline{glm::vec4(0), q0, glm::vec4(0, 0, 0.2f, 0), glm::vec4(0, 0, 0.1f, 0), q1, glm::vec4(0)};
  const int turns = b.vec4s(spline);
  const int quarter = b.vec4s({q0, glm::vec4(0, std::sin(0.25f * 3.14159265f), 0, std::cos(0.25f * 3.14159265f))});
  b.add("animations", {{"name", "move"},
                       {"samplers", {{{"input", t2}, {"output", moves}}, {{"input", t1}, {"output", scales}, {"interpolation", "STEP"}},
                                     {{"input", t4}, {"output", turns}, {"interpolation", "CUBICSPLINE"}}}},
                       {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}},
                                     {{"sampler", 1}, {"target", {{"node", 0}, {"path", "scale"}}}},
                                     {{"sampler", 2}, {"target", {{"node", 0}, {"path", "rotation"}}}}}}});
  b.add("animations", {{"name", "turn"},
                       {"samplers", {{{"input", t2}, {"output", quarter}}}},
                       {"channels", {{{"sampler", 0}, {"target", {{"node", 1}, {"path", "rotation"}}}}}}});
  return b;
}

glm::dquat rotationOf(const Transform& t) { return glm::angleAxis(double(t.angle), glm::dvec3(t.axis)); }

TEST_F(GltfAnimation, ChannelsDriveTheirNodesAtHandComputedTimes) {
  scenefile::GltfContent c = load(animatedFile());
  EXPECT_EQ(c.animation, "move");
  EXPECT_DOUBLE_EQ(c.animationLength, 4.0);
  auto* cube = dynamic_cast<AnimatedObject*>(c.roots.at(0).get());
  ASSERT_NE(cube, nullptr);
  EXPECT_EQ(dynamic_cast<AnimatedObject*>(c.roots.at(1).get()), nullptr) << "'turn' is not the one playing";
  EXPECT_DOUBLE_EQ(cube->animationSpan(), 4.0);

  cube->animate(0.0, 0.5);  // translation a quarter of the way; scale still the first key (STEP)
  EXPECT_NEAR(cube->transform.translation.x, 1.0, 1e-12);
  EXPECT_NEAR(cube->transform.translation.y, 0.5, 1e-12);
  EXPECT_EQ(cube->transform.scale, glm::vec3(1.0f));
  cube->animate(0.0, 1.5);
  EXPECT_EQ(cube->transform.scale, glm::vec3(2.0f));
  // The spline at t = 1 (s = 1/4, dt = 4): h00 v0 + h10 dt b0 + h01 v1 + h11 dt a1, normalized.
  const double s = 0.25, s2 = s * s, s3 = s2 * s, dt = 4.0;
  const glm::dvec4 v0(0, 0, 0, 1), v1(0, 0, std::sin(0.5f), std::cos(0.5f)), b0(0, 0, 0.2f, 0), a1(0, 0, 0.1f, 0);
  glm::dvec4 q = (2 * s3 - 3 * s2 + 1) * v0 + (s3 - 2 * s2 + s) * dt * b0 + (-2 * s3 + 3 * s2) * v1 + (s3 - s2) * dt * a1;
  q /= glm::length(q);
  cube->animate(0.0, 1.0);
  const glm::dquat got = rotationOf(cube->transform);
  EXPECT_NEAR(std::abs(glm::dot(got, glm::dquat(q.w, q.x, q.y, q.z))), 1.0, 1e-6);
  // Past its last key each track holds it, until the animation's length, then all loop.
  cube->animate(0.0, 3.0);
  EXPECT_NEAR(cube->transform.translation.x, 4.0, 1e-12);
  cube->animate(0.0, 4.5);
  EXPECT_NEAR(cube->transform.translation.x, 1.0, 1e-12);
  EXPECT_EQ(cube->transform.scale, glm::vec3(1.0f));
}

TEST_F(GltfAnimation, OneOfSeveralIsChosenByIndexOrName) {
  for (const std::string which : {"1", "turn"}) {
    scenefile::GltfContent c = load(animatedFile(), which);
    EXPECT_EQ(c.animation, "turn");
    EXPECT_EQ(dynamic_cast<AnimatedObject*>(c.roots.at(0).get()), nullptr);
    auto* other = dynamic_cast<AnimatedObject*>(c.roots.at(1).get());
    ASSERT_NE(other, nullptr);
    other->animate(0.0, 1.0);  // LINEAR rotation: halfway on the sphere, a quarter turn about y
    EXPECT_NEAR(double(other->transform.angle), 3.14159265 / 4, 1e-6);
    EXPECT_NEAR(double(other->transform.axis.y), 1.0, 1e-6);
  }
  try {
    load(animatedFile(), "walk");
    ADD_FAILURE() << "no error";
  } catch (const scenefile::GltfError& e) {
    EXPECT_NE(std::string(e.what()).find("no animation 'walk' (the file has 0 'move', 1 'turn')"), std::string::npos) << e.what();
  }
}

TEST_F(GltfAnimation, BadSamplersAreOneClearLine) {
  auto fails = [&](auto&& edit, const std::string& says) {
    GltfBuilder b = animatedFile();
    edit(b);
    try {
      load(b);
      ADD_FAILURE() << "no error; expected " << says;
    } catch (const scenefile::GltfError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  fails([](GltfBuilder& b) { b.json["animations"][0]["channels"][0]["sampler"] = 7; }, "animation 0 channel 0: sampler 7 does not exist");
  fails([](GltfBuilder& b) { b.json["animations"][0]["samplers"][0]["interpolation"] = "BOUNCE"; }, "unknown interpolation 'BOUNCE'");
  fails([](GltfBuilder& b) { b.json["animations"][0]["samplers"][0]["output"] = b.vec3s({{0, 0, 0}}); }, "1 output values for 2 key times");
  fails([](GltfBuilder& b) { b.json["animations"][0]["samplers"][0]["input"] = scalars(b, {1, 0.5f}); }, "key times must increase from 0");
}

TEST_F(GltfAnimation, ASkinnedTwoBoneCylinderBendsAsLinearBlendSkinningSays) {
  GltfBuilder b;
  const int node = test::skinnedCylinder(b, 3.14159265358979 / 2);  // the elbow bent a quarter turn
  b.scene({node, 1});
  Scene scene = scenefile::gltfScene(load(b));
  const std::vector<DrawItem> draws = scene.collectDraws();
  ASSERT_EQ(draws.size(), 1u);
  ASSERT_EQ(draws[0].jointMatrices.size(), 2u);
  const MeshData rest = draws[0].geometry->mesh();
  ASSERT_EQ(rest.joints.size(), rest.vertices.size());
  const MeshData posed = skinnedMesh(rest, draws[0].jointMatrices);
  // By hand: the elbow turns about z at (0, 1, 0); each vertex blends the turned point and itself.
  const test::SkinnedCylinder c = test::skinnedCylinderArrays();
  ASSERT_EQ(posed.vertices.size(), c.positions.size());
  for (size_t i = 0; i < c.positions.size(); ++i) {
    const glm::dvec3 p(c.positions[i]);
    const glm::dvec3 turned(-(p.y - 1.0), p.x + 1.0, p.z);
    const double w = c.elbowWeights[i];
    const glm::dvec3 expected = (1.0 - w) * p + w * turned;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(posed.vertices[i].position[k], expected[k], 1e-5) << "vertex " << i;
  }
  // The tip went from (0, 2, 0) to (-1, 1, 0): the cylinder bends.
  EXPECT_NEAR(posed.vertices[16 * 16].position.x, -1.0 + 0.0, 0.31);
  EXPECT_NEAR(posed.vertices[16 * 16].position.y, 1.0, 0.31);
}

}  // namespace
}  // namespace motorka
