#include "scene/skin.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace motorka {

MeshData skinnedMesh(const MeshData& mesh, const std::vector<glm::mat4>& joints) {
  MeshData out = mesh;
  if (joints.empty() || mesh.joints.size() != mesh.vertices.size() || mesh.weights.size() != mesh.vertices.size()) return out;
  for (size_t i = 0; i < out.vertices.size(); ++i) {
    // The blended matrix, as the vertex stage forms it (in float).
    glm::mat4 skin(0.0f);
    for (int k = 0; k < 4; ++k) {
      const uint32_t j = mesh.joints[i][k];
      if (j < joints.size()) skin += mesh.weights[i][k] * joints[j];
    }
    Vertex& v = out.vertices[i];
    v.position = glm::vec3(skin * glm::vec4(v.position, 1.0f));
    const glm::vec3 n = glm::mat3(skin) * v.normal;
    const float length = glm::length(n);
    v.normal = length > 0 ? n / length : v.normal;
    if (!out.tangents.empty()) {  // a tangent turns with the skin, as the vertex stage turns it
      const glm::vec3 t = glm::mat3(skin) * glm::vec3(out.tangents[i]);
      const float tl = glm::length(t);
      if (tl > 0) out.tangents[i] = glm::vec4(t / tl, out.tangents[i].w);
    }
  }
  return out;
}

}  // namespace motorka
