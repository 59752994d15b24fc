#include "geometry/mesh_data.hpp"

#include <algorithm>

namespace motorka {

size_t MeshData::stripVertexCount() const {
  return indices.size() - static_cast<size_t>(std::count(indices.begin(), indices.end(), kPrimitiveRestart));
}

size_t MeshData::triangleCount() const {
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

}  // namespace motorka
