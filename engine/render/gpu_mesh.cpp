#include "render/gpu_mesh.hpp"

#include <cstddef>
#include <stdexcept>

namespace motorka::render {

GpuMesh uploadMesh(gpu::Context& ctx, const MeshData& mesh) {
  if (mesh.vertices.empty() || mesh.indices.empty()) throw std::invalid_argument("cannot upload an empty mesh");
  GpuMesh gpuMesh;
  gpuMesh.vertices = gpu::uploadBuffer(ctx, mesh.vertices.data(), mesh.vertices.size() * sizeof(Vertex),
                                       VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "vertices");
  gpuMesh.indices = gpu::uploadBuffer(ctx, mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t),
                                      VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "indices");
  gpuMesh.indexCount = uint32_t(mesh.indices.size());
  gpuMesh.topology = mesh.topology;
  gpuMesh.triangleCount = mesh.triangleCount();
  return gpuMesh;
}

VkVertexInputBindingDescription vertexBinding() { return {0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}; }

std::vector<VkVertexInputAttributeDescription> vertexAttributes() {
  return {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, position))},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, normal))},
      {2, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(Vertex, texcoord))},
  };
}

}  // namespace motorka::render
