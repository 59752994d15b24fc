#pragma once
// An axis-aligned box: what a mesh, an object or a subtree occupies, for culling and for sizing
// shadow views. Column vectors: a box moved by M is the box of M * corner over its corners.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <limits>

namespace motorka {

struct Box {
  glm::dvec3 lo{0.0}, hi{0.0};

  // Holds nothing; add() makes it hold what it is given.
  static Box none() {
    constexpr double inf = std::numeric_limits<double>::infinity();
    return {glm::dvec3(inf), glm::dvec3(-inf)};
  }
  bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
  void add(const glm::dvec3& p);
  void add(const Box& b);
  // The box around this one's eight corners moved by M (an empty box stays empty).
  Box moved(const glm::dmat4& M) const;
};

}  // namespace motorka
