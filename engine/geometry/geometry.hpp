#pragma once
// What an object draws: something that produces a mesh. No Vulkan here; the renderer uploads it.
#include "geometry/mesh_data.hpp"
#include "geometry/param_surface.hpp"

#include <memory>

namespace motorka {

class Geometry {
 public:
  virtual ~Geometry() = default;
  virtual MeshData mesh() const = 0;
  // A closed solid shows only its outside, so back faces can be culled; an open surface cannot.
  virtual bool closed() const = 0;
};

// A parametric surface tessellated into N strips of M quads (the seed's Create(N, M)).
class SurfaceGeometry final : public Geometry {
 public:
  SurfaceGeometry(std::shared_ptr<const ParamSurface> surface, int N, int M, bool closed)
      : surface_(std::move(surface)), n_(N), m_(M), closed_(closed) {}

  MeshData mesh() const override { return surface_->tessellate(n_, m_); }
  bool closed() const override { return closed_; }
  const ParamSurface& surface() const { return *surface_; }

 private:
  std::shared_ptr<const ParamSurface> surface_;
  int n_, m_;
  bool closed_;
};

}  // namespace motorka
