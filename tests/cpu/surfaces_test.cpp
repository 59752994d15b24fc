// Each surface's Dnum normal against its analytic normal; winding; caps; no NaN.
#include "geometry/geometry.hpp"
#include "geometry/surfaces.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

namespace motorka {
namespace {

using std::numbers::pi;

struct Case {
  const char* name;
  std::shared_ptr<ParamSurface> surface;
  std::function<glm::dvec3(double u, double v)> normal;  // analytic, unit
  std::vector<std::pair<double, double>> special;        // poles, apex, seams
};

std::vector<Case> cases() {
  Flag::Shape shape;
  const double phase = 0.7;
  return {
      {"sphere", std::make_shared<Sphere>(),
       [](double u, double v) {
         return glm::dvec3(std::cos(2 * pi * u) * std::sin(pi * v), std::sin(2 * pi * u) * std::sin(pi * v),
                           std::cos(pi * v));
       },
       {{0, 0}, {0.3, 0}, {0.5, 1}, {1, 1}, {0, 0.5}, {1, 0.5}}},
      {"plane", std::make_shared<Plane>(), [](double, double) { return glm::dvec3(0, 0, 1); }, {{0, 0}, {1, 1}}},
      {"disc", std::make_shared<Disc>(), [](double, double) { return glm::dvec3(0, 0, 1); }, {{0, 0}, {0.4, 0}, {1, 1}}},
      {"cylinder", std::make_shared<Cylinder>(),
       [](double u, double) { return glm::dvec3(std::cos(2 * pi * u), 0, std::sin(2 * pi * u)); },
       {{0, 0}, {1, 1}}},
      {"paraboloid", std::make_shared<Paraboloid>(2.0),
       [](double u, double v) {
         double r = 2 * v;  // outward: away from the focus, (2r cos U, -1, 2r sin U) normalized
         return glm::normalize(glm::dvec3(2 * r * std::cos(2 * pi * u), -1, 2 * r * std::sin(2 * pi * u)));
       },
       {{0, 0}, {0.6, 0}, {0.25, 1}}},
      {"torus", std::make_shared<Torus>(),
       [](double u, double v) {
         double U = 2 * pi * u, V = 2 * pi * v;
         return glm::dvec3(std::cos(V) * std::cos(U), std::cos(V) * std::sin(U), std::sin(V));
       },
       {{0, 0}, {1, 1}, {0.5, 0.5}}},
      {"flag", std::make_shared<Flag>(shape, phase),
       [shape, phase](double u, double) {
         return glm::normalize(glm::dvec3(-shape.K * shape.D * std::cos(u * shape.K + phase), 0, shape.W));
       },
       {{0, 0}, {1, 1}}},
  };
}

TEST(Surfaces, DnumNormalsMatchAnalyticNormals) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const Case& c : cases()) {
    std::vector<std::pair<double, double>> points = c.special;
    for (int i = 0; i < 200; ++i) points.push_back({unit(rng), unit(rng)});
    for (auto [u, v] : points) {
      SurfacePoint p = c.surface->point(u, v);
      glm::dvec3 expected = c.normal(u, v);
      ASSERT_FALSE(std::isnan(p.normal.x) || std::isnan(p.normal.y) || std::isnan(p.normal.z)) << c.name;
      EXPECT_NEAR(glm::length(p.normal - expected), 0.0, 1e-5) << c.name << " at (" << u << ", " << v << ")";
    }
  }
}

TEST(Surfaces, ParaboloidFocusAndOpening) {
  Paraboloid course(2.0);
  // Every point of y = r^2 is as far from the focus (0, 1/4, 0) as from the directrix y = -1/4.
  for (double v : {0.0, 0.3, 1.0}) {
    glm::dvec3 p = course.point(0.2, v).position;
    EXPECT_NEAR(glm::length(p - glm::dvec3(0, Paraboloid::focusHeight(), 0)), p.y + 0.25, 1e-12);
  }
  // The rim (2, 4) seen from the focus: 2 across, 3.75 up.
  EXPECT_NEAR(course.openingCosine(), 3.75 / std::sqrt(3.75 * 3.75 + 4.0), 1e-12);
}

// Every triangle counter-clockwise seen from the side its vertex normals point to.
size_t wronglyWound(const MeshData& mesh) {
  size_t wrong = 0, start = 0;
  for (size_t i = 0; i <= mesh.indices.size(); ++i) {
    if (i < mesh.indices.size() && mesh.indices[i] != MeshData::kPrimitiveRestart) continue;
    for (size_t k = start; k + 2 < i; ++k) {
      uint32_t a = mesh.indices[k], b = mesh.indices[k + 1], c = mesh.indices[k + 2];
      if ((k - start) % 2 == 1) std::swap(a, b);
      const Vertex &A = mesh.vertices[a], &B = mesh.vertices[b], &C = mesh.vertices[c];
      glm::vec3 face = glm::cross(B.position - A.position, C.position - A.position);
      if (glm::length(face) < 1e-7f) continue;
      wrong += glm::dot(face, A.normal + B.normal + C.normal) <= 0;
    }
    start = i + 1;
  }
  return wrong;
}

TEST(Surfaces, EverySurfaceIsWoundCounterClockwiseAboutItsNormal) {
  for (const Case& c : cases()) EXPECT_EQ(wronglyWound(c.surface->tessellate(9, 14)), 0u) << c.name;
}

TEST(ClosedCylinder, HasOutwardCapsAndConsistentWinding) {
  auto cylinder = makeClosedCylinder(16, 3);
  EXPECT_TRUE(cylinder->closed());
  MeshData mesh = cylinder->mesh();
  EXPECT_EQ(wronglyWound(mesh), 0u);
  size_t top = 0, bottom = 0;
  for (const Vertex& v : mesh.vertices) {
    ASSERT_FALSE(std::isnan(v.normal.x));
    EXPECT_LE(glm::length(glm::vec2(v.position.x, v.position.z)), 1.0f + 1e-6f);
    if (v.normal.y > 0.999f) {
      ++top;
      EXPECT_NEAR(v.position.y, 1.0f, 1e-6f);
    }
    if (v.normal.y < -0.999f) {
      ++bottom;
      EXPECT_NEAR(v.position.y, -1.0f, 1e-6f);
    }
    // Side normals point away from the axis, cap normals along it: never inward.
    glm::vec3 outward = v.position;
    EXPECT_GE(glm::dot(v.normal, outward), -1e-6f);
  }
  EXPECT_EQ(top, 17u * 3u);  // 16 segments + seam, 16 / 8 = 2 rings + centre
  EXPECT_EQ(bottom, 17u * 3u);
}

}  // namespace
}  // namespace motorka

namespace motorka {
namespace {

// Culling before tessellating relies on it: every vertex of every tessellation lies in the
// surface's box, and the box is tight (each face of it is touched, to within the finest grid).
TEST(SurfaceBounds, HoldEveryTessellationAndAreTight) {
  for (const Case& c : cases()) {
    const Box box = c.surface->bounds();
    for (int n : {1, 3, 7, 64}) {
      const MeshData mesh = c.surface->tessellate(n, n);
      Box seen = Box::none();
      for (const Vertex& v : mesh.vertices) {
        const glm::dvec3 p(v.position);
        seen.add(p);
        for (int k = 0; k < 3; ++k) {
          EXPECT_GE(p[k], box.lo[k] - 1e-6) << c.name << " n = " << n;
          EXPECT_LE(p[k], box.hi[k] + 1e-6) << c.name << " n = " << n;
        }
      }
      if (n == 64) {
        for (int k = 0; k < 3; ++k) {
          EXPECT_NEAR(seen.lo[k], box.lo[k], 2e-3) << c.name;
          EXPECT_NEAR(seen.hi[k], box.hi[k], 2e-3) << c.name;
        }
      }
    }
  }
}

TEST(Box, MovedHoldsItsMovedCorners) {
  const Box box{{-1.0, 0.5, -2.0}, {3.0, 1.5, 0.25}};
  const glm::dmat4 M = glm::translate(glm::dmat4(1.0), glm::dvec3(4, -2, 1)) *
                       glm::rotate(glm::dmat4(1.0), 0.7, glm::normalize(glm::dvec3(1, 2, 3))) *
                       glm::scale(glm::dmat4(1.0), glm::dvec3(2, -0.5, 1));
  Box corners = Box::none();
  for (int i = 0; i < 8; ++i) {
    corners.add(glm::dvec3(M * glm::dvec4(i & 1 ? box.hi.x : box.lo.x, i & 2 ? box.hi.y : box.lo.y, i & 4 ? box.hi.z : box.lo.z, 1.0)));
  }
  const Box moved = box.moved(M);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(moved.lo[k], corners.lo[k], 1e-12);
    EXPECT_NEAR(moved.hi[k], corners.hi[k], 1e-12);
  }
  EXPECT_TRUE(Box::none().moved(M).empty());
}

}  // namespace
}  // namespace motorka
