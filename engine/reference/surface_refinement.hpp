#pragma once
// Exact ray hits on any parametric surface, with no per-surface code: a hit found on a fine
// tessellation is refined onto the surface r(u, v) itself by Newton's method on
//   F(u, v, t) = r(u, v) - (o + t d) = 0,   J = [dr/du, dr/dv, -d],
// the derivatives coming from eval() on dual numbers, r placed by an affine map P (the surface's
// frame to the ray's: no inverse is needed, so a flattened object refines too). Converged means
// |F| <= kRefineTolerance * (1 + |r|) * |P| (|P| the largest column length of its 3x3 part): the
// point returned is P r(u, v) itself, exactly on the surface, and lies that close to the ray, a
// distance of 1e-10 of the surface's own size.
#include "geometry/param_surface.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>

namespace motorka::reference {

inline constexpr double kRefineTolerance = 1e-10;

// What each edge of the unit parameter square is, found by sampling the surface: periodic (u = 0
// and u = 1 give the same points: a seam, so parameters beyond it are the same surface), collapsed
// to a point (a pole or apex: parameters past it fold back onto the surface), or a true boundary
// (the surface ends there, so a hit beyond it is a miss).
struct SurfaceDomain {
  bool periodicU = false, periodicV = false;
  bool collapsedU0 = false, collapsedU1 = false;  // the edge u = 0 (u = 1) is one point
  bool collapsedV0 = false, collapsedV1 = false;

  // Does (u, v) name a point of the surface (within the seams and poles)?
  bool contains(double u, double v) const;
  // (u, v) brought into [0, 1]^2: seams wrapped, folds clamped, for texturing.
  glm::dvec2 wrap(double u, double v) const;
};

SurfaceDomain analyzeDomain(const ParamSurface& surface);

struct RefinedHit {
  double t;
  double u, v;
  glm::dvec3 position;  // P r(u, v), in the ray's frame
  glm::dvec3 normal;    // unit, in the ray's frame, the side orientation() calls front (limit normal at a pole)
  // (P dr/du x P dr/dv) . d: negative where the ray crosses r from the side the parametrization's
  // cross product points to. Near a silhouette the ray's two roots are close; the one nearer the
  // eye crosses the surface as the tessellation's triangle does.
  double crossing;
};

// Newton from (u0, v0, t0) for the ray o + t d (the ray's frame) against P r(u, v). Steps are limited to
// `maxStep` in u and v (a few tessellation cells, so that it cannot jump to another sheet); fails
// (nullopt) when it does not converge in 24 steps, ends farther than 4 * maxStep from the start,
// leaves the surface's domain, or ends at t <= 0.
std::optional<RefinedHit> refineHit(const ParamSurface& surface, const SurfaceDomain& domain, const glm::dmat4& P,
                                    const glm::dvec3& o, const glm::dvec3& d, double u0, double v0, double t0, double maxStep);

}  // namespace motorka::reference
