// The figures a frame test reads off FLIP (image/flip_stats.hpp): nearest-rank percentiles, the
// pixels over a threshold, and which thresholds a comparison is over.
#include "image/flip_stats.hpp"

#include <gtest/gtest.h>

namespace motorka {
namespace {

FlipResult ramp(size_t n) {  // values 1/n, 2/n, ..., n/n in a shuffled order
  FlipResult r;
  for (size_t i = 0; i < n; ++i) r.perPixel.push_back(float(double((i * 37) % n + 1) / double(n)));
  double sum = 0;
  for (float v : r.perPixel) sum += v;
  r.mean = sum / double(n);
  return r;
}

TEST(FlipStats, NearestRankPercentiles) {
  const FlipStats s = flipStats(ramp(1000), 0.25);
  EXPECT_FLOAT_EQ(float(s.p95), 0.950f);  // the 950th smallest of 1/1000 .. 1000/1000
  EXPECT_FLOAT_EQ(float(s.p99), 0.990f);
  EXPECT_FLOAT_EQ(float(s.max), 1.0f);
  EXPECT_EQ(s.pixels, 1000u);
  EXPECT_EQ(s.pixelsOver, 750u);  // 251/1000 .. 1000/1000
  EXPECT_NEAR(s.mean, 0.5005, 1e-9);
}

TEST(FlipStats, FewDifferingPixelsLeaveThePercentilesAtZero) {
  FlipResult r;
  r.perPixel.assign(1000, 0.0f);
  for (int i = 0; i < 10; ++i) r.perPixel[size_t(i) * 100] = 0.5f;  // 1%: 99% are still at 0
  r.mean = 5.0 / 1000;
  const FlipStats s = flipStats(r);
  EXPECT_EQ(s.p99, 0.0);
  EXPECT_EQ(s.max, 0.5);
  EXPECT_EQ(s.pixelsOver, 10u);
  r.perPixel[1] = 0.5f;  // the eleventh: fewer than 99% are at 0 now
  EXPECT_EQ(flipStats(r).p99, 0.5);
}

TEST(FlipStats, AValueAtTheThresholdIsNotOver) {
  FlipResult r;
  r.perPixel = {0.1f, 0.0999f, 0.1001f, 0.0f};
  EXPECT_EQ(flipStats(r, double(0.1f)).pixelsOver, 1u);
  EXPECT_EQ(flipStats(r, 0.05).pixelsOver, 3u);
}

TEST(FlipStats, EmptyAndIdentical) {
  EXPECT_EQ(flipStats(FlipResult{}).pixels, 0u);
  Image8 a(16, 8);
  for (size_t i = 0; i < a.rgba.size(); ++i) a.rgba[i] = uint8_t(i * 7);
  const FlipStats s = flipStats(flip(a, a));
  EXPECT_EQ(s.mean, 0.0);
  EXPECT_EQ(s.max, 0.0);
  EXPECT_EQ(s.pixelsOver, 0u);
}

TEST(FlipThresholds, NamesEachThresholdExceeded) {
  const FlipStats s = flipStats(ramp(1000), 0.25);
  FlipThresholds t;
  EXPECT_TRUE(thresholdsExceeded(s, t).empty());
  EXPECT_FALSE(t.any());
  t.maxMean = 0.6;
  t.maxP99 = s.p99;
  t.maxPixels = 750;
  EXPECT_TRUE(thresholdsExceeded(s, t).empty());  // each at its figure: not over
  t.maxMean = 0.5;
  t.maxP99 = 0.9;
  t.maxPixels = 749;
  const auto over = thresholdsExceeded(s, t);
  ASSERT_EQ(over.size(), 3u);
  EXPECT_EQ(over[0], "mean FLIP 0.5005 > 0.5");
  EXPECT_EQ(over[1], "p99 FLIP 0.99 > 0.9");
  EXPECT_EQ(over[2], "750 pixels over FLIP 0.25 > 749");
  EXPECT_EQ(describeFlipStats(s), "mean 0.5005, p95 0.95, p99 0.99, max 1, 750 pixels (75.00%) over 0.25");
}

}  // namespace
}  // namespace motorka
