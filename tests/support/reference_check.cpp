#include "support/reference_check.hpp"

#include "reference/ray_caster.hpp"
#include "support/gpu_fixture.hpp"

#include <algorithm>
#include <cmath>

namespace motorka::test {

size_t ReferenceAgreement::totalWrong() const {
  size_t n = 0;
  for (const auto& [item, count] : wrong) n += count;
  return n;
}

std::string ReferenceAgreement::describe() const {
  std::string text;
  for (const auto& [item, count] : checked) {
    auto w = wrong.find(item);
    text += "item " + std::to_string(item) + ": " + std::to_string(w == wrong.end() ? 0 : w->second) + " of " +
            std::to_string(count) + " off (worst " + std::to_string(worst.at(item)) + "); ";
  }
  return text;
}

ReferenceAgreement compareWithReference(const Image8& image, const Scene& scene, int tolerance, const std::string& name) {
  const uint32_t w = image.width, h = image.height;
  reference::ReferenceImage ref = reference::render(scene, w, h);
  ReferenceAgreement result;
  Image8 diff(w, h);
  for (uint32_t y = 1; y + 1 < h; ++y) {
    for (uint32_t x = 1; x + 1 < w; ++x) {
      int item = ref.item[size_t(y) * w + x];
      bool interior = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) interior &= ref.item[size_t(int(y) + dy) * w + size_t(int(x) + dx)] == item;
      if (!interior) continue;
      const glm::dvec3& expected = ref.radiance[size_t(y) * w + x];
      auto p = image.at(x, y);
      int error = 0;
      for (int k = 0; k < 3; ++k) {
        int e = int(std::lround(std::clamp(expected[k], 0.0, 1.0) * 255.0));
        error = std::max(error, std::abs(int(p[size_t(k)]) - e));
      }
      ++result.checked[item];
      result.worst[item] = std::max(result.worst[item], error);
      if (error > tolerance) {
        ++result.wrong[item];
        diff.set(x, y, {255, 0, 0, 255});
      }
    }
  }
  if (result.totalWrong() > 0) {
    writePng(testOutputPath(name + "_actual.png"), image);
    writePng(testOutputPath(name + "_diff.png"), diff);
  }
  return result;
}

}  // namespace motorka::test
