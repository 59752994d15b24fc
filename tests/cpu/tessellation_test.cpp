// Tessellation of parametric surfaces: counts, positions, normals and winding.
#include "geometry/surfaces.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <utility>

namespace motorka {
namespace {

// Visits every triangle of the strips with the winding the rasterizer gives it (odd triangles of
// a strip are flipped back, as Vulkan does).
template <class F>
void forEachTriangle(const MeshData& mesh, F&& f) {
  size_t start = 0;
  for (size_t i = 0; i <= mesh.indices.size(); ++i) {
    if (i < mesh.indices.size() && mesh.indices[i] != MeshData::kPrimitiveRestart) continue;
    for (size_t k = start; k + 2 < i; ++k) {
      uint32_t a = mesh.indices[k], b = mesh.indices[k + 1], c = mesh.indices[k + 2];
      if ((k - start) % 2 == 1) std::swap(a, b);
      f(mesh.vertices[a], mesh.vertices[b], mesh.vertices[c]);
    }
    start = i + 1;
  }
}

class StripCounts : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(StripCounts, MatchTheSeedsCreate) {
  auto [N, M] = GetParam();
  MeshData mesh = Sphere().tessellate(N, M);
  EXPECT_EQ(mesh.stripVertexCount(), size_t(M + 1) * 2 * size_t(N));
  EXPECT_EQ(mesh.vertices.size(), size_t(N + 1) * size_t(M + 1));
  EXPECT_EQ(mesh.indices.size(), size_t(M + 1) * 2 * size_t(N) + size_t(N - 1));  // plus restarts
  EXPECT_EQ(mesh.triangleCount(), size_t(2) * size_t(M) * size_t(N));
}

INSTANTIATE_TEST_SUITE_P(Sizes, StripCounts,
                         ::testing::Values(std::pair{1, 1}, std::pair{1, 5}, std::pair{3, 2}, std::pair{8, 8},
                                           std::pair{17, 31}, std::pair{64, 64}));

TEST(Tessellation, RefusesZeroStrips) {
  EXPECT_THROW(Plane().tessellate(0, 4), std::invalid_argument);
  EXPECT_THROW(Plane().tessellate(4, -1), std::invalid_argument);
}

TEST(Sphere, PositionsLieOnTheSphere) {
  MeshData mesh = Sphere().tessellate(37, 53);
  for (const Vertex& v : mesh.vertices) {
    EXPECT_NEAR(glm::length(v.position), 1.0f, 1e-6f);
  }
}

TEST(Sphere, NormalsAreUnitAndOutward) {
  MeshData mesh = Sphere().tessellate(24, 40);
  for (const Vertex& v : mesh.vertices) {
    ASSERT_FALSE(std::isnan(v.normal.x) || std::isnan(v.normal.y) || std::isnan(v.normal.z));
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
    // On a unit sphere the outward normal is the position itself.
    EXPECT_GT(glm::dot(v.normal, v.position), 0.999999f) << v.position.x << " " << v.position.y << " " << v.position.z;
  }
}

TEST(Sphere, PolesGetTheLimitNormal) {
  Sphere sphere;
  for (double u : {0.0, 0.3, 1.0}) {
    SurfacePoint north = sphere.point(u, 0.0), south = sphere.point(u, 1.0);
    EXPECT_NEAR(north.normal.z, 1.0, 1e-9);
    EXPECT_NEAR(south.normal.z, -1.0, 1e-9);
    EXPECT_NEAR(glm::length(north.normal), 1.0, 1e-12);
  }
}

TEST(Plane, IsTheUnitSquareFacingPlusZ) {
  MeshData mesh = Plane().tessellate(3, 4);
  for (const Vertex& v : mesh.vertices) {
    EXPECT_LE(std::abs(v.position.x), 1.0f);
    EXPECT_LE(std::abs(v.position.y), 1.0f);
    EXPECT_EQ(v.position.z, 0.0f);
    EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
  }
}

// Every triangle is counter-clockwise seen from the side its vertex normals point to.
void expectConsistentWinding(const ParamSurface& surface, int N, int M) {
  MeshData mesh = surface.tessellate(N, M);
  size_t checked = 0, wrong = 0;
  forEachTriangle(mesh, [&](const Vertex& a, const Vertex& b, const Vertex& c) {
    glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
    if (glm::length(face) < 1e-7f) return;  // degenerate triangles at a pole
    ++checked;
    if (glm::dot(face, a.normal + b.normal + c.normal) <= 0) ++wrong;
  });
  EXPECT_GT(checked, size_t(M * N));
  EXPECT_EQ(wrong, 0u);
}

TEST(Winding, SphereIsCounterClockwiseFromOutside) { expectConsistentWinding(Sphere(), 12, 20); }
TEST(Winding, PlaneIsCounterClockwiseFromItsFront) { expectConsistentWinding(Plane(), 3, 5); }

}  // namespace
}  // namespace motorka
