#include "geometry/geometry.hpp"

#include "geometry/surfaces.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <algorithm>
#include <numbers>
#include <stdexcept>

namespace motorka {

MeshData CompositeGeometry::mesh() const {
  MeshData merged;
  for (const Part& part : parts_) {
    if (glm::determinant(glm::mat3(part.placement)) <= 0.0f) {
      throw std::invalid_argument("a composite part's placement must keep orientation");
    }
    MeshData piece = part.surface->tessellate(part.N, part.M);
    glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(part.placement)));
    for (Vertex& v : piece.vertices) {
      v.position = glm::vec3(part.placement * glm::vec4(v.position, 1.0f));
      v.normal = glm::normalize(normalMatrix * v.normal);
    }
    merged.append(piece);
  }
  return merged;
}

std::vector<GridPart> CompositeGeometry::grid() const {
  // The parts' grids one after another, as mesh() appends them.
  std::vector<GridPart> grids;
  uint32_t first = 0;
  for (const Part& part : parts_) {
    grids.push_back({first, part.N, part.M, part.surface->orientation() > 0});
    first += uint32_t(tessellatedSize(part.N, part.M).vertices);
  }
  return grids;
}

Box CompositeGeometry::bounds() const {
  Box box = Box::none();
  for (const Part& part : parts_) box.add(part.surface->bounds().moved(glm::dmat4(part.placement)));
  return box;
}

MeshSize CompositeGeometry::size() const {
  MeshSize total;
  for (const Part& part : parts_) {
    MeshSize s = tessellatedSize(part.N, part.M);
    total.vertices += s.vertices;
    total.indices += s.indices + (total.indices > 0 ? 1 : 0);
    total.triangles += s.triangles;
  }
  return total;
}

std::shared_ptr<CompositeGeometry> makeClosedCylinder(int around, int along) {
  constexpr float quarter = std::numbers::pi_v<float> / 2;
  const glm::mat4 I(1.0f);
  // The disc faces +z: turn it to face +y for the top and -y for the bottom.
  glm::mat4 top = glm::translate(I, {0, 1, 0}) * glm::rotate(I, -quarter, {1, 0, 0});
  glm::mat4 bottom = glm::translate(I, {0, -1, 0}) * glm::rotate(I, quarter, {1, 0, 0});
  auto disc = std::make_shared<Disc>();
  // tessellate(N, M) puts M columns along u: u runs around both the side and the discs, so all
  // three get `around` columns and their rims share the same points.
  const int rings = std::max(1, around / 8);
  return std::make_shared<CompositeGeometry>(
      std::vector<CompositeGeometry::Part>{{std::make_shared<Cylinder>(), I, along, around},
                                           {disc, top, rings, around},
                                           {disc, bottom, rings, around}},
      true);
}

}  // namespace motorka
