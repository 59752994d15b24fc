#include "image/flip_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace motorka {
namespace {

std::string format(const char* pattern, double v) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, v);
  return text;
}

// The smallest value with at least `share` of the sorted values at or below it.
double nearestRank(const std::vector<float>& sorted, double share) {
  if (sorted.empty()) return 0;
  const size_t rank = size_t(std::ceil(share * double(sorted.size())));
  return double(sorted[std::clamp<size_t>(rank, 1, sorted.size()) - 1]);
}

}  // namespace

FlipStats flipStats(const FlipResult& result, double pixelFlip) {
  FlipStats s;
  s.mean = result.mean;
  s.pixels = result.perPixel.size();
  s.pixelFlip = pixelFlip;
  std::vector<float> sorted = result.perPixel;
  std::sort(sorted.begin(), sorted.end());
  s.p95 = nearestRank(sorted, 0.95);
  s.p99 = nearestRank(sorted, 0.99);
  s.max = sorted.empty() ? 0.0 : double(sorted.back());
  s.pixelsOver = size_t(std::count_if(sorted.begin(), sorted.end(), [&](float v) { return double(v) > pixelFlip; }));
  return s;
}

std::vector<std::string> thresholdsExceeded(const FlipStats& stats, const FlipThresholds& t) {
  std::vector<std::string> over;
  if (t.maxMean && stats.mean > *t.maxMean) over.push_back("mean FLIP " + format("%.6g", stats.mean) + " > " + format("%g", *t.maxMean));
  if (t.maxP99 && stats.p99 > *t.maxP99) over.push_back("p99 FLIP " + format("%.6g", stats.p99) + " > " + format("%g", *t.maxP99));
  if (t.maxPixels && stats.pixelsOver > *t.maxPixels) {
    over.push_back(std::to_string(stats.pixelsOver) + " pixels over FLIP " + format("%g", stats.pixelFlip) + " > " +
                   std::to_string(*t.maxPixels));
  }
  return over;
}

std::string describeFlipStats(const FlipStats& s) {
  const double share = s.pixels ? 100.0 * double(s.pixelsOver) / double(s.pixels) : 0.0;
  return "mean " + format("%.6g", s.mean) + ", p95 " + format("%.4g", s.p95) + ", p99 " + format("%.4g", s.p99) + ", max " +
         format("%.4g", s.max) + ", " + std::to_string(s.pixelsOver) + " pixels (" + format("%.2f", share) + "%) over " +
         format("%g", s.pixelFlip);
}

}  // namespace motorka
