// FLIP: the properties the paper's metric must have.
#include "image/flip.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>

namespace motorka {
namespace {

Image8 filled(uint32_t w, uint32_t h, std::array<uint8_t, 4> c) {
  Image8 image(w, h);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) image.set(x, y, c);
  return image;
}

Image8 pattern(uint32_t w, uint32_t h) {  // a smooth gradient with a bright disc: edges and colours
  Image8 image(w, h);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      bool disc = (x - 20.0) * (x - 20.0) + (y - 16.0) * (y - 16.0) < 64;
      image.set(x, y, {uint8_t(disc ? 240 : x * 4), uint8_t(y * 6), uint8_t(disc ? 60 : 128), 255});
    }
  return image;
}

TEST(Flip, IdenticalImagesDifferByNothing) {
  Image8 a = pattern(48, 40);
  FlipResult r = flip(a, a);
  EXPECT_NEAR(r.mean, 0.0, 1e-12);
  ASSERT_EQ(r.perPixel.size(), 48u * 40u);
}

TEST(Flip, BlackAgainstWhiteIsTheLargestDifference) {
  FlipResult r = flip(filled(32, 32, {0, 0, 0, 255}), filled(32, 32, {255, 255, 255, 255}));
  EXPECT_GT(r.mean, 0.9);
  EXPECT_LE(r.mean, 1.0);
}

TEST(Flip, GrowsWithTheDifferenceAndStaysInZeroToOne) {
  Image8 reference = pattern(48, 40);
  std::mt19937 rng(1);
  double previous = 0.0;
  for (int amplitude : {2, 8, 32, 96}) {
    Image8 noisy = reference;
    std::uniform_int_distribution<int> noise(-amplitude, amplitude);
    for (size_t i = 0; i < noisy.rgba.size(); ++i) {
      if (i % 4 == 3) continue;
      noisy.rgba[i] = uint8_t(std::clamp(int(noisy.rgba[i]) + noise(rng), 0, 255));
    }
    FlipResult r = flip(reference, noisy);
    EXPECT_GT(r.mean, previous) << "amplitude " << amplitude;
    for (float e : r.perPixel) {
      ASSERT_GE(e, 0.0f);
      ASSERT_LE(e, 1.0f);
    }
    previous = r.mean;
  }
}

TEST(Flip, AMovedEdgeCostsMoreThanTheSameColourShiftSpreadOut) {
  // Features matter: a sharp edge displaced by a pixel is visible where a tiny uniform shift is not.
  Image8 edge = filled(40, 40, {40, 40, 40, 255}), moved = edge, tinted = edge;
  for (uint32_t y = 0; y < 40; ++y)
    for (uint32_t x = 0; x < 40; ++x) {
      if (x >= 20) edge.set(x, y, {220, 220, 220, 255});
      if (x >= 21) moved.set(x, y, {220, 220, 220, 255});
      tinted.set(x, y, x >= 20 ? std::array<uint8_t, 4>{218, 218, 218, 255} : std::array<uint8_t, 4>{42, 42, 42, 255});
    }
  EXPECT_GT(flip(edge, moved).mean, flip(edge, tinted).mean);
}

// Two uniform images: the CSF filters (normalized, borders replicated) leave them as they are and
// no edge or point is found, so FLIP is the redistributed colour term alone. The expected values
// were worked out by hand from the paper's formulas, with the authors' sRGB-to-XYZ matrix and
// D65 white: Hunt-adjusted L*a*b*, HyAB, raised to qc = 0.7 and redistributed with pc = 0.4,
// pt = 0.95 against cmax = HyAB(green, blue)^0.7 = 41.2761. Black against white, for example:
// HyAB = 100, 100^0.7 = 25.1189 > pc cmax = 16.5104, so 0.95 + (25.1189 - 16.5104) /
// (41.2761 - 16.5104) * 0.05 = 0.967380.
TEST(Flip, UniformPairsHaveThePapersColourDifference) {
  struct Case {
    std::array<uint8_t, 4> a, b;
    double expected;
  };
  for (const Case& c : {Case{{0, 0, 0, 255}, {255, 255, 255, 255}, 0.967379761},
                        Case{{0, 255, 0, 255}, {0, 0, 255, 255}, 1.0},  // the pair that defines cmax
                        Case{{128, 128, 128, 255}, {140, 128, 128, 255}, 0.143399193},
                        Case{{40, 40, 40, 255}, {42, 42, 42, 255}, 0.055412952},
                        Case{{200, 30, 30, 255}, {30, 200, 30, 255}, 0.970195890},
                        Case{{10, 20, 200, 255}, {10, 20, 180, 255}, 0.243071737}}) {
    FlipResult r = flip(filled(24, 20, c.a), filled(24, 20, c.b));
    EXPECT_NEAR(r.mean, c.expected, 2e-6) << int(c.a[0]) << "," << int(c.a[1]) << "," << int(c.a[2]) << " against "
                                          << int(c.b[0]) << "," << int(c.b[1]) << "," << int(c.b[2]);
    // Uniform everywhere, borders too.
    EXPECT_NEAR(*std::min_element(r.perPixel.begin(), r.perPixel.end()), *std::max_element(r.perPixel.begin(), r.perPixel.end()),
                1e-6);
  }
}

// The feature term alone: a step edge in grey at the same place in both images, but of different
// heights, against the colour term of the same pair. At the step the edge detector (its positive
// weights sum to 1) answers with the step's height in normalized Y, so the FLIP there is raised
// to 1 - sqrt(|dY_ref - dY_test| / sqrt(2)): larger than the colour term alone.
TEST(Flip, AnEdgeOfADifferentHeightRaisesTheErrorAtTheEdge) {
  Image8 low = filled(40, 16, {60, 60, 60, 255}), high = low;
  for (uint32_t y = 0; y < 16; ++y)
    for (uint32_t x = 20; x < 40; ++x) {
      low.set(x, y, {120, 120, 120, 255});
      high.set(x, y, {200, 200, 200, 255});
    }
  FlipResult r = flip(low, high);
  float atEdge = r.perPixel[8 * 40 + 20], far = r.perPixel[8 * 40 + 36];
  FlipResult colourOnly = flip(filled(4, 4, {120, 120, 120, 255}), filled(4, 4, {200, 200, 200, 255}));
  EXPECT_NEAR(far, colourOnly.mean, 1e-3);  // far from the edge only the colour differs
  EXPECT_GT(atEdge, far + 0.1);
}

TEST(Flip, RefusesDifferentSizes) { EXPECT_THROW(flip(Image8(4, 4), Image8(4, 5)), std::invalid_argument); }

}  // namespace
}  // namespace motorka
