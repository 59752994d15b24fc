// The error maps' colour map is matplotlib's magma: its published end points and middle entry,
// monotonic brightness, linear between entries.
#include "image/error_map.hpp"

#include <gtest/gtest.h>

namespace motorka {
namespace {

void expectColour(std::array<float, 3> c, float r, float g, float b) {
  EXPECT_NEAR(c[0], r, 1e-6);
  EXPECT_NEAR(c[1], g, 1e-6);
  EXPECT_NEAR(c[2], b, 1e-6);
}

TEST(Magma, EndPointsAreThePublishedValues) {
  // matplotlib's _magma_data[0], [128] and [255] (van der Walt and Smith's colour map).
  expectColour(magma(0.0), 0.001462f, 0.000466f, 0.013866f);
  expectColour(magma(128.0 / 255.0), 0.716387f, 0.214982f, 0.47529f);
  expectColour(magma(1.0), 0.987053f, 0.991438f, 0.749504f);
  expectColour(magma(-3.0), 0.001462f, 0.000466f, 0.013866f);  // clamped
  expectColour(magma(7.0), 0.987053f, 0.991438f, 0.749504f);
}

TEST(Magma, BrightensMonotonicallyAndInterpolates) {
  auto luminance = [](std::array<float, 3> c) { return 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2]; };
  for (int i = 1; i < 256; ++i) EXPECT_GT(luminance(kMagma[size_t(i)]), luminance(kMagma[size_t(i - 1)])) << i;
  const std::array<float, 3> half = magma(0.5 / 255.0);
  for (size_t k = 0; k < 3; ++k) EXPECT_NEAR(half[k], 0.5f * (kMagma[0][k] + kMagma[1][k]), 1e-6);
}

TEST(Magma, AnErrorMapIsMagmaPerPixel) {
  FlipResult r;
  r.perPixel = {0.0f, 1.0f, 0.5f};
  Image8 map = errorMap(r, 3, 1);
  EXPECT_EQ(map.at(0, 0), (std::array<uint8_t, 4>{0, 0, 4, 255}));
  EXPECT_EQ(map.at(1, 0), (std::array<uint8_t, 4>{252, 253, 191, 255}));
  EXPECT_THROW(errorMap(r, 2, 2), std::invalid_argument);
}

}  // namespace
}  // namespace motorka
