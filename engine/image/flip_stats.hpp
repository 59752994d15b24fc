#pragma once
// What a frame test reads off a FLIP comparison (`motorka compare`, `motorka check`): the mean, the
// 95th and 99th percentiles, the largest value, and the pixels over a per-pixel threshold; and the
// thresholds a comparison passes or fails against.
#include "image/flip.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace motorka {

// A pixel whose FLIP is over this counts toward maxPixels unless a threshold of its own is given:
// about where the paper's observer starts to see a difference at a glance, while the edge that one
// rasterizer's rule moves by a pixel against another's stays under it only where it is faint.
inline constexpr double kDefaultPixelFlip = 0.1;

struct FlipStats {
  double mean = 0, p95 = 0, p99 = 0, max = 0;
  size_t pixels = 0;        // width * height
  size_t pixelsOver = 0;    // pixels with FLIP > pixelFlip
  double pixelFlip = kDefaultPixelFlip;
};

// Percentiles by nearest rank over the per-pixel values: the smallest value v such that at least
// p of the pixels are <= v (so p99 of a frame with at most 1% differing pixels is 0).
FlipStats flipStats(const FlipResult& result, double pixelFlip = kDefaultPixelFlip);

struct FlipThresholds {
  std::optional<double> maxMean, maxP99;
  std::optional<size_t> maxPixels;  // pixels over pixelFlip
  double pixelFlip = kDefaultPixelFlip;
  bool any() const { return maxMean || maxP99 || maxPixels; }
};

// Each threshold the figures are over, as "mean FLIP 0.00213 > 0.001"; empty: passes.
std::vector<std::string> thresholdsExceeded(const FlipStats& stats, const FlipThresholds& thresholds);

// "mean 0.00213, p95 0.0091, p99 0.0412, max 0.53, 212 pixels (0.28%) over 0.1"
std::string describeFlipStats(const FlipStats& stats);

}  // namespace motorka
