#pragma once
// Tangents for a normal map where a mesh brings none (glTF asks for MikkTSpace-like ones): per
// triangle, the direction of increasing u in its plane from its edges and their texture
// coordinates, summed at each vertex weighted by the triangle's corner angle, made orthogonal to
// the vertex's normal; w is the handedness: +1 where the bitangent cross(N, T) points toward
// decreasing v, up the image, as a normal map's +y does (glTF's convention). A vertex shared by
// triangles of both handednesses (a mirror seam in the coordinates) is split, one copy each, so
// that neither half's tangents cancel the other's.
#include "geometry/mesh_data.hpp"

namespace motorka {

// Fills mesh.tangents (a triangle list; other per-vertex arrays follow any split vertex).
void generateTangents(MeshData& mesh);

}  // namespace motorka
