#include "reference/surface_refinement.hpp"

#include "scene/transform.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace motorka::reference {
namespace {

glm::dvec3 at(const ParamSurface& s, double u, double v) { return s.derivatives(u, v).position; }

bool same(const glm::dvec3& a, const glm::dvec3& b) {
  return glm::length(a - b) <= 1e-9 * (1.0 + std::max(glm::length(a), glm::length(b)));
}

constexpr int kEdgeSamples = 9;
constexpr double kEdgeSlack = 1e-12;  // parameters this far past an edge still count as on it

}  // namespace

bool SurfaceDomain::contains(double u, double v) const {
  const bool uIn = periodicU || ((u >= -kEdgeSlack || collapsedU0) && (u <= 1 + kEdgeSlack || collapsedU1));
  const bool vIn = periodicV || ((v >= -kEdgeSlack || collapsedV0) && (v <= 1 + kEdgeSlack || collapsedV1));
  return uIn && vIn;
}

glm::dvec2 SurfaceDomain::wrap(double u, double v) const {
  auto one = [](double x, bool periodic) { return periodic ? x - std::floor(x) : std::clamp(x, 0.0, 1.0); };
  return {one(u, periodicU), one(v, periodicV)};
}

SurfaceDomain analyzeDomain(const ParamSurface& surface) {
  SurfaceDomain d;
  d.periodicU = d.periodicV = d.collapsedU0 = d.collapsedU1 = d.collapsedV0 = d.collapsedV1 = true;
  const glm::dvec3 u0v0 = at(surface, 0, 0), u1v0 = at(surface, 1, 0), u0v1 = at(surface, 0, 1);
  for (int k = 0; k < kEdgeSamples; ++k) {
    const double s = (k + 0.37) / kEdgeSamples;  // off the symmetric points a surface might share by chance
    d.periodicU &= same(at(surface, 0, s), at(surface, 1, s));
    d.periodicV &= same(at(surface, s, 0), at(surface, s, 1));
    d.collapsedU0 &= same(at(surface, 0, s), u0v0);
    d.collapsedU1 &= same(at(surface, 1, s), u1v0);
    d.collapsedV0 &= same(at(surface, s, 0), u0v0);
    d.collapsedV1 &= same(at(surface, s, 1), u0v1);
  }
  return d;
}

std::optional<RefinedHit> refineHit(const ParamSurface& surface, const SurfaceDomain& domain, const glm::dmat4& P,
                                    const glm::dvec3& o, const glm::dvec3& d, double u0, double v0, double t0,
                                    double maxStep) {
  const glm::dmat3 L(P);
  const glm::dvec3 offset(P[3]);
  const double size = std::max({glm::length(L[0]), glm::length(L[1]), glm::length(L[2])});
  double u = u0, v = v0, t = t0;
  for (int step = 0; step < 24; ++step) {
    const SurfaceDerivatives e = surface.derivatives(u, v);
    const glm::dvec3 r = L * e.position + offset;
    const glm::dvec3 F = r - (o + t * d);
    if (glm::length(F) <= kRefineTolerance * (1.0 + glm::length(e.position)) * size) {
      if (t <= 0 || std::max(std::abs(u - u0), std::abs(v - v0)) > 4 * maxStep || !domain.contains(u, v)) return std::nullopt;
      // The normal with the limit normal where dr/du x dr/dv vanishes, through P's normal matrix.
      const glm::dvec3 n = normalMatrix(P) * surface.point(u, v).normal;
      const double length = glm::length(n);
      if (!(length > 0)) return std::nullopt;
      return RefinedHit{t, u, v, r, n / length, glm::dot(glm::cross(L * e.du, L * e.dv), d)};
    }
    const glm::dmat3 J(L * e.du, L * e.dv, -d);
    const double det = glm::determinant(J);
    glm::dvec3 delta;
    if (std::abs(det) > 1e-14 * glm::length(J[0]) * glm::length(J[1]) * glm::length(d) + 1e-300) {
      delta = glm::inverse(J) * -F;
    } else {
      // Where dr/du or dr/dv vanishes (a pole) J is singular: a damped least-squares step instead.
      const glm::dmat3 Jt = glm::transpose(J);
      glm::dmat3 A = Jt * J;
      const double damping = 1e-9 * (A[0][0] + A[1][1] + A[2][2]) + 1e-300;
      for (int k = 0; k < 3; ++k) A[k][k] += damping;
      delta = glm::inverse(A) * (Jt * -F);
    }
    const double largest = std::max(std::abs(delta.x), std::abs(delta.y));
    if (largest > maxStep) delta *= maxStep / largest;
    if (!std::isfinite(delta.x) || !std::isfinite(delta.y) || !std::isfinite(delta.z)) return std::nullopt;
    u += delta.x;
    v += delta.y;
    t += delta.z;
  }
  return std::nullopt;
}

}  // namespace motorka::reference
