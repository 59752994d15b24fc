#pragma once
// glTF's morph targets: a vertex moves by the sum of its targets' deltas times their weights,
// before any skin (position, normal and tangent alike; normal and tangent normalized after). The
// vertex stage does it on the GPU (surface.vert, MOTORKA_MORPHED); here on the CPU for the
// reference, culling, shadow bounds and framing, in float as the vertex stage does.
#include "geometry/mesh_data.hpp"
#include "scene/object.hpp"

#include <vector>

namespace motorka {

// The mesh with its targets applied at `weights` (extra weights or targets are ignored). A mesh
// without targets, or no weights, comes back as it is.
MeshData morphedMesh(const MeshData& mesh, const std::vector<float>& weights);

// The draw's mesh where this frame puts it: morphed, then skinned.
MeshData posedMesh(const DrawItem& item);

}  // namespace motorka
