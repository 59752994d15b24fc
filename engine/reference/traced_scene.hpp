#pragma once
// A frame's draw list as Embree geometry, for exact ray queries (see reference_renderer.hpp):
//   - triangle meshes (OBJ, glTF) are their own exact geometry; a hit is recomputed in double
//     precision on its triangle, and its normal and texture coordinate interpolated
//     barycentrically from the file's vertices;
//   - every parametric surface (the flag at the frame's wave phase included) is tessellated finely
//     enough that its chords stay within kChordPixels of the surface on screen, and each hit on
//     that tessellation is refined onto the surface itself (surface_refinement.hpp). A hit whose
//     refinement fails (the ray passes a chord but misses the surface) is skipped and the query
//     goes on behind it, so only rays that cross the surface within kChordPixels of a silhouette
//     can be lost.
// Embree works in single precision, so its vertices are stored relative to the eye: a scene far
// from the origin is traced as precisely as one at it. The refinement is in double precision.
#include "reference/ray.hpp"
#include "scene/object.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace motorka::reference {

inline constexpr double kChordPixels = 0.005;

class TracedScene {
 public:
  // `camera`, `height`: the view the chord bound is measured in.
  TracedScene(const std::vector<DrawItem>& draws, const Camera& camera, uint32_t height);
  ~TracedScene();
  TracedScene(const TracedScene&) = delete;
  TracedScene& operator=(const TracedScene&) = delete;

  enum class Filter { Opaque, Transparent, Casters };

  // The nearest exact hit of origin + t * direction with t in (0, tMax) on the items `filter`
  // admits (opaque ones, transparent ones, shadow casters). Hits closer than 1e-7 of their part's
  // size to the origin are its own surface (a shadow ray leaving it) and are passed over. Closed
  // solids are culled as the GPU culls them: an opaque ray sees only the faces turned toward it,
  // a caster ray is blocked only by faces turned toward where it goes (the light).
  std::optional<Hit> nearest(const Ray& ray, double tMax, Filter filter) const;
  // Every hit on transparent items with t in (0, tMax), nearest first.
  std::vector<Hit> transparentHits(const Ray& ray, double tMax) const;

  size_t triangles() const;
  bool anyTransparent() const;  // any item that Filter::Transparent admits
  bool anyCaster() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// How many cells (along u, along v) a tessellation of the surface placed by `P` (into eye-relative
// world space) needs so that its chords depart from the surface by at most `pixels` on a screen of
// `pixelsPerUnit` pixels per unit of distance at distance 1. Measured on a 32 x 32 sample grid
// (chord error falls as the square of the cell count); at least 1, at most 1024.
struct CellCount {
  int u = 1, v = 1;
};
CellCount cellsFor(const ParamSurface& surface, const glm::dmat4& P, double pixelsPerUnit, double pixels);

}  // namespace motorka::reference
