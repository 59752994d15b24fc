#pragma once
// Coarser triangulations of a tessellated surface's vertex grid, over the same vertices: every
// a-th row and b-th column of the grid (and its last), for drawing a shadow caster no finer than
// its shadow map can show. Each level comes with a bound on how far its triangles depart from the
// full grid's, per axis of the object's space, so the renderer can take the coarsest level whose
// departure is a small fraction of a texel. A direction in which the surface is straight (a
// cylinder along its axis, a disc along its radius) departs by nothing: its rows are all redundant
// in a depth map. No Vulkan here.
#include "geometry/mesh_data.hpp"

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace motorka {

// One tessellated surface inside a mesh: the grid of ParamSurface::tessellate(rows, columns), its
// vertex (i, j) numbered firstVertex + i * (columns + 1) + j.
struct GridPart {
  uint32_t firstVertex = 0;
  int rows = 1, columns = 1;
  bool upperFirst = true;  // the strips' order (ParamSurface::tessellate): it sets the winding
};

struct GridLevel {
  int rowStride = 1, columnStride = 1;
  size_t triangles = 0;
  // Per object axis, how far the full grid's vertices lie from the level's triangles (each from
  // the nearer triangle of the level's quad that holds it): 0 where the level only leaves out
  // vertices that lie on its triangles, however the surface is parametrized.
  glm::dvec3 deviation{0.0};
  double distance = 0.0;  // the largest of those distances itself (at most |deviation|)
};

// The largest grid (all parts' vertices together) that gets coarser levels: measuring them costs
// time in proportion to the vertices and the levels, once per mesh (tens of milliseconds at this
// size; a sphere of N = 128 has 16,641 vertices, one of N = 256 66,049 and is drawn whole).
inline constexpr size_t kMaxCoarseGridVertices = size_t(1) << 16;

// The levels with strides 1, 2, 4, ... (up to the parts' largest rows and columns; the full grid,
// strides 1 x 1, left out) that have fewer triangles than the full grid and depart from it by at
// most a sixteenth of its extent, the same strides in every part so that parts meeting at a rim
// keep sharing its points; of those, only the ones that no other has as few triangles as while
// departing as little (so a cylinder keeps one level that is straight along its axis). `positions` are the vertices
// in the tessellation's numbering. Empty for no parts or more than kMaxCoarseGridVertices.
std::vector<GridLevel> coarseGridLevels(const std::vector<glm::vec3>& positions, const std::vector<GridPart>& parts);

// The triangle list of the level with these strides, in the tessellation's numbering and wound as
// the full grid's strips are.
std::vector<uint32_t> coarseGridTriangles(const std::vector<GridPart>& parts, int rowStride, int columnStride);

}  // namespace motorka
