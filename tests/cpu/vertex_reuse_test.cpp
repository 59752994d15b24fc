// The vertex-reuse order keeps every triangle with its winding, and shades fewer vertices per
// triangle than the seed's strips do.
#include "geometry/geometry.hpp"
#include "geometry/polygon_mesh.hpp"
#include "geometry/surfaces.hpp"
#include "geometry/vertex_reuse.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <tuple>

namespace motorka {
namespace {

using Triangle = std::array<std::tuple<float, float, float>, 3>;

// Every triangle as its three positions, rotated so that the smallest comes first: the same
// triangle with the same winding compares equal whatever its vertex numbering and rotation.
std::vector<Triangle> triangles(const MeshData& mesh) {
  std::vector<uint32_t> list;
  if (mesh.topology == Topology::Triangles) {
    list = mesh.indices;
  } else {
    // Vulkan's strip rule: triangle i of a strip is (i, i + 1 + i % 2, i + 2 - i % 2).
    size_t start = 0;
    for (size_t k = 0; k <= mesh.indices.size(); ++k) {
      if (k < mesh.indices.size() && mesh.indices[k] != MeshData::kPrimitiveRestart) continue;
      for (size_t i = start; i + 2 < k; ++i) {
        size_t t = i - start;
        list.insert(list.end(), {mesh.indices[i], mesh.indices[i + 1 + t % 2], mesh.indices[i + 2 - t % 2]});
      }
      start = k + 1;
    }
  }
  std::vector<Triangle> out;
  for (size_t i = 0; i < list.size(); i += 3) {
    Triangle t;
    for (int k = 0; k < 3; ++k) {
      const glm::vec3& p = mesh.vertices[list[i + size_t(k)]].position;
      t[size_t(k)] = {p.x, p.y, p.z};
    }
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    out.push_back(t);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(VertexReuse, KeepsEveryTriangleAndItsWinding) {
  for (auto [surface, n, m] : {std::tuple{std::shared_ptr<ParamSurface>(std::make_shared<Torus>(1.0, 0.3)), 24, 17},
                               std::tuple{std::shared_ptr<ParamSurface>(std::make_shared<Sphere>()), 9, 31},
                               std::tuple{std::shared_ptr<ParamSurface>(std::make_shared<Plane>()), 1, 1}}) {
    MeshData strips = SurfaceGeometry(surface, n, m, true).mesh();
    MeshData list = orderForVertexReuse(strips);
    EXPECT_EQ(list.topology, Topology::Triangles);
    EXPECT_EQ(list.triangleCount(), strips.triangleCount());
    EXPECT_EQ(list.vertices.size(), strips.vertices.size());  // every grid vertex is used
    EXPECT_EQ(triangles(list), triangles(strips)) << n << "x" << m;
  }
}

TEST(VertexReuse, ShadesFewerVerticesPerTriangleThanStrips) {
  MeshData strips = SurfaceGeometry(std::make_shared<Sphere>(), 128, 128, true).mesh();
  MeshData list = orderForVertexReuse(strips);
  // A 16-entry FIFO (a small hardware cache): the strips reuse a vertex only along a strip (about
  // one miss per triangle); the reordered list comes within reach of the 0.5 of an ideal grid.
  double before = averageCacheMissRatio(strips, 16), after = averageCacheMissRatio(list, 16);
  std::printf("ACMR, 16-entry FIFO: strips %.3f, reordered %.3f\n", before, after);
  EXPECT_GT(before, 0.95);
  EXPECT_LT(after, 0.75);
}

TEST(VertexReuse, NumbersVerticesInFirstUse) {
  MeshData list = orderForVertexReuse(SurfaceGeometry(std::make_shared<Sphere>(), 16, 16, true).mesh());
  uint32_t next = 0;
  for (uint32_t index : list.indices) {
    ASSERT_LE(index, next);
    if (index == next) ++next;
  }
  EXPECT_EQ(next, list.vertices.size());
}

TEST(VertexReuse, KeepsALoadedTriangleListAndRefusesBadIndices) {
  MeshData mesh;
  mesh.topology = Topology::Triangles;
  mesh.vertices = {{{0, 0, 0}, {0, 0, 1}, {0, 0}}, {{1, 0, 0}, {0, 0, 1}, {1, 0}}, {{0, 1, 0}, {0, 0, 1}, {0, 1}},
                   {{5, 5, 5}, {0, 0, 1}, {0, 0}}};  // the last is used by no triangle
  mesh.indices = {0, 1, 2};
  MeshData out = orderForVertexReuse(mesh);
  EXPECT_EQ(out.vertices.size(), 3u);
  EXPECT_EQ(triangles(out), triangles(mesh));
  mesh.indices = {0, 1, 4};
  EXPECT_THROW(orderForVertexReuse(mesh), std::invalid_argument);
  mesh.indices = {0, 1};
  EXPECT_THROW(orderForVertexReuse(mesh), std::invalid_argument);
}

}  // namespace
}  // namespace motorka
