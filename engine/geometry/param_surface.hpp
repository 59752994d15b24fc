#pragma once
// A parametric surface r(u, v), u, v in [0, 1], written once on dual numbers (docs/course.md, "The surfaces"):
// the value gives the position, the two derivatives give the normal by their cross product.
#include "geometry/box.hpp"
#include "geometry/dnum.hpp"
#include "geometry/mesh_data.hpp"

#include <glm/vec3.hpp>

namespace motorka {

struct SurfacePoint {
  glm::dvec3 position;
  glm::dvec3 normal;  // unit length, outward for closed surfaces
};

// r(u, v) and its partial derivatives, from one evaluation on dual numbers.
struct SurfaceDerivatives {
  glm::dvec3 position, du, dv;
};

// The vertex and index counts of tessellate(N, M): (N+1)(M+1) vertices, N strips of 2(M+1)
// indices and N-1 restarts.
struct MeshSize;
MeshSize tessellatedSize(int N, int M);

class ParamSurface {
 public:
  struct Xyz {
    Dnum2 x, y, z;
  };

  virtual ~ParamSurface() = default;

  // The surface's equation; u and v arrive seeded as (u, (1,0)) and (v, (0,1)).
  virtual Xyz eval(Dnum2 u, Dnum2 v) const = 0;

  // +1 when cross(dr/du, dr/dv) points outward (the front side of an open surface), -1 when the
  // parametrization makes it point inward (the course's sphere); normals and winding follow it.
  virtual double orientation() const { return 1.0; }

  // A box that holds the whole surface (u, v in [0, 1]), so every tessellation of it: a mesh's
  // vertices lie on the surface and its triangles in their hull. For culling before tessellating.
  virtual Box bounds() const = 0;

  // Position and unit normal at (u, v). Where the cross product vanishes (a sphere's pole, a
  // paraboloid's apex) the normal is the limit normal: the normal at the interior point 1e-7
  // away in the parameter that degenerates, which differs from the limit by O(1e-7). Never NaN.
  SurfacePoint point(double u, double v) const;
  SurfaceDerivatives derivatives(double u, double v) const;

  // The seed's Create(N, M): N strips of (M+1)*2 vertices, strip i running along u = j/M between
  // v = i/N and v = (i+1)/N. Vertices are shared between neighbouring strips (a (N+1)*(M+1) grid)
  // and the strips are joined by primitive restart. Triangles are wound counter-clockwise seen from
  // the side the normal points to. Throws std::invalid_argument unless N, M >= 1 and the vertices
  // can be numbered by 32-bit indices (the last value is the restart marker).
  MeshData tessellate(int N, int M) const;
};

}  // namespace motorka
