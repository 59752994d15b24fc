#include "geometry/box.hpp"

#include <cmath>
#include <glm/common.hpp>

namespace motorka {

void Box::add(const glm::dvec3& p) {
  lo = glm::min(lo, p);
  hi = glm::max(hi, p);
}

void Box::add(const Box& b) {
  if (b.empty()) return;
  add(b.lo);
  add(b.hi);
}

Box Box::moved(const glm::dmat4& M) const {
  if (empty()) return *this;
  if (M[0][3] != 0.0 || M[1][3] != 0.0 || M[2][3] != 0.0 || M[3][3] != 1.0) {  // projective: the corners, divided
    Box out = none();
    for (int i = 0; i < 8; ++i) {
      const glm::dvec4 p = M * glm::dvec4(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z, 1.0);
      out.add(glm::dvec3(p) / p.w);
    }
    return out;
  }
  // The centre moves with M; the half extent grows by |M|'s rows (Arvo's transformed box), which
  // is the box of the eight moved corners.
  const glm::dvec3 centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  const glm::dvec3 c(M * glm::dvec4(centre, 1.0));
  glm::dvec3 h(0.0);
  for (int column = 0; column < 3; ++column) {
    for (int row = 0; row < 3; ++row) h[row] += std::abs(M[column][row]) * half[column];
  }
  return {c - h, c + h};
}

}  // namespace motorka
