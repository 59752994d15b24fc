#include "image/compare.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace motorka {

std::string Comparison::describe() const {
  if (!sameSize) return "sizes differ";
  char text[160];
  std::snprintf(text, sizeof text, "%.3f%% of pixels off, mean error %.3f/255, worst %d/255", 100.0 * offFraction,
                meanError, worst);
  return text;
}

Comparison compareImages(const Image8& actual, const Image8& expected, const Tolerance& tolerance) {
  Comparison c;
  c.sameSize = actual.width == expected.width && actual.height == expected.height && actual.width > 0;
  if (!c.sameSize) return c;
  size_t off = 0, pixels = size_t(actual.width) * actual.height;
  double sum = 0;
  c.worst = 0;
  for (size_t p = 0; p < pixels; ++p) {
    int pixelWorst = 0;
    for (size_t k = 0; k < 3; ++k) {
      int d = std::abs(int(actual.rgba[p * 4 + k]) - int(expected.rgba[p * 4 + k]));
      sum += d;
      pixelWorst = std::max(pixelWorst, d);
    }
    off += pixelWorst > tolerance.perChannel;
    c.worst = std::max(c.worst, pixelWorst);
  }
  c.offFraction = double(off) / double(pixels);
  c.meanError = sum / double(pixels * 3);
  return c;
}

Image8 diffImage(const Image8& actual, const Image8& expected, const Tolerance& tolerance) {
  Image8 diff(actual.width, actual.height);
  if (actual.width != expected.width || actual.height != expected.height) return diff;
  for (uint32_t y = 0; y < actual.height; ++y) {
    for (uint32_t x = 0; x < actual.width; ++x) {
      auto a = actual.at(x, y), e = expected.at(x, y);
      std::array<uint8_t, 4> d{0, 0, 0, 255};
      int worst = 0;
      for (size_t k = 0; k < 3; ++k) {
        int v = std::abs(int(a[k]) - int(e[k]));
        worst = std::max(worst, v);
        d[k] = uint8_t(std::min(255, v * 8));
      }
      if (worst > tolerance.perChannel) d = {255, 0, 0, 255};
      diff.set(x, y, d);
    }
  }
  return diff;
}

}  // namespace motorka
