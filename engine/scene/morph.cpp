#include "scene/morph.hpp"

#include "scene/skin.hpp"

#include <algorithm>
#include <glm/geometric.hpp>

namespace motorka {

MeshData morphedMesh(const MeshData& mesh, const std::vector<float>& weights) {
  MeshData out = mesh;
  const size_t targets = std::min(weights.size(), mesh.targets.size());
  if (targets == 0) return out;
  const size_t n = out.vertices.size();
  for (size_t i = 0; i < n; ++i) {
    glm::vec3 position = out.vertices[i].position, normal = out.vertices[i].normal;
    glm::vec3 tangent = out.tangents.empty() ? glm::vec3(0.0f) : glm::vec3(out.tangents[i]);
    for (size_t t = 0; t < targets; ++t) {
      const MeshData::MorphTarget& target = mesh.targets[t];
      const float w = weights[t];
      if (target.positions.size() == n) position += w * target.positions[i];
      if (target.normals.size() == n) normal += w * target.normals[i];
      if (target.tangents.size() == n) tangent += w * target.tangents[i];
    }
    out.vertices[i].position = position;
    const float length = glm::length(normal);
    if (length > 0) out.vertices[i].normal = normal / length;
    if (!out.tangents.empty() && glm::length(tangent) > 0) out.tangents[i] = glm::vec4(glm::normalize(tangent), out.tangents[i].w);
  }
  return out;
}

MeshData posedMesh(const DrawItem& item) {
  MeshData mesh = item.geometry->mesh();
  if (!item.morphWeights.empty()) mesh = morphedMesh(mesh, item.morphWeights);
  return item.jointMatrices.empty() ? mesh : skinnedMesh(mesh, item.jointMatrices);
}

}  // namespace motorka
