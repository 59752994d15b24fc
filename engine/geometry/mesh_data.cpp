#include "geometry/mesh_data.hpp"

#include <algorithm>
#include <stdexcept>

namespace motorka {

size_t MeshData::stripVertexCount() const {
  return indices.size() - static_cast<size_t>(std::count(indices.begin(), indices.end(), kPrimitiveRestart));
}

size_t MeshData::triangleCount() const {
  if (isPointsOrLines(topology)) return 0;
  if (topology == Topology::Triangles) return indices.size() / 3;
  size_t triangles = 0, run = 0;
  for (uint32_t index : indices) {
    if (index == kPrimitiveRestart) {
      triangles += run >= 3 ? run - 2 : 0;
      run = 0;
    } else {
      ++run;
    }
  }
  return triangles + (run >= 3 ? run - 2 : 0);
}

void MeshData::append(const MeshData& other) {
  if (other.topology != topology) throw std::invalid_argument("cannot append meshes of different topology");
  auto base = static_cast<uint32_t>(vertices.size());
  if (topology == Topology::TriangleStrips && !indices.empty() && !other.indices.empty()) {
    indices.push_back(kPrimitiveRestart);
  }
  for (uint32_t index : other.indices) indices.push_back(index == kPrimitiveRestart ? index : index + base);
  if (!colours.empty() || !other.colours.empty()) {
    colours.resize(vertices.size(), glm::vec4(1.0f));
    if (other.colours.empty()) colours.resize(vertices.size() + other.vertices.size(), glm::vec4(1.0f));
    else colours.insert(colours.end(), other.colours.begin(), other.colours.end());
  }
  if (!tangents.empty() || !other.tangents.empty()) {
    tangents.resize(vertices.size(), glm::vec4(1, 0, 0, 1));
    if (other.tangents.empty()) tangents.resize(vertices.size() + other.vertices.size(), glm::vec4(1, 0, 0, 1));
    else tangents.insert(tangents.end(), other.tangents.begin(), other.tangents.end());
  }
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
}

}  // namespace motorka
