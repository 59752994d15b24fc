#pragma once
// Plain vertex and index arrays, the output of tessellation and mesh loading. No Vulkan here.
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace motorka {

struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 texcoord;
};

// Triangle strips in one index list, separated by kPrimitiveRestart, so that a whole geometry is
// one vertex buffer, one index buffer and one draw call.
struct MeshData {
  static constexpr uint32_t kPrimitiveRestart = 0xFFFFFFFFu;
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;

  // Indices that name a vertex (everything but the restart markers): the seed's strip vertex count.
  size_t stripVertexCount() const;
  // Triangles the strips describe: each strip of k vertices gives k - 2.
  size_t triangleCount() const;
};

}  // namespace motorka
