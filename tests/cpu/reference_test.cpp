// The CPU reference renderer's rays and intersections.
#include "geometry/surfaces.hpp"
#include "reference/ray_caster.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace motorka {
namespace {

TEST(PixelRay, CentrePixelOfAnOddImageLooksAtLookat) {
  Camera camera;
  camera.eye = {1, 2, 3};
  camera.lookat = {-2, 0, 1};
  camera.aspect = 5.0f / 3.0f;
  reference::Ray ray = reference::pixelRay(camera, 5, 3, 2, 1);
  glm::dvec3 expected = glm::normalize(glm::dvec3(camera.lookat - camera.eye));
  EXPECT_NEAR(glm::dot(glm::normalize(ray.direction), expected), 1.0, 1e-7);
}

TEST(PixelRay, AgreesWithTheProjection) {
  Camera camera;
  camera.eye = {0, 1, 4};
  camera.aspect = 640.0f / 480.0f;
  glm::dmat4 PV = glm::dmat4(camera.projection()) * glm::dmat4(camera.view());
  for (auto [x, y] : {std::pair{10.0, 20.0}, std::pair{600.0, 470.0}, std::pair{320.0, 5.0}}) {
    reference::Ray ray = reference::pixelRay(camera, 640, 480, x, y);
    glm::dvec4 clip = PV * glm::dvec4(ray.origin + 3.0 * ray.direction, 1.0);
    double px = (clip.x / clip.w + 1) / 2 * 640 - 0.5, py = (clip.y / clip.w + 1) / 2 * 480 - 0.5;
    EXPECT_NEAR(px, x, 1e-3);
    EXPECT_NEAR(py, y, 1e-3);
  }
}

TEST(Intersect, TransformedSphereAndPlane) {
  Scene scene;
  auto ball = std::make_unique<Object>();
  ball->geometry = std::make_shared<SurfaceGeometry>(std::make_shared<Sphere>(), 4, 4, true);
  ball->transform.scale = glm::vec3(2.0f);
  ball->transform.translation = {0, 0, -10};
  scene.add(std::move(ball));
  auto ground = std::make_unique<Object>();
  ground->geometry = std::make_shared<SurfaceGeometry>(std::make_shared<Plane>(), 1, 1, false);
  ground->transform.scale = glm::vec3(100.0f);
  ground->transform.translation = {0, 0, -20};
  scene.add(std::move(ground));
  std::vector<DrawItem> draws = scene.collectDraws();

  auto hit = reference::intersect(draws, {{0, 0, 0}, {0, 0, -1}});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->item, 0);
  EXPECT_NEAR(hit->t, 8.0, 1e-5);
  EXPECT_NEAR(hit->normal.z, 1.0, 1e-12);

  auto past = reference::intersect(draws, {{5, 0, 0}, {0, 0, -1}});  // misses the sphere
  ASSERT_TRUE(past);
  EXPECT_EQ(past->item, 1);
  EXPECT_NEAR(past->t, 20.0, 1e-5);  // Minv is float: 1/100 carries a relative error of 1e-7

  EXPECT_FALSE(reference::intersect(draws, {{0, 0, 0}, {0, 0, 1}}));
}

}  // namespace
}  // namespace motorka
