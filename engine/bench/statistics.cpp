#include "bench/statistics.hpp"

#include "image/flip.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace motorka::bench {

Summary summarize(std::vector<double> samples) {
  Summary s;
  s.count = samples.size();
  if (samples.empty()) return s;
  std::sort(samples.begin(), samples.end());
  auto rank = [&](double q) { return samples[std::min(samples.size() - 1, size_t(std::ceil(q * double(samples.size()))) - 1)]; };
  s.median = samples.size() % 2 ? samples[samples.size() / 2]
                                : 0.5 * (samples[samples.size() / 2 - 1] + samples[samples.size() / 2]);
  s.p95 = rank(0.95);
  s.p99 = rank(0.99);
  s.mean = std::accumulate(samples.begin(), samples.end(), 0.0) / double(samples.size());
  return s;
}

ImageError measureError(const Image8& reference, const Image8& test) { return measureError(reference, FlipReference(reference), test); }

ImageError measureError(const Image8& reference, const FlipReference& flipReference, const Image8& test, FlipResult* flip) {
  if (reference.width != test.width || reference.height != test.height) throw std::invalid_argument("image sizes differ");
  ImageError e;
  const size_t pixels = size_t(reference.width) * reference.height;
  double squared = 0, absolute = 0;
  size_t off = 0;
  for (size_t p = 0; p < pixels; ++p) {
    int worst = 0;
    for (size_t k = 0; k < 3; ++k) {
      int d = std::abs(int(reference.rgba[p * 4 + k]) - int(test.rgba[p * 4 + k]));
      squared += double(d) * d;
      absolute += d;
      worst = std::max(worst, d);
    }
    off += worst > 5;
  }
  double mse = squared / double(pixels * 3);
  e.psnr = mse == 0 ? std::numeric_limits<double>::infinity() : 10 * std::log10(255.0 * 255.0 / mse);
  e.mae = absolute / double(pixels * 3) / 255.0;
  e.offFraction = double(off) / double(pixels);
  FlipResult result = flipReference.compare(test);
  e.flip = result.mean;
  if (flip) *flip = std::move(result);
  return e;
}

double peakLoss(const Image8& reference, const Image8& test, const std::vector<bool>& mask) {
  auto luminance = [](const Image8& im, size_t p) {
    return 0.2126 * im.rgba[p * 4] + 0.7152 * im.rgba[p * 4 + 1] + 0.0722 * im.rgba[p * 4 + 2];
  };
  double peakRef = 0, peakTest = 0;
  for (size_t p = 0; p < mask.size(); ++p) {
    if (!mask[p]) continue;
    peakRef = std::max(peakRef, luminance(reference, p));
    peakTest = std::max(peakTest, luminance(test, p));
  }
  return peakRef > 0 ? std::max(0.0, 1.0 - peakTest / peakRef) : 0.0;
}

}  // namespace motorka::bench
