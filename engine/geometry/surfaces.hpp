#pragma once
// The course's parametric surfaces (SEED.md section 2), u, v in [0, 1].
#include "geometry/param_surface.hpp"

namespace motorka {

// Unit sphere: U = 2*pi*u, V = pi*v; (cos U sin V, sin U sin V, cos V). The parametrization's
// cross product points inward, so orientation() is -1 and the normals come out outward.
class Sphere final : public ParamSurface {
 public:
  Xyz eval(Dnum2 u, Dnum2 v) const override;
  double orientation() const override { return -1.0; }
};

// Rectangle [-1, 1]^2 in the z = 0 plane, normal +z: (2u - 1, 2v - 1, 0).
class Plane final : public ParamSurface {
 public:
  Xyz eval(Dnum2 u, Dnum2 v) const override;
};

}  // namespace motorka
