#include "geometry/param_surface.hpp"

#include "geometry/geometry.hpp"

#include <algorithm>

#include <glm/geometric.hpp>
#include <stdexcept>
#include <string>

namespace motorka {
namespace {

using Derivatives = SurfaceDerivatives;

Derivatives differentiate(const ParamSurface& s, double u, double v) { return s.derivatives(u, v); }

// The cross product counts as vanished when it is tiny against the derivatives themselves.
bool degenerate(const Derivatives& d, const glm::dvec3& n) {
  double scale = glm::dot(d.du, d.du) + glm::dot(d.dv, d.dv);
  return glm::length(n) <= 1e-9 * scale;
}

}  // namespace

SurfaceDerivatives ParamSurface::derivatives(double u, double v) const {
  Xyz r = eval(Dnum2(u, {1.0, 0.0}), Dnum2(v, {0.0, 1.0}));
  return {{r.x.f, r.y.f, r.z.f}, {r.x.d.x, r.y.d.x, r.z.d.x}, {r.x.d.y, r.y.d.y, r.z.d.y}};
}

SurfacePoint ParamSurface::point(double u, double v) const {
  constexpr double kLimitStep = 1e-7;
  Derivatives d = differentiate(*this, u, v);
  glm::dvec3 n = glm::cross(d.du, d.dv);
  if (degenerate(d, n)) {
    // Step into the domain along whichever parameter's derivative has collapsed (both if needed).
    double u2 = u, v2 = v;
    if (glm::length(d.du) <= glm::length(d.dv)) {
      v2 += v < 0.5 ? kLimitStep : -kLimitStep;
    } else {
      u2 += u < 0.5 ? kLimitStep : -kLimitStep;
    }
    Derivatives near = differentiate(*this, u2, v2);
    n = glm::cross(near.du, near.dv);
    if (degenerate(near, n)) {
      near = differentiate(*this, u + (u < 0.5 ? kLimitStep : -kLimitStep), v2);
      n = glm::cross(near.du, near.dv);
    }
    if (degenerate(near, n)) {
      throw std::runtime_error("surface normal is undefined at (" + std::to_string(u) + ", " +
                               std::to_string(v) + ") and in its neighbourhood");
    }
  }
  return {d.position, glm::normalize(n) * orientation()};
}

MeshSize tessellatedSize(int N, int M) {
  uint64_t n = uint64_t(std::max(N, 0)), m = uint64_t(std::max(M, 0));
  return {(n + 1) * (m + 1), n * 2 * (m + 1) + (n > 0 ? n - 1 : 0), 2 * n * m};
}

MeshData ParamSurface::tessellate(int N, int M) const {
  if (N < 1 || M < 1) {
    throw std::invalid_argument("tessellation needs N, M >= 1 (got N=" + std::to_string(N) +
                                ", M=" + std::to_string(M) + ")");
  }
  if (tessellatedSize(N, M).vertices >= MeshData::kPrimitiveRestart) {
    throw std::invalid_argument("tessellation " + std::to_string(N) + "x" + std::to_string(M) +
                                " has more vertices than 32-bit indices can number");
  }
  MeshData mesh;
  const size_t columns = static_cast<size_t>(M) + 1;
  mesh.vertices.reserve((static_cast<size_t>(N) + 1) * columns);
  for (int i = 0; i <= N; ++i) {
    for (int j = 0; j <= M; ++j) {
      double u = double(j) / M, v = double(i) / N;
      SurfacePoint p = point(u, v);
      mesh.vertices.push_back({glm::vec3(p.position), glm::vec3(p.normal), glm::vec2(u, v)});
    }
  }
  // With n = cross(r_u, r_v), the strip order (v_{i+1}, v_i), (v_{i+1}, v_i), ... makes every
  // triangle counter-clockwise about n; the opposite orientation swaps the pair.
  const bool upperFirst = orientation() > 0;
  mesh.indices.reserve(static_cast<size_t>(N) * (2 * columns + 1));
  for (int i = 0; i < N; ++i) {
    if (i > 0) mesh.indices.push_back(MeshData::kPrimitiveRestart);
    for (size_t j = 0; j < columns; ++j) {
      auto lower = static_cast<uint32_t>(size_t(i) * columns + j);
      auto upper = static_cast<uint32_t>(lower + columns);
      mesh.indices.push_back(upperFirst ? upper : lower);
      mesh.indices.push_back(upperFirst ? lower : upper);
    }
  }
  return mesh;
}

}  // namespace motorka
