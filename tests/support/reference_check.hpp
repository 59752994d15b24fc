#pragma once
// A frame against the CPU ray-cast reference: every pixel away from an edge (its 3x3 neighbourhood
// sees one object) must match the reference's Blinn-Phong within a tolerance.
#include "image/image.hpp"
#include "scene/scene.hpp"

#include <map>
#include <string>

namespace motorka::test {

struct ReferenceAgreement {
  std::map<int, size_t> checked, wrong;  // by draw item, -1 for the background
  std::map<int, int> worst;              // largest channel error, in 1/255 steps
  size_t totalWrong() const;
  std::string describe() const;
};

// `tolerance` in 1/255 steps; on any wrong pixel writes <name>_actual.png and <name>_diff.png.
ReferenceAgreement compareWithReference(const Image8& image, const Scene& scene, int tolerance, const std::string& name);

}  // namespace motorka::test
