#pragma once
// What an object draws: something that produces a mesh. No Vulkan here; the renderer uploads it.
#include "geometry/coarse_grids.hpp"
#include "geometry/mesh_data.hpp"
#include "geometry/param_surface.hpp"

#include <glm/mat4x4.hpp>
#include <memory>
#include <vector>

namespace motorka {

// How big a mesh will be, known before it is built (so a renderer can refuse one that does not fit).
struct MeshSize {
  uint64_t vertices = 0, indices = 0;
  uint64_t triangles = 0;  // what one draw of it rasterizes
  // Host bytes of the mesh once built (vertices and 32-bit indices).
  uint64_t bytes() const { return vertices * sizeof(Vertex) + indices * sizeof(uint32_t); }
};

class Geometry {
 public:
  virtual ~Geometry() = default;
  virtual MeshData mesh() const = 0;
  virtual MeshSize size() const = 0;
  // A closed solid shows only its outside, so back faces can be culled; an open surface is seen
  // from both sides and is shaded two-sided.
  virtual bool closed() const = 0;
  // The tessellated grids that mesh() is made of (geometry/coarse_grids.hpp); none for a mesh
  // that is not a grid (a loaded one).
  virtual std::vector<GridPart> grid() const { return {}; }
  // A box (object space) that holds every vertex of mesh(), known without building it.
  virtual Box bounds() const = 0;
};

// A parametric surface tessellated into N strips of M quads (the seed's Create(N, M)).
class SurfaceGeometry final : public Geometry {
 public:
  SurfaceGeometry(std::shared_ptr<const ParamSurface> surface, int N, int M, bool closed)
      : surface_(std::move(surface)), n_(N), m_(M), closed_(closed) {}

  MeshData mesh() const override { return surface_->tessellate(n_, m_); }
  MeshSize size() const override { return tessellatedSize(n_, m_); }
  bool closed() const override { return closed_; }
  std::vector<GridPart> grid() const override { return {{0, n_, m_, surface_->orientation() > 0}}; }
  Box bounds() const override { return surface_->bounds(); }
  const ParamSurface& surface() const { return *surface_; }
  std::shared_ptr<const ParamSurface> surfacePtr() const { return surface_; }
  int n() const { return n_; }
  int m() const { return m_; }

 private:
  std::shared_ptr<const ParamSurface> surface_;
  int n_, m_;
  bool closed_;
};

// Several surfaces placed in one frame and merged into one mesh (one draw), e.g. a closed
// cylinder: its side and two cap discs.
class CompositeGeometry final : public Geometry {
 public:
  struct Part {
    std::shared_ptr<const ParamSurface> surface;
    glm::mat4 placement;  // must keep orientation (positive determinant)
    int N, M;
  };
  CompositeGeometry(std::vector<Part> parts, bool closed) : parts_(std::move(parts)), closed_(closed) {}

  MeshData mesh() const override;
  MeshSize size() const override;
  bool closed() const override { return closed_; }
  std::vector<GridPart> grid() const override;
  Box bounds() const override;
  const std::vector<Part>& parts() const { return parts_; }

 private:
  std::vector<Part> parts_;
  bool closed_;
};

// The unit cylinder (axis y, from -1 to 1) with both caps: the lamp's base. `around` segments
// around the axis, `along` strips up the side.
std::shared_ptr<CompositeGeometry> makeClosedCylinder(int around, int along);

}  // namespace motorka
