#include "image/error_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace motorka {

std::array<float, 3> magma(double t) {
  const double x = std::clamp(std::isfinite(t) ? t : 1.0, 0.0, 1.0) * 255.0;
  const size_t i = std::min<size_t>(size_t(x), 254);
  const float f = float(x - double(i));
  std::array<float, 3> c{};
  for (size_t k = 0; k < 3; ++k) c[k] = kMagma[i][k] + f * (kMagma[i + 1][k] - kMagma[i][k]);
  return c;
}

Image8 errorMap(const FlipResult& result, uint32_t width, uint32_t height) {
  if (result.perPixel.size() != size_t(width) * height) throw std::invalid_argument("errorMap: the FLIP map is not width x height");
  Image8 map(width, height);
  for (size_t p = 0; p < result.perPixel.size(); ++p) {
    const std::array<float, 3> c = magma(result.perPixel[p]);
    for (size_t k = 0; k < 3; ++k) map.rgba[p * 4 + k] = uint8_t(std::lround(std::clamp(c[k], 0.0f, 1.0f) * 255.0f));
    map.rgba[p * 4 + 3] = 255;
  }
  return map;
}

}  // namespace motorka
