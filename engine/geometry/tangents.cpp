#include "geometry/tangents.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <stdexcept>

namespace motorka {
namespace {

// The copy of vertex `v` a triangle of handedness `sign` uses: v itself for the first handedness
// that reaches it, a duplicate (every per-vertex array copied) for the other.
uint32_t vertexFor(MeshData& mesh, std::vector<int>& sideOf, std::vector<uint32_t>& twinOf, uint32_t v, int sign) {
  if (sideOf[v] == 0) sideOf[v] = sign;
  if (sideOf[v] == sign) return v;
  if (twinOf[v] == UINT32_MAX) {
    twinOf[v] = uint32_t(mesh.vertices.size());
    mesh.vertices.push_back(mesh.vertices[v]);
    if (!mesh.colours.empty()) mesh.colours.push_back(mesh.colours[v]);
    if (!mesh.joints.empty()) mesh.joints.push_back(mesh.joints[v]), mesh.weights.push_back(mesh.weights[v]);
    for (MeshData::MorphTarget& t : mesh.targets) {
      for (auto* deltas : {&t.positions, &t.normals, &t.tangents})
        if (!deltas->empty()) deltas->push_back((*deltas)[v]);
    }
    sideOf.push_back(sign);
    twinOf.push_back(UINT32_MAX);
  }
  return twinOf[v];
}

}  // namespace

void generateTangents(MeshData& mesh) {
  if (mesh.topology != Topology::Triangles) throw std::invalid_argument("tangents are generated for triangle lists");
  std::vector<int> sideOf(mesh.vertices.size(), 0);
  std::vector<uint32_t> twinOf(mesh.vertices.size(), UINT32_MAX);
  std::vector<glm::dvec3> faceTangents(mesh.indices.size() / 3);
  // Each triangle's tangent and handedness; its corners moved to the copy of their handedness.
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const Vertex &a = mesh.vertices[mesh.indices[t]], &b = mesh.vertices[mesh.indices[t + 1]], &c = mesh.vertices[mesh.indices[t + 2]];
    const glm::dvec3 e1 = glm::dvec3(b.position - a.position), e2 = glm::dvec3(c.position - a.position);
    const glm::dvec2 d1 = glm::dvec2(b.texcoord - a.texcoord), d2 = glm::dvec2(c.texcoord - a.texcoord);
    const double area = d1.x * d2.y - d2.x * d1.y;  // the triangle's signed area in uv
    // glTF's v runs down the image while a normal map's +y points up it: the bitangent cross(N, T) w
    // must point toward decreasing v, which a front face with the image unmirrored has for w = +1
    // (its uv area is negative).
    const int sign = area > 0 ? -1 : 1;
    faceTangents[t / 3] = area != 0 ? (e1 * d2.y - e2 * d1.y) / area : glm::dvec3(0.0);
    for (size_t k = 0; k < 3; ++k) mesh.indices[t + k] = vertexFor(mesh, sideOf, twinOf, mesh.indices[t + k], sign);
  }
  std::vector<glm::dvec3> sum(mesh.vertices.size(), glm::dvec3(0.0));
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    for (size_t k = 0; k < 3; ++k) {
      const glm::dvec3 p(mesh.vertices[mesh.indices[t + k]].position);
      const glm::dvec3 u = glm::dvec3(mesh.vertices[mesh.indices[t + (k + 1) % 3]].position) - p;
      const glm::dvec3 v = glm::dvec3(mesh.vertices[mesh.indices[t + (k + 2) % 3]].position) - p;
      const double lu = glm::length(u), lv = glm::length(v);
      const double angle = lu > 0 && lv > 0 ? std::acos(std::clamp(glm::dot(u, v) / (lu * lv), -1.0, 1.0)) : 0.0;
      sum[mesh.indices[t + k]] += faceTangents[t / 3] * angle;
    }
  }
  mesh.tangents.resize(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const glm::dvec3 n(mesh.vertices[i].normal);
    glm::dvec3 tangent = sum[i] - n * glm::dot(n, sum[i]);  // Gram-Schmidt against the normal
    double length = glm::length(tangent);
    if (!(length > 1e-12)) {  // no uv gradient here: any direction in the tangent plane
      tangent = std::abs(n.x) < 0.9 ? glm::cross(n, glm::dvec3(1, 0, 0)) : glm::cross(n, glm::dvec3(0, 1, 0));
      tangent = glm::cross(tangent, n);
      length = glm::length(tangent);
    }
    mesh.tangents[i] = glm::vec4(glm::vec3(tangent / length), float(sideOf[i] < 0 ? -1 : 1));
  }
}

}  // namespace motorka
