#pragma once
// A skinned two-bone cylinder as a glTF file, for the tests: radius 0.3 from y = 0 to 2 (17 rings
// of 16 vertices), joint 0 ("root", node 1) at the origin and joint 1 ("elbow", node 2, its
// child) at y = 1, bent by `elbow` radians about z. A vertex at height y has weight
// w = clamp(y - 0.5, 0, 1) on the elbow and 1 - w on the root; the mesh is node 0.
#include "support/gltf_builder.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>

namespace motorka::test {

struct SkinnedCylinder {
  std::vector<glm::vec3> positions, normals;
  std::vector<float> elbowWeights;
};

inline SkinnedCylinder skinnedCylinderArrays() {
  SkinnedCylinder c;
  for (int ring = 0; ring <= 16; ++ring) {
    const float y = 2.0f * float(ring) / 16.0f;
    for (int k = 0; k < 16; ++k) {
      const float a = 2.0f * 3.14159265f * float(k) / 16.0f;
      c.normals.push_back({std::cos(a), 0.0f, -std::sin(a)});
      c.positions.push_back({0.3f * std::cos(a), y, -0.3f * std::sin(a)});
      c.elbowWeights.push_back(std::clamp(y - 0.5f, 0.0f, 1.0f));
    }
  }
  return c;
}

// Returns the mesh node's index (0); `material` is the primitive's.
inline int skinnedCylinder(GltfBuilder& b, double elbow, nlohmann::json material = nullptr) {
  const SkinnedCylinder c = skinnedCylinderArrays();
  std::vector<uint32_t> idx;
  for (uint32_t ring = 0; ring < 16; ++ring) {
    for (uint32_t k = 0; k < 16; ++k) {
      const uint32_t a = ring * 16 + k, d = ring * 16 + (k + 1) % 16;
      idx.insert(idx.end(), {a, d, a + 16, d, d + 16, a + 16});
    }
  }
  std::vector<uint8_t> joints;
  std::vector<glm::vec4> weights;
  for (float w : c.elbowWeights) {
    joints.insert(joints.end(), {0, 1, 0, 0});
    weights.push_back({1.0f - w, w, 0.0f, 0.0f});
  }
  nlohmann::json p = {{"attributes", {{"POSITION", b.vec3s(c.positions)}, {"NORMAL", b.vec3s(c.normals)},
                                      {"JOINTS_0", b.accessor(joints.data(), joints.size(), 5121, "VEC4", c.positions.size())},
                                      {"WEIGHTS_0", b.vec4s(weights)}}},
                      {"indices", b.indices(idx)}};
  if (!material.is_null()) p["material"] = b.add("materials", material);
  const int mesh = b.add("meshes", {{"primitives", {p}}});
  // Inverse bind matrices: the root's is I, the elbow's undoes its bind pose at y = 1.
  const float ibm[32] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1};
  const int inverse = b.accessor(ibm, sizeof ibm, 5126, "MAT4", 2);
  const int node = b.add("nodes", {{"name", "cylinder"}, {"mesh", mesh}, {"skin", 0}});
  const glm::dquat q = glm::angleAxis(elbow, glm::dvec3(0, 0, 1));
  b.add("nodes", {{"name", "root"}, {"children", {2}}});
  b.add("nodes", {{"name", "elbow"}, {"translation", {0, 1, 0}}, {"rotation", {q.x, q.y, q.z, q.w}}});
  b.add("skins", {{"joints", {1, 2}}, {"inverseBindMatrices", inverse}});
  return node;
}

}  // namespace motorka::test
