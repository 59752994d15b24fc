#pragma once
// A geometry's vertex and index buffers on the device.
#include "geometry/mesh_data.hpp"
#include "gpu/memory.hpp"

namespace motorka::render {

struct GpuMesh {
  gpu::Buffer vertices;
  gpu::Buffer indices;
  uint32_t indexCount = 0;
  Topology topology = Topology::TriangleStrips;
  size_t triangleCount = 0;
};

GpuMesh uploadMesh(gpu::Context& ctx, const MeshData& mesh);

// The vertex layout of motorka::Vertex, binding 0.
VkVertexInputBindingDescription vertexBinding();
std::vector<VkVertexInputAttributeDescription> vertexAttributes();

}  // namespace motorka::render
