// Object transforms: M = T*R*S for column vectors, and Minv composed from the inverse factors.
#include "geometry/surfaces.hpp"
#include "scene/scene.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <random>

namespace motorka {
namespace {

void expectIdentity(const glm::dmat4& m, double tolerance) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(m[c][r], c == r ? 1.0f : 0.0f, tolerance) << "at " << c << "," << r;
}

Transform randomTransform(std::mt19937& rng) {
  std::uniform_real_distribution<float> unit(-1, 1), scale(0.3f, 3.0f), angle(-6.3f, 6.3f);
  Transform t;
  t.scale = {scale(rng), scale(rng), scale(rng)};
  t.axis = {unit(rng), unit(rng), unit(rng)};
  t.angle = angle(rng);
  t.translation = {3 * unit(rng), 3 * unit(rng), 3 * unit(rng)};
  return t;
}

TEST(Transform, ScalesThenRotatesThenTranslates) {
  Transform t;
  t.scale = {2, 1, 1};
  t.axis = {0, 0, 1};
  t.angle = 3.14159265f / 2;
  t.translation = {10, 0, 0};
  glm::dvec4 p = t.matrix() * glm::dvec4(1, 0, 0, 1);  // (1,0,0) -> (2,0,0) -> (0,2,0) -> (10,2,0)
  EXPECT_NEAR(p.x, 10.0f, 1e-5f);
  EXPECT_NEAR(p.y, 2.0f, 1e-5f);
  EXPECT_NEAR(p.z, 0.0f, 1e-5f);
}

TEST(Transform, InverseUndoesIt) {
  std::mt19937 rng(7);
  for (int i = 0; i < 200; ++i) {
    Transform t = randomTransform(rng);
    expectIdentity(t.matrix() * t.inverse(), 1e-12);
  }
}

TEST(ObjectTree, ComposedMTimesMinvIsIdentity) {
  std::mt19937 rng(11);
  auto geometry = std::make_shared<SurfaceGeometry>(std::make_shared<Sphere>(), 2, 2, true);
  for (int trial = 0; trial < 20; ++trial) {
    Scene scene;
    auto root = std::make_unique<Object>();
    root->transform = randomTransform(rng);
    root->geometry = geometry;
    Object* parent = root.get();
    for (int depth = 0; depth < 5; ++depth) {  // a chain five deep, like the lamp
      auto child = std::make_unique<Object>();
      child->transform = randomTransform(rng);
      child->geometry = geometry;
      parent = &parent->add(std::move(child));
    }
    scene.add(std::move(root));
    std::vector<DrawItem> draws = scene.collectDraws();
    ASSERT_EQ(draws.size(), 6u);
    for (const DrawItem& d : draws) expectIdentity(d.M * d.Minv, 1e-5);
  }
}

TEST(ObjectTree, StateIsPassedByValueSoSiblingsDoNotInterfere) {
  auto geometry = std::make_shared<SurfaceGeometry>(std::make_shared<Plane>(), 1, 1, false);
  Scene scene;
  auto root = std::make_unique<Object>();
  root->transform.translation = {1, 0, 0};
  for (float x : {5.0f, 7.0f}) {
    auto child = std::make_unique<Object>();
    child->geometry = geometry;
    child->transform.translation = {0, x, 0};
    root->add(std::move(child));
  }
  scene.add(std::move(root));
  std::vector<DrawItem> draws = scene.collectDraws();
  ASSERT_EQ(draws.size(), 2u);
  EXPECT_EQ(glm::dvec3(draws[0].M[3]), glm::dvec3(1, 5, 0));
  EXPECT_EQ(glm::dvec3(draws[1].M[3]), glm::dvec3(1, 7, 0));  // not 1, 12
}

}  // namespace
}  // namespace motorka
