#include "geometry/surfaces.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace motorka {

using std::numbers::pi;

ParamSurface::Xyz Sphere::eval(Dnum2 u, Dnum2 v) const {
  Dnum2 U = u * Dnum2(2 * pi), V = v * Dnum2(pi);
  return {Cos(U) * Sin(V), Sin(U) * Sin(V), Cos(V)};
}

ParamSurface::Xyz Plane::eval(Dnum2 u, Dnum2 v) const {
  return {u * Dnum2(2) - Dnum2(1), v * Dnum2(2) - Dnum2(1), Dnum2(0)};
}

ParamSurface::Xyz Disc::eval(Dnum2 u, Dnum2 v) const {
  Dnum2 U = u * Dnum2(2 * pi);
  return {v * Cos(U), v * Sin(U), Dnum2(0)};
}

ParamSurface::Xyz Cylinder::eval(Dnum2 u, Dnum2 v) const {
  Dnum2 U = u * Dnum2(2 * pi), V = v * Dnum2(2) - Dnum2(1);
  return {Cos(U), V, Sin(U)};
}

ParamSurface::Xyz Paraboloid::eval(Dnum2 u, Dnum2 v) const {
  Dnum2 U = u * Dnum2(2 * pi), V = v * Dnum2(rim_);
  return {V * Cos(U), V * V, V * Sin(U)};
}

double Paraboloid::openingCosine() const {
  double dy = rim_ * rim_ - focusHeight();
  return dy / std::sqrt(dy * dy + rim_ * rim_);
}

ParamSurface::Xyz Torus::eval(Dnum2 u, Dnum2 v) const {
  Dnum2 U = u * Dnum2(2 * pi), V = v * Dnum2(2 * pi);
  Dnum2 ring = Dnum2(R_) + Dnum2(r_) * Cos(V);
  return {ring * Cos(U), ring * Sin(U), Dnum2(r_) * Sin(V)};
}

Box Torus::bounds() const {
  const double out = std::abs(R_) + std::abs(r_);
  return {{-out, -out, -std::abs(r_)}, {out, out, std::abs(r_)}};
}

// Whatever the phase: the vertex stage waves the flag's grid by it every frame.
Box Flag::bounds() const {
  const double D = std::abs(shape_.D);
  return {{std::min(0.0, shape_.W), std::min(0.0, shape_.H), -D}, {std::max(0.0, shape_.W), std::max(0.0, shape_.H), D}};
}

ParamSurface::Xyz Flag::eval(Dnum2 u, Dnum2 v) const {
  return {u * Dnum2(shape_.W), v * Dnum2(shape_.H), Dnum2(shape_.D) * Sin(u * Dnum2(shape_.K) + Dnum2(phase_))};
}

}  // namespace motorka
