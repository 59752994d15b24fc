#pragma once
// A mesh reordered so that a GPU shades each shared vertex as few times as it can. Strips joined
// by primitive restart are the seed's form, but a restart ends the vertex cache's reach: every
// grid vertex sits in two strips and is shaded twice (lavapipe splits a draw at each restart). An
// indexed triangle list in vertex-cache order, with vertices numbered in first use, lets the
// post-transform cache reuse a vertex for all of its triangles: on lavapipe this takes a fifth
// off a per-vertex-shaded (Gouraud) LuxoGrandpa frame at N = 512. The triangles and their
// winding are unchanged; only their order and the vertices' numbering change.
#include "geometry/mesh_data.hpp"

#include <cstdint>
#include <vector>

namespace motorka {

// The same triangles as `mesh` (strips or a list), as a list in vertex-cache order. With `remap`,
// also where each of mesh's vertices went (kUnusedVertex for one that no triangle uses).
inline constexpr uint32_t kUnusedVertex = 0xFFFFFFFFu;
MeshData orderForVertexReuse(const MeshData& mesh, std::vector<uint32_t>* remap = nullptr);

// Average vertex shader invocations per triangle (ACMR) for a FIFO post-transform cache of
// `cacheSize` entries: 0.5 is ideal for a large grid, 3 means no reuse at all.
double averageCacheMissRatio(const MeshData& mesh, unsigned cacheSize);

}  // namespace motorka
