#pragma once
// Linear-blend skinning (glTF's skins): a mesh whose vertices carry up to four joints and weights
// (MeshData::joints, weights) follows joint objects of the tree. Each frame a joint's matrix is
// J = Minv * world(joint) * inverseBind, Minv the skinned object's own inverse, so that the
// renderer's M * J is the joint's world transform times its inverse bind matrix, as glTF asks
// (the skinned node's own transform does not move the mesh). A vertex goes to
// sum_k weight_k * J[joint_k] * v, in the vertex stage on the GPU and here on the CPU (the
// reference, bounds).
#include "geometry/mesh_data.hpp"

#include <glm/mat4x4.hpp>
#include <vector>

namespace motorka {

class Object;

struct Skin {
  std::vector<const Object*> joints;    // objects of the same tree
  std::vector<glm::dmat4> inverseBind;  // one per joint
};

// The mesh's positions and normals skinned by `joints` (normals through each matrix's upper 3x3,
// blended, normalized). A mesh without joints, or no matrices, comes back as it is.
MeshData skinnedMesh(const MeshData& mesh, const std::vector<glm::mat4>& joints);

}  // namespace motorka
