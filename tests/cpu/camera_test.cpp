// The camera's view and Vulkan projection: y down, depth 0..1, reversed or standard.
#include "scene/camera.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <limits>

namespace motorka {
namespace {

glm::vec3 ndc(const glm::mat4& P, const glm::vec3& view) {
  glm::vec4 clip = P * glm::vec4(view, 1.0f);
  return glm::vec3(clip) / clip.w;
}

TEST(Projection, ReversedMapsNearToOneAndFarToZero) {
  glm::mat4 P = perspectiveVulkan(1.0f, 1.5f, 0.1f, 100.0f, DepthMode::Reversed);
  EXPECT_NEAR(ndc(P, {0, 0, -0.1f}).z, 1.0f, 1e-6f);
  EXPECT_NEAR(ndc(P, {0, 0, -100.0f}).z, 0.0f, 1e-6f);
  EXPECT_GT(ndc(P, {0, 0, -1.0f}).z, ndc(P, {0, 0, -2.0f}).z);  // nearer is greater
}

TEST(Projection, StandardMapsNearToZeroAndFarToOne) {
  glm::mat4 P = perspectiveVulkan(1.0f, 1.5f, 0.1f, 100.0f, DepthMode::Standard);
  EXPECT_NEAR(ndc(P, {0, 0, -0.1f}).z, 0.0f, 1e-6f);
  EXPECT_NEAR(ndc(P, {0, 0, -100.0f}).z, 1.0f, 1e-5f);
}

TEST(Projection, InfiniteFarPlane) {
  float inf = std::numeric_limits<float>::infinity();
  glm::mat4 R = perspectiveVulkan(1.0f, 1.0f, 0.5f, inf, DepthMode::Reversed);
  EXPECT_NEAR(ndc(R, {0, 0, -0.5f}).z, 1.0f, 1e-6f);
  EXPECT_NEAR(ndc(R, {0, 0, -5e6f}).z, 1e-7f, 1e-8f);
  glm::mat4 S = perspectiveVulkan(1.0f, 1.0f, 0.5f, inf, DepthMode::Standard);
  EXPECT_NEAR(ndc(S, {0, 0, -0.5f}).z, 0.0f, 1e-6f);
  EXPECT_LT(ndc(S, {0, 0, -1e6f}).z, 1.0f);
}

TEST(Projection, YPointsDownAndFovFillsTheFrame) {
  float fov = 0.8f, aspect = 2.0f;
  glm::mat4 P = perspectiveVulkan(fov, aspect, 0.1f, 10.0f, DepthMode::Reversed);
  float t = std::tan(fov / 2);
  glm::vec3 top = ndc(P, {0, t, -1});          // top edge of the view: y = -1 in Vulkan
  glm::vec3 right = ndc(P, {t * aspect, 0, -1});
  EXPECT_NEAR(top.y, -1.0f, 1e-6f);
  EXPECT_NEAR(right.x, 1.0f, 1e-6f);
}

TEST(Projection, RejectsNonsense) {
  EXPECT_THROW(perspectiveVulkan(1.0f, 1.0f, 1.0f, 0.5f, DepthMode::Reversed), std::invalid_argument);
  EXPECT_THROW(perspectiveVulkan(0.0f, 1.0f, 0.1f, 10.0f, DepthMode::Reversed), std::invalid_argument);
  EXPECT_THROW(perspectiveVulkan(1.0f, std::nanf(""), 0.1f, 10.0f, DepthMode::Reversed), std::invalid_argument);
}

TEST(View, EyeGoesToTheOriginAndLookatDownMinusZ) {
  glm::vec3 eye(3, 2, 5), lookat(-1, 0.5f, 0);
  glm::mat4 V = lookAtView(eye, lookat, {0, 1, 0});
  glm::vec4 e = V * glm::vec4(eye, 1);
  glm::vec4 l = V * glm::vec4(lookat, 1);
  EXPECT_NEAR(glm::length(glm::vec3(e)), 0.0f, 1e-5f);
  EXPECT_NEAR(l.x, 0.0f, 1e-5f);
  EXPECT_NEAR(l.y, 0.0f, 1e-5f);
  EXPECT_NEAR(l.z, -glm::length(eye - lookat), 1e-5f);
  // Up stays up: a point above lookat has positive view y.
  EXPECT_GT((V * glm::vec4(lookat + glm::vec3(0, 1, 0), 1)).y, 0.0f);
}

TEST(View, ParallelUpFallsBackWithoutNaN) {
  for (glm::vec3 eye : {glm::vec3(0, 5, 0), glm::vec3(0, -5, 0)}) {
    glm::mat4 V = lookAtView(eye, {0, 0, 0}, {0, 1, 0});
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) ASSERT_FALSE(std::isnan(V[c][r]));
    glm::vec4 o = V * glm::vec4(0, 0, 0, 1);
    EXPECT_NEAR(o.z, -5.0f, 1e-5f);
    // Still a rotation: orthonormal rows.
    glm::mat3 R(V);
    glm::mat3 I = R * glm::transpose(R);
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) EXPECT_NEAR(I[c][r], c == r ? 1.0f : 0.0f, 1e-6f);
  }
}

}  // namespace
}  // namespace motorka
