// FLIP: the properties the paper's metric must have.
#include "image/flip.hpp"

#include <gtest/gtest.h>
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

TEST(Flip, RefusesDifferentSizes) { EXPECT_THROW(flip(Image8(4, 4), Image8(4, 5)), std::invalid_argument); }

}  // namespace
}  // namespace motorka
