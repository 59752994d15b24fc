#pragma once
// The course's parametric surfaces (docs/course.md, "The surfaces"), u, v in [0, 1]. Each writes its equation
// once, on dual numbers; orientation() says which way the derivatives' cross product points, so
// that normals come out outward (closed solids) or toward the front (open surfaces).
#include "geometry/param_surface.hpp"

namespace motorka {

// Unit sphere: U = 2*pi*u, V = pi*v; (cos U sin V, sin U sin V, cos V). The cross product points
// inward (the course's pitfall), so orientation() is -1. Poles: limit normal (0, 0, +-1).
class Sphere final : public ParamSurface {
 public:
  Xyz eval(Dnum2 u, Dnum2 v) const override;
  Box bounds() const override { return {glm::dvec3(-1.0), glm::dvec3(1.0)}; }
  double orientation() const override { return -1.0; }
};

// Rectangle [-1, 1]^2 in the z = 0 plane, normal +z: (2u - 1, 2v - 1, 0).
class Plane final : public ParamSurface {
 public:
  Xyz eval(Dnum2 u, Dnum2 v) const override;
  Box bounds() const override { return {{-1.0, -1.0, 0.0}, {1.0, 1.0, 0.0}}; }
};

// Unit disc in the z = 0 plane, normal +z: U = 2*pi*u, V = v; (V cos U, V sin U, 0).
// Its centre is degenerate (limit normal +z).
class Disc final : public ParamSurface {
 public:
  Xyz eval(Dnum2 u, Dnum2 v) const override;
  Box bounds() const override { return {{-1.0, -1.0, 0.0}, {1.0, 1.0, 0.0}}; }
  double orientation() const override { return -1.0; }
};

// The side of a unit cylinder with its axis along y (the course's newer version):
// U = 2*pi*u, V = 2v - 1; (cos U, V, sin U). Open; ClosedCylinder adds the caps.
class Cylinder final : public ParamSurface {
 public:
  Xyz eval(Dnum2 u, Dnum2 v) const override;
  Box bounds() const override { return {glm::dvec3(-1.0), glm::dvec3(1.0)}; }
  double orientation() const override { return -1.0; }
};

// Paraboloid y = r^2 opening along +y: U = 2*pi*u, V = rimRadius * v; (V cos U, V^2, V sin U).
// The course's is rimRadius = 2. Its focus is on the axis at y = 1/4. Normals point out of the
// bowl (away from the focus); the apex is degenerate (limit normal -y).
class Paraboloid final : public ParamSurface {
 public:
  explicit Paraboloid(double rimRadius = 2.0) : rim_(rimRadius) {}
  Xyz eval(Dnum2 u, Dnum2 v) const override;
  Box bounds() const override { return {{-rim_, 0.0, -rim_}, {rim_, rim_ * rim_, rim_}}; }
  double orientation() const override { return -1.0; }

  double rimRadius() const { return rim_; }
  static constexpr double focusHeight() { return 0.25; }  // y = r^2 has its focus at 1/4
  // The cosine of the half-angle of the cone that the rim subtends from the focus, about +y.
  double openingCosine() const;

 private:
  double rim_;
};

// Torus about the z axis: U = 2*pi*u, V = 2*pi*v;
// ((R + r cos V) cos U, (R + r cos V) sin U, r sin V), course sizes R = 1, r = 0.5.
class Torus final : public ParamSurface {
 public:
  explicit Torus(double R = 1.0, double r = 0.5) : R_(R), r_(r) {}
  Xyz eval(Dnum2 u, Dnum2 v) const override;
  Box bounds() const override;

 private:
  double R_, r_;
};

// The flag's size W x H, wave amplitude D and wave number K.
struct FlagShape {
  double W = 2.0, H = 1.2, D = 0.1, K = 6.0;
};

// The course's flag: (uW, vH, D sin(uK + phase)); animated by its phase.
class Flag final : public ParamSurface {
 public:
  using Shape = FlagShape;
  explicit Flag(Shape shape = Shape(), double phase = 0.0) : shape_(shape), phase_(phase) {}
  Xyz eval(Dnum2 u, Dnum2 v) const override;
  Box bounds() const override;
  const Shape& shape() const { return shape_; }
  double phase() const { return phase_; }

 private:
  Shape shape_;
  double phase_;
};

}  // namespace motorka
