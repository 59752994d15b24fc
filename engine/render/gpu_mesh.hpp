#pragma once
// A geometry's vertex and index buffers on the device.
#include "geometry/geometry.hpp"
#include "geometry/mesh_data.hpp"
#include "scene/shadow_resolution.hpp"

#include <string>
#include "gpu/memory.hpp"

namespace motorka::render {

// A coarser triangle list over a mesh's vertices, for the depth pass (geometry/coarse_grids.hpp):
// indexCount indices from firstIndex in the mesh's casterIndices.
struct CasterLevel {
  GridLevel level;
  uint32_t firstIndex = 0, indexCount = 0;
};

struct GpuMesh {
  gpu::Buffer vertices;
  gpu::Buffer indices;
  gpu::Buffer colours;  // binding 1, one vec4 per vertex; only for a mesh with vertex colours
  bool hasColours = false;
  gpu::Buffer skin;     // binding 2: per vertex its uvec4 joints and vec4 weights; only for a skinned mesh
  bool hasSkin = false;
  gpu::Buffer tangents;  // binding 4 (kTangentBinding), a vec4 per vertex; only for a normal-mapped mesh
  bool hasTangents = false;
  // A morphed mesh's target deltas in the uploaded vertices' order: per target, per vertex, its
  // position, normal and tangent deltas (three vec4s), copied into each frame's morph buffer.
  std::vector<glm::vec4> morphDeltas;
  uint32_t morphTargets = 0, morphVertices = 0;
  uint32_t indexCount = 0;
  Topology topology = Topology::TriangleStrips;
  size_t triangleCount = 0;
  Box bounds;  // of the vertex positions, for culling and shadow-map sizing
  // A tessellated geometry's coarser levels, all in one index buffer, made the first time the mesh
  // casts into a shadow map (measuring them costs time; most meshes that are not casters never
  // need them). remap: where the tessellation's vertices went in the upload, until then.
  std::vector<CasterLevel> casterLevels;
  gpu::Buffer casterIndices;
  std::vector<uint32_t> remap;
  bool casterLevelsMade = false;
};

GpuMesh uploadMesh(gpu::Context& ctx, const MeshData& mesh);

// The geometry's mesh in vertex-cache order, uploaded.
GpuMesh uploadGeometry(gpu::Context& ctx, const Geometry& geometry);

// Measures and uploads the mesh's coarser caster levels, once (geometry: the one it was made from).
void makeCasterLevels(gpu::Context& ctx, GpuMesh& mesh, const Geometry& geometry);

// What the device allows one mesh.
struct MeshLimits {
  uint64_t maxAllocation;     // bytes in one allocation (maxMemoryAllocationSize)
  uint64_t maxIndexValue;     // maxDrawIndexedIndexValue
};
MeshLimits meshLimits(const gpu::Context& ctx);

// Throws std::invalid_argument, naming the object, when a mesh of `size` would not fit: checked
// before it is built, so nothing is allocated for it.
void checkMeshFits(const MeshSize& size, const MeshLimits& limits, const std::string& name);

// The vertex layout of motorka::Vertex, binding 0; with `colours`, binding 1 too: a vec4 per vertex
// at location 3 (the pipelines of meshes with vertex colours).
// With `skin`, binding 2: the joints at location 4 and the weights at 5. With `tangents`,
// kTangentBinding: a vec4 per vertex at location 18.
std::vector<VkVertexInputBindingDescription> vertexBindings(bool colours, bool skin = false, bool tangents = false);
std::vector<VkVertexInputAttributeDescription> vertexAttributes(bool colours, bool skin = false, bool tangents = false);
// An instanced draw's InstanceData (interface.h) at binding kInstanceBinding, one per instance:
// clip matrix and object index, and but for depth passes M and the normal matrix.
constexpr uint32_t kInstanceBinding = 3;
// A normal-mapped mesh's tangents (MeshData::tangents) at location 18 (the *_normal variants).
constexpr uint32_t kTangentBinding = 4;
VkVertexInputBindingDescription instanceBinding();
std::vector<VkVertexInputAttributeDescription> instanceAttributes(bool depthOnly);

}  // namespace motorka::render
