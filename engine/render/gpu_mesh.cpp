#include "render/gpu_mesh.hpp"

#include <cstddef>
#include <algorithm>
#include <glm/common.hpp>
#include <stdexcept>

#include "geometry/vertex_reuse.hpp"
#include "gpu/context.hpp"
#include "interface.h"

namespace motorka::render {

GpuMesh uploadMesh(gpu::Context& ctx, const MeshData& mesh) {
  if (mesh.vertices.empty() || mesh.indices.empty()) throw std::invalid_argument("cannot upload an empty mesh");
  GpuMesh gpuMesh;
  gpuMesh.vertices = gpu::uploadBuffer(ctx, mesh.vertices.data(), mesh.vertices.size() * sizeof(Vertex),
                                       VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "vertices");
  gpuMesh.indices = gpu::uploadBuffer(ctx, mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t),
                                      VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "indices");
  if (!mesh.colours.empty()) {
    if (mesh.colours.size() != mesh.vertices.size()) throw std::invalid_argument("a mesh's colours are not one per vertex");
    gpuMesh.colours = gpu::uploadBuffer(ctx, mesh.colours.data(), mesh.colours.size() * sizeof(glm::vec4),
                                        VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "vertex colours");
    gpuMesh.hasColours = true;
  }
  if (!mesh.joints.empty()) {
    if (mesh.joints.size() != mesh.vertices.size() || mesh.weights.size() != mesh.vertices.size()) {
      throw std::invalid_argument("a mesh's joints and weights are not one per vertex");
    }
    std::vector<glm::vec4> interleaved;  // joints as their bits, then weights: 32 bytes a vertex
    interleaved.reserve(2 * mesh.vertices.size());
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
      interleaved.push_back(glm::uintBitsToFloat(mesh.joints[i]));
      interleaved.push_back(mesh.weights[i]);
    }
    gpuMesh.skin = gpu::uploadBuffer(ctx, interleaved.data(), interleaved.size() * sizeof(glm::vec4), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "skin");
    gpuMesh.hasSkin = true;
  }
  if (!mesh.tangents.empty()) {
    if (mesh.tangents.size() != mesh.vertices.size()) throw std::invalid_argument("a mesh's tangents are not one per vertex");
    gpuMesh.tangents = gpu::uploadBuffer(ctx, mesh.tangents.data(), mesh.tangents.size() * sizeof(glm::vec4),
                                         VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "tangents");
    gpuMesh.hasTangents = true;
  }
  if (!mesh.targets.empty()) {
    const size_t n = mesh.vertices.size();
    gpuMesh.morphTargets = uint32_t(mesh.targets.size());
    gpuMesh.morphVertices = uint32_t(n);
    gpuMesh.morphDeltas.assign(3 * n * mesh.targets.size(), glm::vec4(0.0f));
    for (size_t t = 0; t < mesh.targets.size(); ++t) {
      const MeshData::MorphTarget& target = mesh.targets[t];
      for (size_t i = 0; i < n; ++i) {
        glm::vec4* at = &gpuMesh.morphDeltas[3 * (t * n + i)];
        if (target.positions.size() == n) at[0] = glm::vec4(target.positions[i], 0.0f);
        if (target.normals.size() == n) at[1] = glm::vec4(target.normals[i], 0.0f);
        if (target.tangents.size() == n) at[2] = glm::vec4(target.tangents[i], 0.0f);
      }
    }
  }
  gpuMesh.indexCount = uint32_t(mesh.indices.size());
  gpuMesh.topology = mesh.topology;
  gpuMesh.triangleCount = mesh.triangleCount();
  gpuMesh.bounds = {glm::dvec3(mesh.vertices[0].position), glm::dvec3(mesh.vertices[0].position)};
  for (const Vertex& v : mesh.vertices) {
    gpuMesh.bounds.lo = glm::min(gpuMesh.bounds.lo, glm::dvec3(v.position));
    gpuMesh.bounds.hi = glm::max(gpuMesh.bounds.hi, glm::dvec3(v.position));
  }
  return gpuMesh;
}

GpuMesh uploadGeometry(gpu::Context& ctx, const Geometry& geometry) {
  const MeshData full = geometry.mesh();
  std::vector<uint32_t> remap;
  GpuMesh gpuMesh = uploadMesh(ctx, orderForVertexReuse(full, &remap));
  // Kept for the caster levels only where there can be some.
  if (!geometry.grid().empty() && full.vertices.size() <= kMaxCoarseGridVertices &&
      std::count(remap.begin(), remap.end(), kUnusedVertex) == 0) {
    gpuMesh.remap = std::move(remap);
  }
  return gpuMesh;
}

void makeCasterLevels(gpu::Context& ctx, GpuMesh& gpuMesh, const Geometry& geometry) {
  if (gpuMesh.casterLevelsMade) return;
  gpuMesh.casterLevelsMade = true;
  if (gpuMesh.remap.empty()) return;
  const std::vector<GridPart> grid = geometry.grid();
  const MeshData full = geometry.mesh();
  std::vector<glm::vec3> positions(full.vertices.size());
  for (size_t i = 0; i < positions.size(); ++i) positions[i] = full.vertices[i].position;
  std::vector<uint32_t> all;
  for (const GridLevel& level : coarseGridLevels(positions, grid)) {
    std::vector<uint32_t> list = coarseGridTriangles(grid, level.rowStride, level.columnStride);
    gpuMesh.casterLevels.push_back({level, uint32_t(all.size()), uint32_t(list.size())});
    for (uint32_t index : list) all.push_back(gpuMesh.remap[index]);  // into the uploaded vertices' order
  }
  if (!all.empty()) {
    gpuMesh.casterIndices = gpu::uploadBuffer(ctx, all.data(), all.size() * sizeof(uint32_t),
                                              VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "caster indices");
  }
  gpuMesh.remap = {};
}

MeshLimits meshLimits(const gpu::Context& ctx) {
  return {ctx.maxAllocationSize(), ctx.properties().limits.maxDrawIndexedIndexValue};
}

void checkMeshFits(const MeshSize& size, const MeshLimits& limits, const std::string& name) {
  // Strips are uploaded as a triangle list (see geometry/vertex_reuse.hpp): each strip index
  // becomes at most one triangle of three indices.
  const uint64_t vertexBytes = size.vertices * sizeof(Vertex), indexBytes = 3 * size.indices * sizeof(uint32_t);
  auto mib = [](uint64_t bytes) { return std::to_string(bytes >> 20) + " MiB"; };
  if (vertexBytes > limits.maxAllocation || indexBytes > limits.maxAllocation) {
    throw std::invalid_argument("'" + name + "' needs " + mib(std::max(vertexBytes, indexBytes)) +
                                " in one buffer, more than the device allows (" + mib(limits.maxAllocation) +
                                "): lower its tessellation");
  }
  // The largest index is vertices - 1; it must stay below the restart value and the device's limit.
  if (size.vertices > 0 && (size.vertices - 1 >= MeshData::kPrimitiveRestart || size.vertices - 1 > limits.maxIndexValue)) {
    throw std::invalid_argument("'" + name + "' has " + std::to_string(size.vertices) +
                                " vertices, more than 32-bit indices can number: lower its tessellation");
  }
}

std::vector<VkVertexInputBindingDescription> vertexBindings(bool colours, bool skin, bool tangents) {
  std::vector<VkVertexInputBindingDescription> out{{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  if (colours) out.push_back({1, sizeof(glm::vec4), VK_VERTEX_INPUT_RATE_VERTEX});
  if (skin) out.push_back({2, 2 * sizeof(glm::vec4), VK_VERTEX_INPUT_RATE_VERTEX});
  if (tangents) out.push_back({kTangentBinding, sizeof(glm::vec4), VK_VERTEX_INPUT_RATE_VERTEX});
  return out;
}

std::vector<VkVertexInputAttributeDescription> vertexAttributes(bool colours, bool skin, bool tangents) {
  std::vector<VkVertexInputAttributeDescription> out{
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, position))},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, normal))},
      {2, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(Vertex, texcoord))},
  };
  if (colours) out.push_back({3, 1, VK_FORMAT_R32G32B32A32_SFLOAT, 0});
  if (skin) {
    out.push_back({4, 2, VK_FORMAT_R32G32B32A32_UINT, 0});
    out.push_back({5, 2, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(sizeof(glm::vec4))});
  }
  if (tangents) out.push_back({18, kTangentBinding, VK_FORMAT_R32G32B32A32_SFLOAT, 0});
  return out;
}

VkVertexInputBindingDescription instanceBinding() {
  return {kInstanceBinding, sizeof(gpu_interface::InstanceData), VK_VERTEX_INPUT_RATE_INSTANCE};
}

std::vector<VkVertexInputAttributeDescription> instanceAttributes(bool depthOnly) {
  using gpu_interface::InstanceData;
  constexpr VkFormat vec4 = VK_FORMAT_R32G32B32A32_SFLOAT, vec3 = VK_FORMAT_R32G32B32_SFLOAT;
  constexpr uint32_t column = sizeof(glm::vec4);
  // Locations as surface.vert declares them: a mat4 takes four, a mat3 three.
  std::vector<VkVertexInputAttributeDescription> out;
  for (uint32_t c = 0; c < 4; ++c) out.push_back({6 + c, kInstanceBinding, vec4, uint32_t(offsetof(InstanceData, clip)) + c * column});
  out.push_back({10, kInstanceBinding, VK_FORMAT_R32_UINT, uint32_t(offsetof(InstanceData, object))});
  if (depthOnly) return out;
  for (uint32_t c = 0; c < 4; ++c) out.push_back({11 + c, kInstanceBinding, vec4, uint32_t(offsetof(InstanceData, M)) + c * column});
  for (uint32_t c = 0; c < 3; ++c) {
    out.push_back({15 + c, kInstanceBinding, vec3, uint32_t(offsetof(InstanceData, normalMatrix)) + c * column});
  }
  return out;
}

}  // namespace motorka::render
