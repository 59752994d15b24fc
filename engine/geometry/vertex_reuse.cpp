#include "geometry/vertex_reuse.hpp"

#include <meshoptimizer.h>
#include <stdexcept>

namespace motorka {
namespace {

std::vector<uint32_t> triangleList(const MeshData& mesh) {
  if (mesh.topology == Topology::Triangles) return mesh.indices;
  // Odd triangles of a strip are re-wound so that every triangle keeps the strip's orientation;
  // index-degenerate triangles (none in a tessellated grid) are dropped.
  std::vector<uint32_t> list(meshopt_unstripifyBound(mesh.indices.size()));
  list.resize(meshopt_unstripify(list.data(), mesh.indices.data(), mesh.indices.size(), MeshData::kPrimitiveRestart));
  return list;
}

}  // namespace

MeshData orderForVertexReuse(const MeshData& mesh, std::vector<uint32_t>* remapOut) {
  if (mesh.topology == Topology::Triangles && mesh.indices.size() % 3 != 0) {
    throw std::invalid_argument("a triangle list needs a multiple of 3 indices");
  }
  for (uint32_t index : mesh.indices) {
    if (index != MeshData::kPrimitiveRestart && index >= mesh.vertices.size()) {
      throw std::invalid_argument("an index names no vertex");
    }
  }
  if (isPointsOrLines(mesh.topology)) {  // no triangles to reorder: as they are, with no remap
    if (remapOut) {
      remapOut->resize(mesh.vertices.size());
      for (size_t i = 0; i < remapOut->size(); ++i) (*remapOut)[i] = uint32_t(i);
    }
    return mesh;
  }
  std::vector<uint32_t> list = triangleList(mesh);
  MeshData out;
  out.topology = Topology::Triangles;
  out.indices.resize(list.size());
  meshopt_optimizeVertexCache(out.indices.data(), list.data(), list.size(), mesh.vertices.size());
  // Vertices renumbered in first use: consecutive indices for neighbours, which is what caches
  // keyed by index value (lavapipe's is) and the vertex fetch's memory locality want.
  std::vector<uint32_t> remap(mesh.vertices.size());
  size_t used = meshopt_optimizeVertexFetchRemap(remap.data(), out.indices.data(), out.indices.size(), mesh.vertices.size());
  meshopt_remapIndexBuffer(out.indices.data(), out.indices.data(), out.indices.size(), remap.data());
  out.vertices.resize(mesh.vertices.size());
  meshopt_remapVertexBuffer(out.vertices.data(), mesh.vertices.data(), mesh.vertices.size(), sizeof(Vertex), remap.data());
  out.vertices.resize(used);  // vertices no triangle uses are dropped
  if (!mesh.joints.empty()) {
    if (mesh.joints.size() != mesh.vertices.size() || mesh.weights.size() != mesh.vertices.size()) {
      throw std::invalid_argument("a mesh's joints and weights are not one per vertex");
    }
    out.joints.resize(mesh.vertices.size());
    out.weights.resize(mesh.vertices.size());
    meshopt_remapVertexBuffer(out.joints.data(), mesh.joints.data(), mesh.joints.size(), sizeof(glm::uvec4), remap.data());
    meshopt_remapVertexBuffer(out.weights.data(), mesh.weights.data(), mesh.weights.size(), sizeof(glm::vec4), remap.data());
    out.joints.resize(used);
    out.weights.resize(used);
  }
  if (!mesh.colours.empty()) {
    if (mesh.colours.size() != mesh.vertices.size()) throw std::invalid_argument("a mesh's colours are not one per vertex");
    out.colours.resize(mesh.vertices.size());
    meshopt_remapVertexBuffer(out.colours.data(), mesh.colours.data(), mesh.colours.size(), sizeof(glm::vec4), remap.data());
    out.colours.resize(used);
  }
  if (!mesh.tangents.empty()) {
    if (mesh.tangents.size() != mesh.vertices.size()) throw std::invalid_argument("a mesh's tangents are not one per vertex");
    out.tangents.resize(mesh.vertices.size());
    meshopt_remapVertexBuffer(out.tangents.data(), mesh.tangents.data(), mesh.tangents.size(), sizeof(glm::vec4), remap.data());
    out.tangents.resize(used);
  }
  out.targets.resize(mesh.targets.size());
  for (size_t t = 0; t < mesh.targets.size(); ++t) {
    const MeshData::MorphTarget& from = mesh.targets[t];
    MeshData::MorphTarget& to = out.targets[t];
    for (auto [src, dst] : {std::pair{&from.positions, &to.positions}, {&from.normals, &to.normals}, {&from.tangents, &to.tangents}}) {
      if (src->empty()) continue;
      if (src->size() != mesh.vertices.size()) throw std::invalid_argument("a mesh's morph target is not one delta per vertex");
      dst->resize(mesh.vertices.size());
      meshopt_remapVertexBuffer(dst->data(), src->data(), src->size(), sizeof(glm::vec3), remap.data());
      dst->resize(used);
    }
  }
  static_assert(kUnusedVertex == ~0u, "meshoptimizer marks unused vertices ~0u");
  if (remapOut) *remapOut = std::move(remap);
  return out;
}

double averageCacheMissRatio(const MeshData& mesh, unsigned cacheSize) {
  std::vector<uint32_t> list = triangleList(mesh);
  if (list.empty()) return 0.0;
  return meshopt_analyzeVertexCache(list.data(), list.size(), mesh.vertices.size(), cacheSize, 0, 0).acmr;
}

}  // namespace motorka
