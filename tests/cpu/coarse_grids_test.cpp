// Coarser caster levels of a tessellated grid: the finest is the grid itself, wound the same; a
// closed cylinder's straight level is the same closed solid with a fifth of the triangles; every
// level's deviation bounds how far the grid's vertices lie from its triangles.
#include "geometry/coarse_grids.hpp"
#include "geometry/geometry.hpp"
#include "geometry/surfaces.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>
#include <map>
#include <memory>

namespace motorka {
namespace {

using Indexed = std::array<uint32_t, 3>;

// Rotated so that the smallest index comes first: equal for the same triangle wound the same way.
Indexed canonical(uint32_t a, uint32_t b, uint32_t c) {
  if (b < a && b < c) return {b, c, a};
  if (c < a && c < b) return {c, a, b};
  return {a, b, c};
}

std::vector<Indexed> sorted(const std::vector<uint32_t>& list) {
  std::vector<Indexed> out;
  for (size_t i = 0; i + 2 < list.size(); i += 3) out.push_back(canonical(list[i], list[i + 1], list[i + 2]));
  std::sort(out.begin(), out.end());
  return out;
}

// The strips' triangles by Vulkan's rule: triangle i of a strip is (i, i + 1 + i % 2, i + 2 - i % 2).
std::vector<uint32_t> stripTriangles(const MeshData& mesh) {
  std::vector<uint32_t> list;
  size_t start = 0;
  for (size_t k = 0; k <= mesh.indices.size(); ++k) {
    if (k < mesh.indices.size() && mesh.indices[k] != MeshData::kPrimitiveRestart) continue;
    for (size_t i = start; i + 2 < k; ++i) {
      const size_t t = i - start;
      list.insert(list.end(), {mesh.indices[i], mesh.indices[i + 1 + t % 2], mesh.indices[i + 2 - t % 2]});
    }
    start = k + 1;
  }
  return list;
}

std::vector<glm::vec3> positions(const MeshData& mesh) {
  std::vector<glm::vec3> p;
  for (const Vertex& v : mesh.vertices) p.push_back(v.position);
  return p;
}

const GridLevel* find(const std::vector<GridLevel>& levels, int rowStride, int columnStride) {
  for (const GridLevel& l : levels) {
    if (l.rowStride == rowStride && l.columnStride == columnStride) return &l;
  }
  return nullptr;
}

double distanceToSegment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

// The exact distance, found differently from the engine's: the plane's distance where p projects
// inside the triangle, else the nearest of its three edges.
double distanceToTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 n = glm::cross(b - a, c - a);
  double best = std::min({distanceToSegment(p, a, b), distanceToSegment(p, b, c), distanceToSegment(p, c, a)});
  if (glm::length(n) > 0) {
    const glm::dvec3 u = glm::normalize(n);
    const glm::dvec3 q = p - glm::dot(p - a, u) * u;
    auto inside = [&](const glm::dvec3& x, const glm::dvec3& y) { return glm::dot(glm::cross(y - x, q - x), n) >= 0; };
    if (inside(a, b) && inside(b, c) && inside(c, a)) best = std::min(best, std::abs(glm::dot(p - a, u)));
  }
  return best;
}

TEST(CoarseGrids, StridesOfOneAreTheGridsOwnTrianglesWoundTheSame) {
  const std::vector<std::shared_ptr<Geometry>> geometries = {
      std::make_shared<SurfaceGeometry>(std::make_shared<Sphere>(), 12, 20, true),      // orientation -1
      std::make_shared<SurfaceGeometry>(std::make_shared<Plane>(), 5, 7, false),        // orientation +1
      std::make_shared<SurfaceGeometry>(std::make_shared<Torus>(1.0, 0.3), 9, 16, true),
      makeClosedCylinder(16, 6),
  };
  for (const auto& g : geometries) {
    const MeshData mesh = g->mesh();
    EXPECT_EQ(sorted(coarseGridTriangles(g->grid(), 1, 1)), sorted(stripTriangles(mesh)));
  }
}

TEST(CoarseGrids, AClosedCylindersStraightLevelIsTheSameSolidWithAFifthOfTheTriangles) {
  auto cylinder = makeClosedCylinder(32, 8);  // LuxoGrandpa's: 32 around, 8 along, caps of 4 rings
  const MeshData mesh = cylinder->mesh();
  const std::vector<GridLevel> levels = coarseGridLevels(positions(mesh), cylinder->grid());
  const GridLevel* straight = find(levels, 8, 1);
  ASSERT_NE(straight, nullptr);
  EXPECT_LT(glm::length(straight->deviation), 1e-6);
  EXPECT_LT(straight->distance, 1e-6);
  EXPECT_EQ(straight->triangles, 2u * 32 + 2 * (2 * 32));  // one strip up the side, one ring per cap
  const std::vector<uint32_t> list = coarseGridTriangles(cylinder->grid(), 8, 1);
  EXPECT_EQ(list.size(), 3 * straight->triangles);

  // Closed: every directed edge is met once the other way. The parts have vertices of their own
  // (the caps' rims and the seam repeat points), so edges are keyed by position, to 1e-5.
  using Point = std::array<long, 3>;
  auto point = [&](uint32_t v) {
    const glm::vec3 p = mesh.vertices[v].position;
    return Point{std::lround(p.x * 1e5), std::lround(p.y * 1e5), std::lround(p.z * 1e5)};
  };
  std::map<std::pair<Point, Point>, int> edges;
  for (size_t i = 0; i < list.size(); i += 3) {
    const Point p0 = point(list[i]), p1 = point(list[i + 1]), p2 = point(list[i + 2]);
    if (p0 == p1 || p1 == p2 || p2 == p0) continue;  // at a cap's centre, whose grid row is one point
    ++edges[{p0, p1}], ++edges[{p1, p2}], ++edges[{p2, p0}];
  }
  EXPECT_GT(edges.size(), 3u * 32);
  for (const auto& [edge, count] : edges) {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(edges.count({edge.second, edge.first}), 1u);
  }
  // The same volume as the full mesh (the divergence theorem over the outward-wound triangles).
  auto volume = [&](const std::vector<uint32_t>& l) {
    double v = 0;
    for (size_t i = 0; i < l.size(); i += 3) {
      v += glm::dot(glm::dvec3(mesh.vertices[l[i]].position),
                    glm::cross(glm::dvec3(mesh.vertices[l[i + 1]].position), glm::dvec3(mesh.vertices[l[i + 2]].position))) / 6;
    }
    return v;
  };
  const double full = volume(stripTriangles(mesh));
  EXPECT_GT(full, 6.0);  // a 32-gon prism of radius 1 and height 2: 2 * 16 sin(2 pi / 32) = 6.24
  EXPECT_NEAR(volume(list), full, 1e-5 * full);
  // Coarser around the axis the rim is no longer the same: that level departs by a chord's sagitta
  // (over two of the 32 sides), radially, so along x and z; nothing along the axis.
  const GridLevel* fewerSides = find(levels, 8, 2);
  ASSERT_NE(fewerSides, nullptr);
  EXPECT_NEAR(std::max(fewerSides->deviation.x, fewerSides->deviation.z), 1 - std::cos(3.14159265 / 16), 1e-3);
  EXPECT_LT(fewerSides->deviation.y, 1e-6);
  EXPECT_NEAR(fewerSides->distance, 1 - std::cos(3.14159265 / 16), 1e-3);
}

TEST(CoarseGrids, EachLevelsDeviationBoundsItsDistanceFromTheGridsVertices) {
  const std::vector<std::shared_ptr<Geometry>> geometries = {
      std::make_shared<SurfaceGeometry>(std::make_shared<Sphere>(), 16, 16, true),
      std::make_shared<SurfaceGeometry>(std::make_shared<Paraboloid>(1.5), 16, 16, false),
      std::make_shared<SurfaceGeometry>(std::make_shared<Torus>(1.0, 0.4), 8, 16, true),
  };
  for (const auto& g : geometries) {
    const MeshData mesh = g->mesh();
    const std::vector<GridLevel> levels = coarseGridLevels(positions(mesh), g->grid());
    ASSERT_FALSE(levels.empty());
    glm::dvec3 lo(1e30), hi(-1e30);
    for (const Vertex& v : mesh.vertices) lo = glm::min(lo, glm::dvec3(v.position)), hi = glm::max(hi, glm::dvec3(v.position));
    for (const GridLevel& a : levels) {
      for (const GridLevel& b : levels) {
        if (&a == &b) continue;
        EXPECT_FALSE(a.triangles <= b.triangles && a.distance <= b.distance &&
                     glm::all(glm::lessThanEqual(a.deviation, b.deviation)))
            << a.rowStride << "x" << a.columnStride << " beats " << b.rowStride << "x" << b.columnStride;
      }
    }
    for (const GridLevel& level : levels) {
      // Curved both ways: no level leaves out only vertices that lie on its triangles.
      EXPECT_GT(level.distance, 1e-4) << level.rowStride << "x" << level.columnStride;
      EXPECT_LE(level.distance, glm::length(level.deviation) + 1e-12);
      EXPECT_LE(level.distance, glm::length(hi - lo) / 16);
      EXPECT_LT(level.triangles, mesh.indices.size());
      const std::vector<uint32_t> list = coarseGridTriangles(g->grid(), level.rowStride, level.columnStride);
      EXPECT_EQ(list.size(), 3 * level.triangles);
      for (size_t v = 0; v < mesh.vertices.size(); v += 7) {
        const glm::dvec3 p(mesh.vertices[v].position);
        double nearest = 1e30;
        for (size_t i = 0; i < list.size(); i += 3) {
          nearest = std::min(nearest, distanceToTriangle(p, glm::dvec3(mesh.vertices[list[i]].position),
                                                         glm::dvec3(mesh.vertices[list[i + 1]].position),
                                                         glm::dvec3(mesh.vertices[list[i + 2]].position)));
        }
        EXPECT_LE(nearest, level.distance + 1e-6) << level.rowStride << "x" << level.columnStride << " vertex " << v;
      }
    }
  }
}

TEST(CoarseGrids, AFlatGridCoarsensToTwoTriangles) {
  SurfaceGeometry plane(std::make_shared<Plane>(), 32, 32, false);
  const MeshData mesh = plane.mesh();
  const std::vector<GridLevel> levels = coarseGridLevels(positions(mesh), plane.grid());
  const GridLevel* whole = find(levels, 32, 32);
  ASSERT_NE(whole, nullptr);
  EXPECT_EQ(whole->triangles, 2u);
  EXPECT_LT(glm::length(whole->deviation), 1e-6);
  EXPECT_EQ(levels.size(), 1u);  // it departs by nothing with the fewest triangles: it beats every other
}

TEST(CoarseGrids, NoLevelsForTooLargeAGridOrOneThatDoesNotFitItsVertices) {
  const int n = 400;  // 401 x 401 vertices: more than kMaxCoarseGridVertices
  ASSERT_GT(size_t(n + 1) * size_t(n + 1), kMaxCoarseGridVertices);
  std::vector<glm::vec3> grid(size_t(n + 1) * size_t(n + 1), glm::vec3(0.0f));
  for (size_t i = 0; i < grid.size(); ++i) grid[i] = glm::vec3(float(i % (n + 1)), float(i / (n + 1)), 0.0f);
  EXPECT_TRUE(coarseGridLevels(grid, {{0, n, n, true}}).empty());
  EXPECT_TRUE(coarseGridLevels(std::vector<glm::vec3>(10), {{0, 4, 4, true}}).empty());  // 25 vertices named
  EXPECT_TRUE(coarseGridLevels({}, {}).empty());
  std::vector<glm::vec3> small;
  for (int i = 0; i < 25; ++i) small.push_back(glm::vec3(float(i % 5), float(i / 5), 0.0f));
  const std::vector<GridLevel> flat = coarseGridLevels(small, {{0, 4, 4, true}});
  ASSERT_EQ(flat.size(), 1u);
  EXPECT_EQ(flat[0].triangles, 2u);
}

}  // namespace
}  // namespace motorka
