#include "geometry/surfaces.hpp"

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

}  // namespace motorka
