#pragma once
// Plain vertex and index arrays, the output of tessellation and mesh loading. No Vulkan here.
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

namespace motorka {

// The largest coordinate a loaded mesh may have: its square still fits a float (3.4e38), so lengths,
// bounding boxes and the framing camera stay finite. Larger ones are refused where they are read.
inline constexpr double kMaxCoordinate = 1e18;

struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 texcoord;
};

enum class Topology {
  TriangleStrips,  // strips in one index list, separated by kPrimitiveRestart (tessellated surfaces)
  Triangles,       // an indexed triangle list (loaded meshes)
  Lines,           // index pairs (glTF's LINES, LINE_LOOP, LINE_STRIP; OBJ's l), drawn unlit
  Points,          // one index a point (glTF's POINTS, OBJ's p), drawn unlit, a pixel each
};
inline bool isPointsOrLines(Topology t) { return t == Topology::Lines || t == Topology::Points; }

// One vertex buffer and one index buffer: a whole geometry is one draw call.
struct MeshData {
  static constexpr uint32_t kPrimitiveRestart = 0xFFFFFFFFu;
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  // Per-vertex RGBA colours (glTF's COLOR_0, linear), multiplying the material's colour; empty for
  // a mesh without them. Apart from `vertices` so that a mesh without them carries none.
  std::vector<glm::vec4> colours;
  // Per-vertex skin (scene/skin.hpp): up to four joint indices and their weights (summing to 1);
  // empty for a mesh that no skin moves.
  std::vector<glm::uvec4> joints;
  std::vector<glm::vec4> weights;
  // Per-vertex tangents for a normal map (glTF's TANGENT, or geometry/tangents.hpp): xyz unit, in
  // the direction of increasing u; w = +-1, the bitangent being cross(normal, xyz) * w. Empty for
  // a mesh without a normal map.
  std::vector<glm::vec4> tangents;
  // glTF's morph targets: per target, per vertex, what a weight of 1 adds to the position, the
  // normal and the tangent (each array empty where the target leaves that attribute alone).
  struct MorphTarget {
    std::vector<glm::vec3> positions, normals, tangents;
    bool operator==(const MorphTarget&) const = default;
  };
  std::vector<MorphTarget> targets;
  Topology topology = Topology::TriangleStrips;

  // Indices that name a vertex (everything but the restart markers): the seed's strip vertex count.
  size_t stripVertexCount() const;
  // Triangles described: each strip of k vertices gives k - 2; a list gives a third of its indices.
  size_t triangleCount() const;
  // Appends `other` (of the same topology) after a restart, renumbering its indices (where only one
  // of the two has colours, the other's vertices are white).
  void append(const MeshData& other);
};

}  // namespace motorka
